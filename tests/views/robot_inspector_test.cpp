// The robot inspector: what it says of a robot at a live tick (state, pose, the 8 proximity and 8
// light readings, ground, neighbours, attraction vector, wheels, last transitions), what it says at
// a scrubbed tick (no readings recorded), its follow switch, and its layout in wide and tall docks.
// Also: take_snapshot copies those readings from a real run.
#include <QCheckBox>
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

#include "core/fsm/reference_fsms.h"
#include "simulation/simulation.h"
#include "tasks/task_catalog.h"
#include "views/arena_snapshot.h"
#include "views/robot_inspector.h"

using namespace automode;
using namespace automode::views;

namespace {

ArenaSnapshot live_snapshot() {
  ArenaSnapshot s;
  s.tick = 130;
  s.time_s = 13;
  s.robots.resize(2);
  RobotSnapshot& r = s.robots[1];
  r.pose = {0.25, -0.5, 3.14159265 / 2};
  r.state = 1;
  r.proximity = {0.5, 0, 0, 0, 0, 0, 0, 0.75};
  r.readings.recorded = true;
  r.readings.light = {0, 0, 0.25, 0, 0, 0, 0, 0};
  r.readings.ground = {0.02, 0.03, 0.01};
  r.readings.ground_decision = 0;
  r.readings.neighbours = 3;
  r.readings.attraction = {0.01, 0.01};
  r.readings.wheels = {0.1, -0.05};
  return s;
}

const std::vector<RobotTransition> kLast = {{120, 0, 1}, {80, 1, 0}};

}  // namespace

class RobotInspectorTest : public QObject {
  Q_OBJECT

 private slots:
  void showsTheRobotAtALiveTick() {
    RobotInspector inspector;
    inspector.setStateLabels({"S0 exploration", "S1 stop"});
    inspector.showRobot(1, live_snapshot(), kLast);
    QCOMPARE(inspector.robot(), 1);
    QVERIFY(inspector.field("title").contains("Robot 2 of 2"));
    QCOMPARE(inspector.field("state"), QString("S1 stop"));
    QVERIFY(inspector.field("pose").contains("0.250") && inspector.field("pose").contains("-0.500"));
    QVERIFY(inspector.field("pose").contains("90°"));
    // eight proximity readings, in sensor order
    QCOMPARE(inspector.field("proximity"), QString("0.50 0.00 0.00 0.00\n0.00 0.00 0.00 0.75"));
    QCOMPARE(inspector.field("light"), QString("0.00 0.00 0.25 0.00\n0.00 0.00 0.00 0.00"));
    QVERIFY(inspector.field("ground").startsWith("black"));
    QCOMPARE(inspector.field("neighbours"), QString("3"));
    QVERIFY(inspector.field("note").isEmpty());
    QCOMPARE(inspector.field("attraction"), QString("0.0141 at 45°"));
    QVERIFY(inspector.field("wheels").contains("0.100") && inspector.field("wheels").contains("-0.050"));
    // newest first, with tick, time and state names
    const QStringList lines = inspector.field("transitions").split('\n');
    QCOMPARE(lines.size(), 2);
    QVERIFY(lines[0].contains("tick 120") && lines[0].contains("12.0 s") && lines[0].contains("S0 exploration → S1 stop"));
    QVERIFY(lines[1].contains("tick 80") && lines[1].contains("S1 stop → S0 exploration"));
  }

  void saysSoWhenAScrubbedTickHasNoReadings() {
    RobotInspector inspector;
    ArenaSnapshot s = live_snapshot();
    s.robots[1].readings.recorded = false;  // as PlaybackController::historySnapshot builds it
    inspector.showRobot(1, s, kLast);
    for (const char* name : {"proximity", "light", "ground", "neighbours", "attraction", "wheels"})
      QCOMPARE(inspector.field(name), QString("–"));
    QVERIFY(inspector.field("note").contains("not recorded at this tick"));
    // what the history does hold is still shown
    QCOMPARE(inspector.field("state"), QString("S1"));
    QVERIFY(inspector.field("pose").contains("0.250"));
    QVERIFY(inspector.field("transitions").contains("tick 120"));
  }

  void noRobotShowsTheHint() {
    RobotInspector inspector;
    inspector.showRobot(1, live_snapshot(), kLast);
    inspector.showRobot(5, live_snapshot(), {});  // out of range (another task)
    QCOMPARE(inspector.robot(), -1);
    QVERIFY(inspector.field("title").contains("click one in the arena"));
    QVERIFY(inspector.field("proximity").isEmpty());
    inspector.showRobot(0, live_snapshot(), {});
    QCOMPARE(inspector.field("transitions"), QString("none yet"));
  }

  void followSwitchSignals() {
    RobotInspector inspector;
    inspector.showRobot(1, live_snapshot(), {});
    QSignalSpy follow(&inspector, &RobotInspector::followChanged);
    auto* box = inspector.findChild<QCheckBox*>();
    QVERIFY(box && box->isEnabled());
    box->click();
    QCOMPARE(follow.count(), 1);
    QCOMPARE(follow[0][0].toBool(), true);
    QVERIFY(inspector.follow());
    inspector.setFollow(false);
    QCOMPARE(follow.count(), 2);
  }

  void columnsWhenWideOneColumnWhenTall() {
    RobotInspector inspector;
    inspector.showRobot(1, live_snapshot(), kLast);
    auto pos = [&](const char* name) {
      const QLabel* l = inspector.findChild<QLabel*>(name);
      return l->mapTo(&inspector, QPoint(0, 0));
    };
    inspector.resize(1000, 220);  // a bottom dock
    inspector.show();
    QVERIFY(QTest::qWaitForWindowExposed(&inspector));
    QTRY_VERIFY(pos("proximity").x() > pos("state").x() + 100);
    QVERIFY(pos("transitions").x() > pos("proximity").x());
    inspector.resize(300, 700);  // a side dock
    QTRY_VERIFY(pos("proximity").y() > pos("attraction").y());
    QVERIFY(pos("transitions").y() > pos("light").y());
  }

  void takeSnapshotCopiesTheReadingsOfARun() {
    auto task = find_task("aac");
    QVERIFY(task.ok());
    const World world(*task);
    auto design = parse_design(kFig2Fsm);
    QVERIFY(design.ok());
    auto sim = Simulation::create(world, *design, 7);
    QVERIFY(sim.ok());
    Simulation& run = **sim;
    for (int t = 0; t < 50; ++t) run.step();
    const ArenaSnapshot s = take_snapshot(run, world.task.tick_s);
    bool heard = false;
    for (int i = 0; i < static_cast<int>(s.robots.size()); ++i) {
      const RobotReadings& m = s.robots[static_cast<size_t>(i)].readings;
      QVERIFY(m.recorded);
      QVERIFY(m.light == run.readings(i).light);
      QVERIFY(m.ground == run.readings(i).ground);
      QCOMPARE(m.ground_decision, run.processing(i).ground());
      QCOMPARE(m.neighbours, run.processing(i).neighbours());
      QVERIFY(m.attraction == run.processing(i).rab_vector(1.0));
      QVERIFY(m.wheels == run.command(i));
      heard = heard || m.neighbours > 0;
    }
    QVERIFY(heard);  // twenty robots in a small arena hear one another
  }
};

QTEST_MAIN(RobotInspectorTest)
#include "robot_inspector_test.moc"
