// Frames between ticks: poses move linearly, headings along the shorter arc, the rest stays.
#include <QtTest>
#include <cmath>
#include <numbers>

#include "views/snapshot_interpolation.h"

using namespace automode;
using namespace automode::views;

namespace {
ArenaSnapshot two_robots(int tick, Pose a, Pose b) {
  ArenaSnapshot s;
  s.tick = tick;
  s.objective = tick * 10;
  s.robots.resize(2);
  s.robots[0].pose = a;
  s.robots[1].pose = b;
  s.robots[0].state = tick;
  return s;
}
}  // namespace

class SnapshotInterpolationTest : public QObject {
  Q_OBJECT

 private slots:
  void endsAreTheTwoTicks() {
    const auto from = two_robots(4, {0, 0, 0}, {1, 1, 1});
    const auto to = two_robots(5, {0.1, -0.2, 0.5}, {1, 1, 1});
    QCOMPARE(interpolate_snapshots(from, to, 0).robots[0].pose, from.robots[0].pose);
    const Pose end = interpolate_snapshots(from, to, 1).robots[0].pose;
    QCOMPARE(end.x, 0.1);
    QCOMPARE(end.y, -0.2);
    QCOMPARE(end.theta, 0.5);
  }

  void midwayIsTheMidpointAndTheRestIsTheEarlierTick() {
    const auto from = two_robots(4, {0, 0, 0}, {1, 1, 1});
    const auto to = two_robots(5, {0.1, -0.2, 0.5}, {1, 1, 1});
    const auto mid = interpolate_snapshots(from, to, 0.5);
    QCOMPARE(mid.robots[0].pose.x, 0.05);
    QCOMPARE(mid.robots[0].pose.y, -0.1);
    QCOMPARE(mid.robots[0].pose.theta, 0.25);
    QCOMPARE(mid.tick, 4);
    QCOMPARE(mid.objective, 40.0);
    QCOMPARE(mid.robots[0].state, 4);
    QCOMPARE(interpolate_snapshots(from, to, 7).robots[0].pose.x, 0.1);  // alpha clamped to 1
  }

  void headingsTurnTheShortWayAcrossPi() {
    const auto from = two_robots(1, {0, 0, 3.0}, {0, 0, 0});
    const auto to = two_robots(2, {0, 0, -3.0}, {0, 0, 0});
    const double mid = interpolate_snapshots(from, to, 0.5).robots[0].pose.theta;
    QVERIFY2(std::fabs(std::fabs(mid) - std::numbers::pi) < 1e-12, qPrintable(QString::number(mid)));
  }

  void differentSwarmsAreNotBlended() {
    auto from = two_robots(1, {0, 0, 0}, {0, 0, 0});
    from.robots.pop_back();
    const auto to = two_robots(2, {1, 1, 1}, {1, 1, 1});
    QCOMPARE(interpolate_snapshots(from, to, 0.5).robots.size(), size_t{2});
    QCOMPARE(interpolate_snapshots(from, to, 0.5).robots[0].pose.x, 1.0);
  }
};

QTEST_MAIN(SnapshotInterpolationTest)
#include "snapshot_interpolation_test.moc"
