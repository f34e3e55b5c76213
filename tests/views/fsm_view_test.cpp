// The graph's view (issue 11, item 5 and B4): zoom in/out and fit actions, panning by dragging
// empty canvas or with the middle button, and labels that stay readable when a graph is fitted into
// the editor's share of a 1280x800 window (it is scrolled rather than shrunk below kMinFitZoom).
#include <QAction>
#include <QFontInfo>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QScrollBar>
#include <QTest>

#include "core/fsm/fsm_reader.h"
#include "tests/views/fsm_test_fixtures.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"

using namespace automode;
using namespace automode::views;

namespace {

// four states, eleven transitions: the most crowded graph of the tests
const char* const kBusy =
    "--nstates 4 --s0 0 --rwm0 50 --n0 3 --n0x0 0 --c0x0 0 --p0x0 1 --n0x1 1 --c0x1 1 --p0x1 1 --n0x2 2 --c0x2 2 "
    "--p0x2 1 --s1 2 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.5 --n1x1 1 --c1x1 4 --p1x1 5 --w1x1 2 --s2 3 --n2 1 "
    "--n2x0 0 --c2x0 5 --p2x0 0.3 --s3 4 --att3 3 --n3 2 --n3x0 0 --c3x0 0 --p3x0 1 --n3x1 1 --c3x1 1 --p3x1 0.5";

Pfsm busy() { return read_fsm(kBusy)->fsm; }

QPointF view_centre(const FsmCanvas& c) { return c.mapToScene(c.viewport()->rect().center()); }

// the smallest label on screen, in pixels
double smallest_label_pixels(const FsmCanvas& c) {
  double smallest = 1e9;
  for (QGraphicsItem* item : c.scene()->items())
    if (auto* text = dynamic_cast<QGraphicsSimpleTextItem*>(item))
      smallest = std::min(smallest, QFontInfo(text->font()).pixelSize() * c.zoom());
  return smallest;
}

}  // namespace

class FsmViewTest : public QObject {
  Q_OBJECT

 private slots:
  void zoomActionsStepAboutTheMiddleOfTheView() {
    FsmEditor editor;
    editor.document()->reset(busy());
    editor.resize(900, 650);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    FsmCanvas* c = editor.canvas();
    c->setZoom(1);
    const QPointF centre = view_centre(*c);
    editor.zoomInAction()->trigger();
    QCOMPARE(c->zoom(), FsmCanvas::kZoomStep);
    QVERIFY(QLineF(view_centre(*c), centre).length() < 2);
    editor.zoomOutAction()->trigger();
    editor.zoomOutAction()->trigger();
    QCOMPARE(c->zoom(), 1 / FsmCanvas::kZoomStep);
    QVERIFY(QLineF(view_centre(*c), centre).length() < 2);
    for (int i = 0; i < 20; ++i) editor.zoomOutAction()->trigger();
    QCOMPARE(c->zoom(), FsmCanvas::kMinZoom);
    editor.fitAction()->trigger();
    QVERIFY(c->zoom() >= FsmCanvas::kMinFitZoom && c->zoom() <= 1);
    QCOMPARE(editor.zoomInAction()->shortcut(), QKeySequence("Ctrl++"));
    QCOMPARE(editor.zoomOutAction()->shortcut(), QKeySequence("Ctrl+-"));
    QCOMPARE(editor.fitAction()->shortcut(), QKeySequence("Ctrl+0"));
  }

  void draggingEmptyCanvasOrTheMiddleButtonPans() {
    FsmDocument doc;
    doc.reset(test::fig2(), {QPointF(0, 0), QPointF(320, 40)});
    FsmCanvas c(&doc);
    c.resize(700, 500);
    c.show();
    QVERIFY(QTest::qWaitForWindowExposed(&c));
    c.fitGraph();
    c.selectState(1);
    const QPointF centre = view_centre(c);
    const QPoint a = c.mapFromScene(QPointF(160, 260));  // empty canvas below the nodes
    const QPoint b = a + QPoint(-120, -60);
    QTest::mousePress(c.viewport(), Qt::LeftButton, {}, a);
    for (int k = 1; k <= 6; ++k) QTest::mouseMove(c.viewport(), a + (b - a) * k / 6);
    QTest::mouseRelease(c.viewport(), Qt::LeftButton, {}, b);
    // the scene moved with the mouse: the view now shows what was 120 px right and 60 px down
    const QPointF moved = view_centre(c) - centre;
    QVERIFY2(QLineF(moved, QPointF(120, 60) / c.zoom()).length() < 2,
             qPrintable(QString("moved by (%1, %2)").arg(moved.x()).arg(moved.y())));
    QCOMPARE(doc.position(0), QPointF(0, 0));  // nothing moved in the document
    QCOMPARE(c.selectedState(), 1);            // a pan is not a click: the selection stays
    // the middle button pans anywhere, also starting on a node
    const QPointF before = view_centre(c);
    const QPoint n = c.mapFromScene(doc.position(0));
    QTest::mousePress(c.viewport(), Qt::MiddleButton, {}, n);
    for (int k = 1; k <= 4; ++k) QTest::mouseMove(c.viewport(), n + QPoint(10 * k, 0));
    QTest::mouseRelease(c.viewport(), Qt::MiddleButton, {}, n + QPoint(40, 0));
    QVERIFY(QLineF(view_centre(c) - before, QPointF(-40, 0) / c.zoom()).length() < 2);
    QCOMPARE(doc.position(0), QPointF(0, 0));
    // a click on empty canvas still clears the selection
    QTest::mouseClick(c.viewport(), Qt::LeftButton, {}, a);
    QCOMPARE(c.selectedState(), -1);
  }

  // B4: the editor's share of the main window at 1280x800 (the arena beside it, docks around)
  void labelsStayReadableInTheEditorAt1280x800() {
    FsmEditor editor;
    editor.document()->reset(busy());
    editor.resize(580, 520);
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    FsmCanvas* c = editor.canvas();
    c->fitGraph();
    QVERIFY2(c->zoom() >= FsmCanvas::kMinFitZoom, qPrintable(QString("zoom %1").arg(c->zoom())));
    QVERIFY2(smallest_label_pixels(*c) >= 9, qPrintable(QString("%1 px").arg(smallest_label_pixels(*c))));
    // what does not fit is reached with the scroll bars
    const QRectF graph = c->graphRect();
    if (graph.width() * c->zoom() > c->viewport()->width()) {
      c->horizontalScrollBar()->setValue(c->horizontalScrollBar()->minimum());
      QVERIFY(c->mapToScene(c->viewport()->rect()).boundingRect().left() <= graph.left());
      c->horizontalScrollBar()->setValue(c->horizontalScrollBar()->maximum());
      QVERIFY(c->mapToScene(c->viewport()->rect()).boundingRect().right() >= graph.right());
    }
  }
};

QTEST_MAIN(FsmViewTest)
#include "fsm_view_test.moc"
