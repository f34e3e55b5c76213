// The canvas's context menus (issue 11, item 5): on empty canvas "Add <behaviour> here"; on a
// state make initial, add transition, duplicate, copy, delete; on a transition its condition and
// delete. A right click that does not drag opens the menu; a right drag still draws a transition.
#include <QAction>
#include <QMenu>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"

using namespace automode;
using namespace automode::views;

namespace {

QAction* find_action(QMenu* menu, const QString& text) {
  for (QAction* a : menu->actions()) {
    if (a->text() == text) return a;
    if (a->menu())
      if (QAction* inner = find_action(a->menu(), text)) return inner;
  }
  return nullptr;
}

}  // namespace

class FsmContextMenuTest : public QObject {
  Q_OBJECT

 private:
  FsmDocument* doc_ = nullptr;
  FsmCanvas* canvas_ = nullptr;
  QPoint at(QPointF scene) const { return canvas_->mapFromScene(scene); }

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

  void emptyCanvasAddsEachBehaviourWhereClicked() {
    const QPoint p = at(QPointF(100, 300));
    std::unique_ptr<QMenu> menu(canvas_->contextMenuAt(p));
    for (const char* label : {"Exploration", "Stop", "Phototaxis", "Anti-Phototaxis", "Attraction", "Repulsion"})
      QVERIFY2(find_action(menu.get(), QString("Add %1 here").arg(label)), label);
    find_action(menu.get(), "Add Phototaxis here")->trigger();
    QCOMPARE(doc_->stateCount(), 3);
    QCOMPARE(doc_->fsm().states[2].behaviour, 2);
    QVERIFY(QLineF(doc_->position(2), canvas_->mapToScene(p)).length() < 1e-6);
    QCOMPARE(doc_->undoStack()->count(), 1);
  }

  void aStateMenuMakesInitialAddsATransitionDuplicatesAndDeletes() {
    std::unique_ptr<QMenu> menu(canvas_->contextMenuAt(at(doc_->position(1))));
    QCOMPARE(canvas_->selectedState(), 1);  // the right-clicked state is selected
    QVERIFY(find_action(menu.get(), "Make initial")->isEnabled());
    find_action(menu.get(), "Make initial")->trigger();
    QCOMPARE(doc_->fsm().states[0].behaviour, 1);
    QCOMPARE(canvas_->selectedState(), 0);

    menu.reset(canvas_->contextMenuAt(at(doc_->position(0))));
    QVERIFY(!find_action(menu.get(), "Make initial")->isEnabled());  // already initial
    find_action(menu.get(), "S1: Attraction")->trigger();              // Add transition to ▸ S1
    QCOMPARE(doc_->fsm().states[0].edges.size(), size_t(3));
    QCOMPARE(doc_->fsm().states[0].edges[2].target, 1);

    menu.reset(canvas_->contextMenuAt(at(doc_->position(1))));
    find_action(menu.get(), "Duplicate")->trigger();
    QCOMPARE(doc_->stateCount(), 3);
    QCOMPARE(doc_->fsm().states[2].behaviour, doc_->fsm().states[1].behaviour);

    menu.reset(canvas_->contextMenuAt(at(doc_->position(2))));
    find_action(menu.get(), "Delete")->trigger();
    QCOMPARE(doc_->stateCount(), 2);
    QCOMPARE(doc_->undoStack()->count(), 4);  // each one step
  }

  void aTransitionMenuChangesItsConditionAndDeletesIt() {
    std::unique_ptr<QMenu> menu(canvas_->contextMenuAt(at(canvas_->edgePoint(1, 0))));
    QCOMPARE(canvas_->selectedEdgeState(), 1);
    QCOMPARE(canvas_->selectedEdgeIndex(), 0);
    QAction* fixed = find_action(menu.get(), "FixedProbability");
    QVERIFY(fixed && fixed->isChecked());
    find_action(menu.get(), "WhiteFloor")->trigger();
    QCOMPARE(doc_->fsm().states[1].edges[0].condition, 2);
    menu.reset(canvas_->contextMenuAt(at(canvas_->edgePoint(1, 0))));
    find_action(menu.get(), "Delete transition")->trigger();
    QCOMPARE(doc_->fsm().states[1].edges.size(), size_t(1));
  }

  void aRightClickOpensTheMenuAndARightDragConnects() {
    QString seen;
    QTimer::singleShot(0, this, [&seen] {
      if (auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())) {
        for (QAction* a : menu->actions()) seen += a->text() + ";";
        menu->close();
      }
    });
    QTest::mouseClick(canvas_->viewport(), Qt::RightButton, {}, at(doc_->position(1)));
    QVERIFY2(seen.contains("Make initial"), qPrintable(seen));
    QCOMPARE(doc_->fsm(), test::fig2());
    // a drag with the right button draws a transition, and opens no menu
    const QPoint a = at(doc_->position(0)), b = at(doc_->position(1));
    QTest::mousePress(canvas_->viewport(), Qt::RightButton, {}, a);
    for (int k = 1; k <= 5; ++k) QTest::mouseMove(canvas_->viewport(), a + (b - a) * k / 5);
    QTest::mouseRelease(canvas_->viewport(), Qt::RightButton, {}, b);
    QCOMPARE(doc_->fsm().states[0].edges.size(), size_t(2));
    QVERIFY(!QApplication::activePopupWidget());
  }
};

QTEST_MAIN(FsmContextMenuTest)
#include "fsm_context_menu_test.moc"
