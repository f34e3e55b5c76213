// The live link between the swarm and the PFSM: counts per state follow the tick shown; the
// transitions taken between two shown ticks are read from the history (also one that a snapshot
// diff cannot see, out and back again); flashes fade after about 0.3 s; a scrub backwards lists
// only the transitions up to the tick shown; a network has no counts. Then the studio's own
// pieces: a run in the arena panel, a click on a robot, the inspector, the ring in the graph and
// "follow".
#include <QCheckBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QtTest>
#include <memory>

#include "app/arena_panel.h"
#include "app/live_link.h"
#include "core/fsm/reference_fsms.h"
#include "tasks/task_catalog.h"
#include "views/arena_view.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/robot_inspector.h"

using namespace automode;
using namespace automode::studio;
using views::ArenaSnapshot;
using views::RobotTransition;

namespace {

constexpr int kTimeoutMs = 60000;

/// a made-up run of three robots: states per tick, as PlaybackController's history keeps them
struct FakeHistory {
  std::vector<std::vector<int>> ticks;
  LiveLink::StatesSource source() {
    return [this](int first, int last, std::vector<int>& out) {
      out.clear();
      if (first < 0 || last >= static_cast<int>(ticks.size())) return false;
      for (int t = first; t <= last; ++t) out.insert(out.end(), ticks[t].begin(), ticks[t].end());
      return true;
    };
  }
  ArenaSnapshot at(int tick, uint64_t seed = 1) const {
    ArenaSnapshot s;
    s.tick = tick;
    s.time_s = tick * 0.1;
    s.seed = seed;
    s.robots.resize(ticks[tick].size());
    for (size_t i = 0; i < s.robots.size(); ++i) s.robots[i].state = ticks[tick][i];
    return s;
  }
};

FakeHistory three_robots() {
  FakeHistory h;
  h.ticks = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 1, 1}};
  // robot 0: 0 → 1 at tick 2, 1 → 0 at tick 4 (out and back between shown ticks 0 and 5)
  // robot 2: 0 → 1 at tick 3; robot 1: 0 → 1 at tick 6
  return h;
}

Design fsm_design(int states) {
  Design d;
  d.kind = Design::Kind::Fsm;
  d.fsm.states.resize(static_cast<size_t>(states));
  return d;
}

bool has_flash(const views::FsmLiveState& s, int from, int to) {
  for (const auto& f : s.flashes)
    if (f.from == from && f.to == to && f.strength > 0) return true;
  return false;
}

void click(QWidget& w, QPointF pos) {
  QMouseEvent press(QEvent::MouseButtonPress, pos, w.mapToGlobal(pos), Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &press);
  QMouseEvent release(QEvent::MouseButtonRelease, pos, w.mapToGlobal(pos), Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &release);
}

}  // namespace

class LiveLinkTest : public QObject {
  Q_OBJECT

 private slots:
  void countsFollowTheTickShown() {
    FakeHistory h = three_robots();
    LiveLink link;
    link.setStatesSource(h.source());
    link.setDesign(fsm_design(3), {"S0", "S1", "S2"});
    QVERIFY(!link.overlay().active());  // nothing shown yet
    link.showFrame(h.at(0));
    QCOMPARE(link.overlay().counts, (std::vector<int>{3, 0, 0}));  // one entry per state of the design
    QCOMPARE(link.overlay().robots, 3);
    link.showFrame(h.at(3));
    QCOMPARE(link.overlay().counts, (std::vector<int>{1, 2, 0}));
  }

  void transitionsBetweenShownTicksComeFromTheHistory() {
    FakeHistory h = three_robots();
    LiveLink link;
    link.setStatesSource(h.source());
    link.setDesign(fsm_design(2), {});
    link.showFrame(h.at(0));
    link.showFrame(h.at(5));  // at high speed several ticks pass between two shown ones
    // robot 0 is in state 0 at both shown ticks, yet went out and back
    QCOMPARE(link.transitions(0), (std::vector<RobotTransition>{{4, 1, 0}, {2, 0, 1}}));
    QCOMPARE(link.transitions(1), std::vector<RobotTransition>{});
    QCOMPARE(link.transitions(2), (std::vector<RobotTransition>{{3, 0, 1}}));
    QVERIFY(has_flash(link.overlay(), 0, 1));
    QVERIFY(has_flash(link.overlay(), 1, 0));
    QCOMPARE(link.overlay().flashes.size(), size_t(2));  // one per pair of states, however many robots
  }

