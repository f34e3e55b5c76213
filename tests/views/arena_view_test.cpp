// ArenaView: it paints, shows the legend, zooms around the cursor, pans by dragging, resets on
// double-click, and keeps trails per robot.
#include <QImage>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QWheelEvent>
#include <QtTest>
#include <memory>

#include "tasks/task_catalog.h"
#include "views/arena_painter.h"
#include "views/arena_view.h"
#include "views/state_colours.h"

using namespace automode;
using namespace automode::views;

namespace {

ArenaSnapshot snapshot_at(int tick, double x) {
  ArenaSnapshot s;
  s.tick = tick;
  s.total_ticks = 1200;
  s.time_s = tick * 0.1;
  s.robots.resize(2);
  s.robots[0].pose = {x, 0.5, 0};
  s.robots[1].pose = {-x, -0.5, 0};
  s.robots[1].state = 1;
  return s;
}

void send_mouse(QWidget& w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w.mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &e);
}

}  // namespace

class ArenaViewTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    auto task = find_task("aac");
    QVERIFY(task.ok());
    world_ = std::make_shared<const World>(*task);
  }

  void grabIsNonEmpty() {
    ArenaView v;
    v.resize(300, 260);
    v.setWorld(world_);
    v.setSnapshot(snapshot_at(1, 0.3));
    const QImage img = v.grab().toImage();
    QVERIFY(!img.isNull());
    QCOMPARE(img.size(), QSize(300, 260) * v.devicePixelRatioF());
    QSet<QRgb> colours;
    for (int y = 0; y < img.height(); y += 3)
      for (int x = 0; x < img.width(); x += 3) colours.insert(img.pixel(x, y));
    QVERIFY(colours.size() > 5);  // background, floor, patches, walls, robots
  }

  void legendHasOneSwatchPerState() {
    ArenaView v;
    v.resize(320, 320);
    v.setWorld(world_);
    const QPointF probe = v.legendSwatchRect(1).center();
    QVERIFY(QColor(v.grab().toImage().pixel(probe.toPoint())) != state_colour(1));
    v.setStateLabels({"0 exploration", "1 stop", "2 attraction"});
    QCOMPARE(v.stateLabels().size(), 3);
    const QImage img = v.grab().toImage();
    for (int row = 0; row < 3; ++row)
      QCOMPARE(QColor(img.pixel(v.legendSwatchRect(row).center().toPoint())), state_colour(row));
  }

  void wheelZoomsAroundTheCursor() {
    ArenaView v;
    v.resize(400, 400);
    v.setWorld(world_);
    v.grab();  // lays the transform out for the widget's size
    QSignalSpy changed(&v, &ArenaView::viewChanged);
    const QPointF cursor(300, 120);
    const QPointF world = v.transform().toWorld(cursor);
    QWheelEvent e(cursor, v.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                  Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&v, &e);
    QVERIFY(v.transform().zoom() > 1.0);
    QCOMPARE(changed.count(), 1);
    const QPointF again = v.transform().toPixel(world);
    QVERIFY(std::abs(again.x() - cursor.x()) < 1e-6 && std::abs(again.y() - cursor.y()) < 1e-6);
  }

  void dragPansAndDoubleClickResets() {
    ArenaView v;
    v.resize(400, 400);
    v.setWorld(world_);
    v.grab();
    const QPointF centre_px = v.transform().toPixel({0, 0});
    send_mouse(v, QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseMove, {130, 80}, Qt::NoButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, {130, 80}, Qt::LeftButton, Qt::NoButton);
    QCOMPARE(v.transform().toPixel({0, 0}), centre_px + QPointF(30, -20));
    send_mouse(v, QEvent::MouseButtonDblClick, {50, 50}, Qt::LeftButton, Qt::LeftButton);
    QCOMPARE(v.transform().toPixel({0, 0}), centre_px);
    QCOMPARE(v.transform().zoom(), 1.0);
  }

  void trailsGrowPerTickAndRestartOnAnEarlierTick() {
    ArenaView v;
    v.setWorld(world_);
    v.setSnapshot(snapshot_at(1, 0.1));
    v.setSnapshot(snapshot_at(2, 0.2));
    v.setSnapshot(snapshot_at(2, 0.2));  // the same tick again: nothing added
    QCOMPARE(v.trails().size(), size_t(2));
    QCOMPARE(v.trails()[0].size(), 2);
    QCOMPARE(v.trails()[1].back(), QPointF(-0.2, -0.5));
    v.setSnapshot(snapshot_at(1, 0.4));  // a new run or a seek backwards
    QCOMPARE(v.trails()[0].size(), 1);
    v.clearTrails();
    QCOMPARE(v.trails()[0].size(), 0);
    v.setSnapshot(snapshot_at(1, 0.4));
    QCOMPARE(v.trails()[0].size(), 1);
  }

  void aClickSelectsTheRobotUnderItAndRingsIt() {
    ArenaView v;
    v.resize(400, 400);
    v.setWorld(world_);
    v.setSnapshot(snapshot_at(1, 0.3));
    v.grab();
    QSignalSpy selected(&v, &ArenaView::robotSelected);
    const QPointF robot1 = v.transform().toPixel({-0.3, -0.5});
    // the ring: pixels of the selection colour round the disc, only once selected
    auto ring_pixels = [&] {
      const QImage img = v.grab().toImage();
      int n = 0;
      for (int dy = -20; dy <= 20; ++dy)
        for (int dx = -20; dx <= 20; ++dx) {
          const QColor c(img.pixel((robot1 + QPointF(dx, dy)).toPoint()));
          const QColor ring = selected_robot_colour();
          if (std::abs(c.red() - ring.red()) < 12 && std::abs(c.green() - ring.green()) < 12 &&
              std::abs(c.blue() - ring.blue()) < 12)
            ++n;
        }
      return n;
    };
    QCOMPARE(ring_pixels(), 0);
    send_mouse(v, QEvent::MouseButtonPress, robot1 + QPointF(2, 1), Qt::LeftButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, robot1 + QPointF(2, 1), Qt::LeftButton, Qt::NoButton);
    QCOMPARE(v.selectedRobot(), 1);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected[0][0].toInt(), 1);
    QVERIFY(ring_pixels() > 20);
    // a drag that starts on a robot pans and keeps the selection
    const QPointF robot0 = v.transform().toPixel({0.3, 0.5});
    send_mouse(v, QEvent::MouseButtonPress, robot0, Qt::LeftButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseMove, robot0 + QPointF(40, 0), Qt::NoButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, robot0 + QPointF(40, 0), Qt::LeftButton, Qt::NoButton);
    QCOMPARE(v.selectedRobot(), 1);
    // a click on empty floor clears it
    send_mouse(v, QEvent::MouseButtonPress, {200, 380}, Qt::LeftButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, {200, 380}, Qt::LeftButton, Qt::NoButton);
    QCOMPARE(v.selectedRobot(), -1);
    QCOMPARE(selected.count(), 2);
  }

  void followKeepsTheSelectedRobotCentredUntilTheUserDrags() {
    ArenaView v;
    v.resize(400, 300);
    v.setWorld(world_);
    v.setSnapshot(snapshot_at(1, 0.3));
    v.grab();
    v.setSelectedRobot(0);
    QSignalSpy follow(&v, &ArenaView::followChanged);
    v.setFollowSelected(true);
    const QPointF centre = v.transform().viewport().center();
    auto offset = [&](double x, double y) { return (v.transform().toPixel({x, y}) - centre).manhattanLength(); };
    QVERIFY(offset(0.3, 0.5) < 1e-6);
    v.setSnapshot(snapshot_at(2, 0.6));
    QVERIFY(offset(0.6, 0.5) < 1e-6);
    // zooming with the wheel (off the robot) keeps it in the middle
    QWheelEvent wheel(QPointF(50, 50), v.mapToGlobal(QPointF(50, 50)), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&v, &wheel);
    QVERIFY(v.transform().zoom() > 1.3);
    QVERIFY(offset(0.6, 0.5) < 1e-6);
    send_mouse(v, QEvent::MouseButtonPress, {100, 100}, Qt::LeftButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseMove, {150, 100}, Qt::NoButton, Qt::LeftButton);
    send_mouse(v, QEvent::MouseButtonRelease, {150, 100}, Qt::LeftButton, Qt::NoButton);
    QVERIFY(!v.followSelected());
    QCOMPARE(follow.count(), 2);
    QCOMPARE(follow[1][0].toBool(), false);
    const QPointF pan = v.transform().pan();
    v.setSnapshot(snapshot_at(3, -0.4));
    QCOMPARE(v.transform().pan(), pan);  // no longer followed
    QVERIFY(offset(-0.4, 0.5) > 20);
    v.setFollowSelected(true);
    v.setSelectedRobot(-1);  // nothing selected: nothing followed
    QVERIFY(!v.followSelected());
  }

  void overlaysRoundTrip() {
    ArenaView v;
    QCOMPARE(v.overlays(), ArenaOverlays{});
    v.setOverlays({true, false, true, false});
    QVERIFY(v.overlays().proximity_rays && v.overlays().trails && !v.overlays().region && !v.overlays().rab_links);
  }

 private:
  std::shared_ptr<const World> world_;
};

QTEST_MAIN(ArenaViewTest)
#include "arena_view_test.moc"
