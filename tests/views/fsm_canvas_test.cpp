// FsmCanvas driven with the mouse and the keyboard on its viewport; the document records the edits.
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"

using namespace automode;
using namespace automode::views;

class FsmCanvasTest : public QObject {
  Q_OBJECT

 private:
  FsmDocument* doc_ = nullptr;
  FsmCanvas* canvas_ = nullptr;

  QPoint at(QPointF scene) const { return canvas_->mapFromScene(scene); }
  QPoint node(int state) const { return at(doc_->position(state)); }
  QWidget* port() const { return canvas_->viewport(); }

  // press at a, move in steps to b, release at b
  void drag(QPoint a, QPoint b, Qt::MouseButton button, Qt::KeyboardModifiers modifiers = {}) {
    QTest::mousePress(port(), button, modifiers, a);
    for (int k = 1; k <= 5; ++k) QTest::mouseMove(port(), a + (b - a) * k / 5);
    QTest::mouseRelease(port(), button, modifiers, b);
  }

 private slots:
  void init() {
    doc_ = new FsmDocument;
    doc_->reset(test::fig2(), {QPointF(0, 0), QPointF(320, 40)});
    canvas_ = new FsmCanvas(doc_);
    canvas_->resize(900, 600);
    canvas_->show();
    QVERIFY(QTest::qWaitForWindowExposed(canvas_));
  }

  void cleanup() {
    delete canvas_;
    delete doc_;
  }

  void shiftDragBetweenNodesCreatesATransition() {
    QSignalSpy edgeSelected(canvas_, &FsmCanvas::edgeSelected);
    drag(node(0), node(1), Qt::LeftButton, Qt::ShiftModifier);
    const auto& edges = doc_->fsm().states[0].edges;
    QCOMPARE(edges.size(), size_t(2));
    QCOMPARE(edges[1].target, 1);
    QCOMPARE(edges[1].condition, 0);  // default: black-floor, β = 1 as in Fig. 2
    QCOMPARE(edges[1].params.get("p"), std::optional<double>(1));
    QCOMPARE(doc_->undoStack()->count(), 1);
    QCOMPARE(doc_->position(0), QPointF(0, 0));  // a connecting drag does not move the node
    QCOMPARE(edgeSelected.count(), 1);
    QCOMPARE(edgeSelected[0][0].toInt(), 0);
    QCOMPARE(edgeSelected[0][1].toInt(), 1);
  }

  void rightDragUsesTheCurrentCondition() {
    canvas_->setCurrentCondition(5);
    drag(node(1), node(0), Qt::RightButton);
    const auto& edges = doc_->fsm().states[1].edges;
    QCOMPARE(edges.size(), size_t(3));
    QCOMPARE(edges[2].target, 0);
    QCOMPARE(edges[2].condition, 5);
  }

  void dragOntoTheSameNodeIsRefusedAsASelfLoop() {
    QSignalSpy refused(doc_, &FsmDocument::refused);
    const QPoint c = node(1);
    QTest::mousePress(port(), Qt::LeftButton, Qt::ShiftModifier, c);
    QTest::mouseMove(port(), c + QPoint(40, 0));
    QTest::mouseRelease(port(), Qt::LeftButton, Qt::ShiftModifier, c + QPoint(10, 0));
    QCOMPARE(refused.count(), 1);
    QVERIFY(refused[0][0].toString().contains("self-loop"));
    QCOMPARE(doc_->fsm(), test::fig2());
  }

  void connectingOntoEmptyCanvasDoesNothing() {
    drag(node(0), at(QPointF(100, 250)), Qt::LeftButton, Qt::ShiftModifier);
    QCOMPARE(doc_->fsm(), test::fig2());
    QCOMPARE(doc_->undoStack()->count(), 0);
  }

  void draggingANodeMovesItInOneStep() {
    const QPoint from = node(1);
    drag(from, from + QPoint(-60, 90), Qt::LeftButton);
    QCOMPARE(doc_->undoStack()->count(), 1);
    const QPointF moved = doc_->position(1);
    QVERIFY2(QLineF(moved, QPointF(260, 130)).length() < 1.5,
             qPrintable(QString("moved to (%1, %2)").arg(moved.x()).arg(moved.y())));
    QCOMPARE(doc_->position(0), QPointF(0, 0));
    QCOMPARE(doc_->fsm(), test::fig2());
    doc_->undoStack()->undo();
    QCOMPARE(doc_->position(1), QPointF(320, 40));
  }

  void clickSelectsAndDeleteRemovesTheState() {
    QSignalSpy stateSelected(canvas_, &FsmCanvas::stateSelected);
    QTest::mouseClick(port(), Qt::LeftButton, {}, node(1));
    QCOMPARE(stateSelected.count(), 1);
    QCOMPARE(stateSelected[0][0].toInt(), 1);
    QCOMPARE(canvas_->selectedState(), 1);
    QCOMPARE(doc_->undoStack()->count(), 0);  // a click is not a move
    QTest::keyClick(canvas_, Qt::Key_Delete);
    QCOMPARE(doc_->stateCount(), 1);
    QVERIFY(doc_->fsm().states[0].edges.empty());
    QCOMPARE(canvas_->selectedState(), -1);
    doc_->undoStack()->undo();
    QCOMPARE(doc_->fsm(), test::fig2());
  }

