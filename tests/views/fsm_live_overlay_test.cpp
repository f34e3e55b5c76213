// The live overlay on the PFSM canvas, as a user sees it: a halo that widens with a state's share of
// the swarm, a count badge, a flash on every edge of a pair just taken (both of two parallel edges,
// none of the others) that leaves the edge labels readable, a ring on the selected robot's state,
// nothing in an export.
#include <QImage>
#include <QPainter>
#include <QtTest>

#include "tests/views/fsm_test_fixtures.h"
#include "views/arena_painter.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_live_overlay.h"
#include "views/state_colours.h"

using namespace automode;
using namespace automode::views;

namespace {

bool near(QColor c, QColor want, int tolerance) {
  return std::abs(c.red() - want.red()) <= tolerance && std::abs(c.green() - want.green()) <= tolerance &&
         std::abs(c.blue() - want.blue()) <= tolerance;
}

bool flash_coloured(QColor c) { return c.red() > 225 && c.green() > 160 && c.green() < 215 && c.blue() < 70; }

FsmLiveState counts(std::vector<int> per_state, int robots) {
  FsmLiveState s;
  s.counts = std::move(per_state);
  s.robots = robots;
  return s;
}

}  // namespace

class FsmLiveOverlayTest : public QObject {
  Q_OBJECT

  FsmDocument* doc_ = nullptr;
  FsmCanvas* canvas_ = nullptr;

  QImage shot() const { return canvas_->viewport()->grab().toImage(); }
  QPoint at(QPointF scene) const { return canvas_->mapFromScene(scene); }
  QRectF node(int state) const {
    const QSizeF size = canvas_->nodeSize(state);
    return QRectF(doc_->position(state) - QPointF(size.width() / 2, size.height() / 2), size);
  }
  // how many pixels straight above the node's top differ from `plain` (the halo's thickness there)
  int halo_above(const QImage& image, const QImage& plain, int state) const {
    const QRectF n = node(state);
    int differing = 0;
    for (int dy = 1; dy <= 40; ++dy) {
      const QPoint p = at(QPointF(n.center().x(), n.top() - dy));
      if (image.pixel(p) != plain.pixel(p)) ++differing;
    }
    return differing;
  }
  // how many of 17 points along the edge, 3 scene units beside its line (which is drawn over the
  // glow), are flash-coloured; points under the label or a node's halo are not
  int lit(const QImage& image, int state, int edge) const {
    const QPainterPath path = canvas_->edgePath(state, edge);
    int n = 0;
    for (int k = 2; k <= 18; ++k) {
      const double percent = k / 20.0;
      const double a = qDegreesToRadians(path.angleAtPercent(percent));
      const QPointF normal(std::sin(a), std::cos(a));  // y grows downwards in the scene
      n += flash_coloured(QColor(image.pixel(at(path.pointAtPercent(percent) + 3.0 * normal))));
    }
    return n;
  }

 private slots:
  void init() {
    doc_ = new FsmDocument;
    doc_->reset(test::fig2(), {QPointF(0, 0), QPointF(360, 40)});  // 0 → 1, and two parallel edges 1 → 0
    canvas_ = new FsmCanvas(doc_);
    canvas_->resize(900, 600);
    canvas_->show();
    QVERIFY(QTest::qWaitForWindowExposed(canvas_));
  }

  void cleanup() {
    delete canvas_;
    delete doc_;
  }

  void haloWidensWithTheStatesShareOfTheSwarm() {
    const QImage plain = shot();
    canvas_->setLiveOverlay(counts({18, 2}, 20));
    const QImage most = shot();
    canvas_->setLiveOverlay(counts({2, 18}, 20));
    const QImage few = shot();
    canvas_->setLiveOverlay(counts({0, 20}, 20));
    const QImage none = shot();
    const int w_most = halo_above(most, plain, 0), w_few = halo_above(few, plain, 0);
    QVERIFY2(w_few > 0, "a state holding a tenth of the swarm is tinted");
    QVERIFY2(w_most > w_few + 4, qPrintable(QString("%1 vs %2 px").arg(w_most).arg(w_few)));
    QCOMPARE(halo_above(none, plain, 0), 0);  // an empty state has no halo
    // the halo is the state's own colour
    const QRectF n = node(0);
    const QColor mid(most.pixel(at(QPointF(n.center().x(), n.top() - 7 - live_halo_width(0.9) / 2))));
    QVERIFY2(mid.blue() > mid.red() + 60, qPrintable(mid.name()));  // state 0 is blue (0, 114, 178)
  }