  void flashesFadeAfterAboutAThirdOfASecond() {
    FakeHistory h = three_robots();
    LiveLink link;
    link.setStatesSource(h.source());
    link.showFrame(h.at(1));
    QElapsedTimer wall;
    wall.start();
    link.showFrame(h.at(2));
    QCOMPARE(link.overlay().flashes.size(), size_t(1));
    QVERIFY(link.overlay().flashes[0].strength > 0.8);
    QSignalSpy changed(&link, &LiveLink::overlayChanged);
    QTRY_VERIFY_WITH_TIMEOUT(link.overlay().flashes.empty(), 2000);
    QVERIFY(wall.elapsed() >= LiveLink::kFlashMs - 20);
    QVERIFY2(changed.count() >= 1, "the fading flash repaints the overlay");
  }

  void scrubbingBackListsOnlyTransitionsUpToTheTick() {
    FakeHistory h = three_robots();
    LiveLink link;
    link.setStatesSource(h.source());
    link.showFrame(h.at(0));
    link.showFrame(h.at(6));
    QCOMPARE(link.transitions(1).size(), size_t(1));
    link.showFrame(h.at(3));  // the slider dragged back
    QCOMPARE(link.transitions(0), (std::vector<RobotTransition>{{2, 0, 1}}));
    QCOMPARE(link.transitions(1), std::vector<RobotTransition>{});
    QCOMPARE(link.transitions(2), (std::vector<RobotTransition>{{3, 0, 1}}));
    QVERIFY(link.overlay().flashes.empty());  // going back is not taking a transition
    QCOMPARE(link.overlay().counts[1], 2);
    link.showFrame(h.at(0, 2));  // another seed: another run
    QCOMPARE(link.transitions(0), std::vector<RobotTransition>{});
  }

  void withoutAHistoryShownTicksAreDiffed() {
    FakeHistory h = three_robots();
    LiveLink link;
    link.showFrame(h.at(0));
    link.showFrame(h.at(3));
    QCOMPARE(link.transitions(0), (std::vector<RobotTransition>{{3, 0, 1}}));  // dated at the shown tick
    QCOMPARE(link.transitions(2), (std::vector<RobotTransition>{{3, 0, 1}}));
  }

  void aNetworkHasNoCounts() {
    FakeHistory h = three_robots();
    LiveLink link;
    Design network;
    network.kind = Design::Kind::Network;
    link.setDesign(network, {"network"});
    link.showFrame(h.at(2));
    QVERIFY(!link.overlay().active());
  }

