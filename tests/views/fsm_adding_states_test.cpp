// Adding states (issue 11, C2): a click on the palette only chooses a behaviour; a state is added by
// dragging a behaviour onto the canvas (where it is dropped), by double-clicking it in the palette
// (at a free place) or by double-clicking empty canvas; the view does not move when the selection
// or the graph changes.
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QListWidget>
#include <QMimeData>
#include <QScrollBar>
#include <QTest>
#include <QUndoStack>

#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_palette.h"

using namespace automode;
using namespace automode::views;

class FsmAddingStatesTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<FsmEditor> editor_;

  FsmCanvas* canvas() const { return editor_->canvas(); }
  QListWidget* list() const { return editor_->palette()->behaviourList(); }
  QPoint itemCentre(int row) const { return list()->visualItemRect(list()->item(row)).center(); }
  QPointF viewCentre() const { return canvas()->mapToScene(canvas()->viewport()->rect().center()); }
  // lets the layouts react, as the event loop does between two clicks (a new inspector form asks
  // for its size in a posted event)
  static void settle() {
    for (int i = 0; i < 5; ++i) {
      QCoreApplication::sendPostedEvents();
      QCoreApplication::processEvents();
    }
  }
  // what a double-click sends: QTest::mouseDClick alone sends no press, which an item view needs
  void doubleClickItem(int row) {
    QWidget* port = list()->viewport();
    QTest::mouseClick(port, Qt::LeftButton, {}, itemCentre(row));
    QTest::mouseDClick(port, Qt::LeftButton, {}, itemCentre(row));
    QTest::mouseRelease(port, Qt::LeftButton, {}, itemCentre(row));
  }

 private slots:
  void init() {
    editor_ = std::make_unique<FsmEditor>();
    editor_->document()->reset(test::fig2());  // laid out by Graphviz
    editor_->resize(600, 560);  // about what the editor gets in the main window at 1280x800
    editor_->show();
    QVERIFY(QTest::qWaitForWindowExposed(editor_.get()));
    settle();
    canvas()->fitGraph();
  }

  void cleanup() { editor_.reset(); }

  void aClickOnThePaletteOnlyChoosesTheBehaviour() {
    QTest::mouseClick(list()->viewport(), Qt::LeftButton, {}, itemCentre(3));
    QCOMPARE(editor_->document()->stateCount(), 2);
    QCOMPARE(editor_->document()->undoStack()->count(), 0);
    QCOMPARE(editor_->palette()->currentBehaviour(), 3);
    QCOMPARE(canvas()->currentBehaviour(), 3);
  }

  void aDoubleClickOnThePaletteAddsAStateAtAFreePlace() {
    doubleClickItem(5);
    QCOMPARE(editor_->document()->stateCount(), 3);
    QCOMPARE(editor_->document()->fsm().states[2].behaviour, 5);
    QCOMPARE(editor_->document()->undoStack()->count(), 1);
    QCOMPARE(canvas()->selectedState(), 2);
    for (int i = 0; i < 2; ++i)
      QVERIFY(QLineF(editor_->document()->position(2), editor_->document()->position(i)).length() > 150);
  }

  void aBehaviourDroppedOnTheCanvasIsAddedWhereItIsDropped() {
    const QModelIndex index = list()->model()->index(2, 0);  // phototaxis
    std::unique_ptr<QMimeData> data(list()->model()->mimeData({index}));
    QVERIFY(data);
    QVERIFY(data->hasFormat(kBehaviourMimeType));
    const QPoint at = canvas()->viewport()->rect().center() + QPoint(40, 90);
    const QPointF scene = canvas()->mapToScene(at);
    QDragEnterEvent enter(at, Qt::CopyAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(canvas()->viewport(), &enter);
    QVERIFY(enter.isAccepted());
    QDragMoveEvent move(at, Qt::CopyAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(canvas()->viewport(), &move);
    QVERIFY(move.isAccepted());
    QDropEvent drop(QPointF(at), Qt::CopyAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(canvas()->viewport(), &drop);
    QVERIFY(drop.isAccepted());
    QCOMPARE(editor_->document()->stateCount(), 3);
    QCOMPARE(editor_->document()->fsm().states[2].behaviour, 2);
    QVERIFY(QLineF(editor_->document()->position(2), scene).length() < 1.5);
    QCOMPARE(canvas()->selectedState(), 2);
    QCOMPARE(editor_->document()->undoStack()->count(), 1);
  }

  void theViewStaysPutWhenTheSelectionChanges() {
    const QPointF centre = viewCentre();
    const double zoom = canvas()->zoom();
    const QSize size = canvas()->size();
    canvas()->selectState(0);
    settle();
    QCOMPARE(viewCentre(), centre);
    QCOMPARE(canvas()->zoom(), zoom);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {},
                      canvas()->mapFromScene(editor_->document()->position(1)));
    settle();
    QCOMPARE(canvas()->selectedState(), 1);
    QCOMPARE(viewCentre(), centre);
    canvas()->selectEdge(1, 1);  // the inspector's widest form: a condition, its target and β
    settle();
    QCOMPARE(viewCentre(), centre);
    canvas()->clearSelection();
    settle();
    QCOMPARE(viewCentre(), centre);
    QCOMPARE(canvas()->zoom(), zoom);
    QCOMPARE(canvas()->size(), size);  // the inspector did not squeeze the canvas
  }

  void theViewStaysPutWhenAStateIsAdded() {
    const QPointF centre = viewCentre();
    const double zoom = canvas()->zoom();
    doubleClickItem(0);
    QCOMPARE(editor_->document()->stateCount(), 3);
    QCOMPARE(viewCentre(), centre);
    QCOMPARE(canvas()->zoom(), zoom);
  }
};

QTEST_MAIN(FsmAddingStatesTest)
#include "fsm_adding_states_test.moc"