  void badgeShowsTheCount() {
    const QRect badge = canvas_->mapFromScene(live_count_badge(node(1))).boundingRect();
    const QImage plain = shot().copy(badge);
    canvas_->setLiveOverlay(counts({8, 12}, 20));
    const QImage twelve = shot().copy(badge);
    canvas_->setLiveOverlay(counts({4, 6}, 10));  // the same share: only the number differs
    const QImage six = shot().copy(badge);
    QVERIFY(twelve != plain);
    QVERIFY(six != twelve);
    // a white pill with dark digits
    int white = 0, dark = 0;
    for (int y = 0; y < twelve.height(); ++y)
      for (int x = 0; x < twelve.width(); ++x) {
        const QColor c(twelve.pixel(x, y));
        if (c == QColor(Qt::white)) ++white;
        if (c.lightness() < 80) ++dark;
      }
    QVERIFY(white > 50);
    QVERIFY(dark > 5);
  }

  void aFlashLightsEveryEdgeOfThePairTakenAndNoOther() {
    FsmLiveState s = counts({10, 10}, 20);
    canvas_->setLiveOverlay(s);
    QImage image = shot();
    QCOMPARE(lit(image, 1, 0), 0);
    const QRgb plain_label_pixel = image.pixel(at(canvas_->edgePoint(1, 0)));
    s.flashes = {{1, 0, 1.0}};  // a robot went from state 1 to state 0
    canvas_->setLiveOverlay(s);
    image = shot();
    QVERIFY2(lit(image, 1, 0) >= 8, qPrintable(QString::number(lit(image, 1, 0))));
    QVERIFY2(lit(image, 1, 1) >= 8, "the parallel edge 1 → 0 lights too");
    QVERIFY2(lit(image, 0, 0) == 0, "the edge 0 → 1 was not taken");
    // the labels stay on top (their boxes are nearly opaque): the middle of a label keeps its colour
    const QColor label(image.pixel(at(canvas_->edgePoint(1, 0))));
    QVERIFY2(near(label, QColor(plain_label_pixel), 30) && !flash_coloured(label), qPrintable(label.name()));
    s.flashes = {{1, 0, 0.0}};  // faded out
    canvas_->setLiveOverlay(s);
    QCOMPARE(lit(shot(), 1, 0), 0);
  }

  void theSelectedRobotsStateIsRinged() {
    auto ringed = [&](const QImage& image, int state) {
      const QRect box = canvas_->mapFromScene(node(state).adjusted(-40, -50, 40, 40)).boundingRect();
      int orange = 0;
      for (int y = box.top(); y <= box.bottom(); ++y)
        for (int x = box.left(); x <= box.right(); ++x)
          if (image.valid(x, y) && near(QColor(image.pixel(x, y)), selected_robot_colour(), 12)) ++orange;
      return orange;
    };
    FsmLiveState s = counts({15, 5}, 20);
    canvas_->setLiveOverlay(s);
    QCOMPARE(ringed(shot(), 1), 0);
    s.selected_robot = 6;
    s.selected_state = 1;
    canvas_->setLiveOverlay(s);
    const QImage image = shot();
    QVERIFY(ringed(image, 1) > 100);
    QCOMPARE(ringed(image, 0), 0);
  }

  void anExportHasNoOverlay() {
    FsmLiveState s = counts({15, 5}, 20);
    s.flashes = {{0, 1, 1.0}, {1, 0, 1.0}};
    s.selected_robot = 0;
    s.selected_state = 0;
    canvas_->setLiveOverlay(s);
    const QRectF graph = canvas_->graphRect();
    QImage image(graph.size().toSize(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
      QPainter p(&image);
      canvas_->paintGraph(&p, QRectF(QPointF(0, 0), graph.size()));
    }
    int marked = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QColor c(image.pixel(x, y));
        if (near(c, QColor(255, 190, 0), 12) || near(c, selected_robot_colour(), 12)) ++marked;
      }
    QCOMPARE(marked, 0);
    QCOMPARE(canvas_->liveOverlay(), s);  // and the canvas still shows it
  }
};

QTEST_MAIN(FsmLiveOverlayTest)
#include "fsm_live_overlay_test.moc"