  void clickAnEdgeAndBackspaceRemovesIt() {
    QSignalSpy edgeSelected(canvas_, &FsmCanvas::edgeSelected);
    QTest::mouseClick(port(), Qt::LeftButton, {}, at(canvas_->edgePoint(1, 1)));
    QCOMPARE(edgeSelected.count(), 1);
    QCOMPARE(edgeSelected[0][0].toInt(), 1);
    QCOMPARE(edgeSelected[0][1].toInt(), 1);
    QTest::keyClick(canvas_, Qt::Key_Backspace);
    QCOMPARE(doc_->fsm().states[1].edges.size(), size_t(1));
    QCOMPARE(doc_->fsm().states[1].edges[0].condition, 5);  // the gray-floor edge went
  }

  void clickOnEmptyCanvasClearsTheSelection() {
    QTest::mouseClick(port(), Qt::LeftButton, {}, node(0));
    QSignalSpy cleared(canvas_, &FsmCanvas::selectionCleared);
    QTest::mouseClick(port(), Qt::LeftButton, {}, at(QPointF(150, 300)));
    QCOMPARE(cleared.count(), 1);
    QCOMPARE(canvas_->selectedState(), -1);
    QTest::keyClick(canvas_, Qt::Key_Delete);  // nothing selected: nothing removed
    QCOMPARE(doc_->fsm(), test::fig2());
  }

  void doubleClickOnEmptyCanvasAddsAState() {
    canvas_->setCurrentBehaviour(2);
    QTest::mouseDClick(port(), Qt::LeftButton, {}, at(QPointF(100, 300)));
    QCOMPARE(doc_->stateCount(), 3);
    QCOMPARE(doc_->fsm().states[2].behaviour, 2);
    QVERIFY(QLineF(doc_->position(2), QPointF(100, 300)).length() < 1.5);
    QCOMPARE(canvas_->selectedState(), 2);
    // double-click on a node adds nothing
    QTest::mouseDClick(port(), Qt::LeftButton, {}, node(0));
    QCOMPARE(doc_->stateCount(), 3);
  }

  void doubleClickBeyondFourStatesIsRefused() {
    QVERIFY(doc_->addState(0, QPointF(0, 200)));
    QVERIFY(doc_->addState(0, QPointF(320, 200)));
    QSignalSpy refused(doc_, &FsmDocument::refused);
    QTest::mouseDClick(port(), Qt::LeftButton, {}, at(QPointF(160, 330)));
    QCOMPARE(refused.count(), 1);
    QCOMPARE(doc_->stateCount(), 4);
  }

  void edgesJoiningAPairBothWaysAreDrawnApart() {
    // Fig. 2: 0 → 1, and two edges 1 → 0
    const QPointF a = canvas_->edgePoint(0, 0), b = canvas_->edgePoint(1, 0), c = canvas_->edgePoint(1, 1);
    QVERIFY(QLineF(a, b).length() > 20);
    QVERIFY(QLineF(b, c).length() > 20);
    QVERIFY(QLineF(a, c).length() > 20);
    // a lone edge stays straight: its middle lies on the line between the nodes
    FsmDocument one;
    one.reset(Pfsm{{PfsmState{1, {}, {PfsmEdge{1, 5, ModuleParams{{{"p", 0.5}}}}}}, PfsmState{1, {}, {}}}},
              {QPointF(0, 0), QPointF(300, 0)});
    FsmCanvas view(&one);
    QVERIFY(std::abs(view.edgePoint(0, 0).y()) < 1e-6);
  }

  void anEdgeGoesRoundANodeBetweenItsEnds() {
    FsmDocument row;
    row.reset(Pfsm{{PfsmState{1, {}, {PfsmEdge{2, 5, ModuleParams{{{"p", 0.5}}}}}}, PfsmState{1, {}, {}},
                    PfsmState{1, {}, {}}}},
              {QPointF(0, 0), QPointF(250, 0), QPointF(500, 0)});
    FsmCanvas view(&row);
    const QPointF middle = view.edgePoint(0, 0);
    const QSizeF s1 = view.nodeSize(1);
    QVERIFY2(std::abs(middle.y()) > s1.height() / 2,
             qPrintable(QString("the curve's middle (%1, %2) lies in S1").arg(middle.x()).arg(middle.y())));
  }

  void fitGraphShowsEveryNode() {
    doc_->reset(test::fig2(), {QPointF(0, 0), QPointF(850, 350)});
    canvas_->fitGraph();
    QVERIFY(canvas_->zoom() < 1);
    QVERIFY(canvas_->zoom() >= FsmCanvas::kMinFitZoom);
    for (int i = 0; i < 2; ++i) QVERIFY(port()->rect().contains(node(i)));
    // the mouse still hits nodes at any zoom
    QTest::mouseClick(port(), Qt::LeftButton, {}, node(1));
    QCOMPARE(canvas_->selectedState(), 1);
    // a small graph is never enlarged
    doc_->reset(test::fig2(), {QPointF(0, 0), QPointF(300, 0)});
    canvas_->fitGraph();
    QCOMPARE(canvas_->zoom(), 1.0);
  }

  void theCanvasFollowsUndo() {
    drag(node(0), node(1), Qt::LeftButton, Qt::ShiftModifier);
    QCOMPARE(canvas_->selectedEdgeIndex(), 1);
    QSignalSpy cleared(canvas_, &FsmCanvas::selectionCleared);
    doc_->undoStack()->undo();
    QCOMPARE(cleared.count(), 1);  // the selected edge is gone
    QCOMPARE(canvas_->selectedEdgeIndex(), -1);
    QVERIFY(!canvas_->deleteSelection());
  }
};

QTEST_MAIN(FsmCanvasTest)
#include "fsm_canvas_test.moc"