  void theStudiosRunClickAndInspector() {
    auto task = find_task("aac");
    QVERIFY(task.ok());
    auto world = std::make_shared<const World>(*task);
    auto parsed = parse_design(kFig2Fsm);
    QVERIFY(parsed.ok());
    auto design = std::make_shared<const Design>(std::move(*parsed));

    views::FsmDocument doc;
    doc.reset(design->fsm);
    views::FsmCanvas canvas(&doc);
    views::RobotInspector inspector;
    ArenaPanel arena;
    arena.resize(700, 600);
    arena.show();
    QVERIFY(QTest::qWaitForWindowExposed(&arena));
    LiveLink link;
    link.attach(&arena, &canvas, &inspector);
    link.setDesign(*design, {"S0 attraction", "S1 stop"});
    arena.setWorld(world);
    arena.setDesign(design, {"S0 attraction", "S1 stop"});
    QTRY_VERIFY(link.overlay().active());

    // a few ticks, one at a time (each shown): the counts are the shown snapshot's, on the canvas too
    auto step_to = [&](int tick) {
      while (arena.view()->snapshot()->tick < tick) {
        const int next = arena.view()->snapshot()->tick + 1;
        arena.playback()->stepOnce();
        if (!QTest::qWaitFor([&] { return arena.view()->snapshot()->tick >= next; }, kTimeoutMs)) return false;
      }
      return true;
    };
    QTRY_VERIFY(arena.view()->snapshot().has_value());
    QVERIFY(step_to(40));
    const ArenaSnapshot s = *arena.view()->snapshot();
    std::vector<int> expected(2, 0);
    for (const auto& r : s.robots) ++expected[static_cast<size_t>(r.state)];
    QCOMPARE(link.overlay().counts, expected);
    QCOMPARE(canvas.liveOverlay().counts, expected);
    // each robot's list: its state changes in the history, newest first, at most kKeptTransitions
    const std::vector<int> history = arena.playback()->historyStates(0, 40);
    const size_t n = s.robots.size();
    QCOMPARE(history.size(), 41 * n);
    int changes = 0;
    for (size_t i = 0; i < n; ++i) {
      std::vector<RobotTransition> want;
      for (size_t t = 40; t >= 1; --t)
        if (history[t * n + i] != history[(t - 1) * n + i])
          want.push_back({static_cast<int>(t), history[(t - 1) * n + i], history[t * n + i]});
      changes += static_cast<int>(want.size());
      if (want.size() > size_t(LiveLink::kKeptTransitions)) want.resize(LiveLink::kKeptTransitions);
      QCOMPARE(link.transitions(static_cast<int>(i)), want);
    }
    QVERIFY(changes > 0);

    // a click on robot 4 selects it: ringed state in the graph, the inspector filled
    const int robot = 3;
    const Pose& p = s.robots[robot].pose;
    click(*arena.view(), arena.view()->transform().toPixel({p.x, p.y}));
    QCOMPARE(arena.view()->selectedRobot(), robot);
    QCOMPARE(link.overlay().selected_robot, robot);
    QCOMPARE(link.overlay().selected_state, s.robots[robot].state);
    QCOMPARE(inspector.robot(), robot);
    QVERIFY(inspector.field("title").contains("Robot 4"));
    QCOMPARE(inspector.field("neighbours"), QString::number(s.robots[robot].readings.neighbours));

    // follow: the inspector's switch centres the arena on the robot, tick after tick
    inspector.findChild<QCheckBox*>()->click();
    QVERIFY(arena.view()->followSelected());
    QVERIFY(step_to(50));
    const Pose& q = arena.view()->snapshot()->robots[robot].pose;
    const QPointF centre = arena.view()->transform().viewport().center();
    QVERIFY((arena.view()->transform().toPixel({q.x, q.y}) - centre).manhattanLength() < 1.0);
    QCOMPARE(inspector.field("title"), QString("Robot 4 of %1 · tick 50").arg(n));
    QVERIFY(inspector.field("note").isEmpty());

    // scrubbed back to a tick that was shown live: its readings are still there
    inspector.findChild<QCheckBox*>()->click();  // follow off
    arena.timeSlider()->setValue(45);
    QTRY_COMPARE(inspector.field("title"), QString("Robot 4 of %1 · tick 45").arg(n));
    QVERIFY(!arena.view()->snapshot()->robots[robot].readings.recorded);  // the history has none
    QVERIFY(link.recorded(45));
    QVERIFY(inspector.field("note").isEmpty());
    QVERIFY(inspector.field("proximity").contains("0."));
  }

  void aScrubbedTickNeverShownLiveHasNoReadings() {
    FakeHistory h = three_robots();
    LiveLink link;
    views::RobotInspector inspector;
    link.attach(nullptr, nullptr, &inspector);
    link.setStatesSource(h.source());
    ArenaSnapshot live = h.at(0);
    for (auto& r : live.robots) r.readings.recorded = true;
    link.showFrame(live);
    link.selectRobot(2);
    QVERIFY(inspector.field("note").isEmpty());
    link.showFrame(h.at(4));  // scrubbed to (the history only: no readings)
    QVERIFY(!link.recorded(4));
    QCOMPARE(inspector.field("neighbours"), QString("–"));
    QVERIFY(inspector.field("note").contains("not recorded"));
    QVERIFY(inspector.field("transitions").contains("tick 3"));
    link.showFrame(live);  // a live tick 0 again: another run, nothing kept from the old one
    QVERIFY(link.recorded(0));
    QVERIFY(!link.recorded(4));
  }
};

QTEST_MAIN(LiveLinkTest)
#include "live_link_test.moc"
