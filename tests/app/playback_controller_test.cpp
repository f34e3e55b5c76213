// The playback controller: single steps, reset, scrubbing history equal to a headless run's poses,
// the final score equal to evaluate_run's, pacing only by speed (never by the wall clock here);
// F at a tick that was never shown equals the headless run's F at that tick.
#include <QSignalSpy>
#include <QtTest>
#include <cmath>
#include <memory>

#include "app/playback_controller.h"
#include "core/fsm/reference_fsms.h"
#include "simulation/evaluation.h"
#include "tasks/task_catalog.h"

using namespace automode;
using namespace automode::studio;

namespace {
constexpr int kTimeoutMs = 60000;

/// waits (on work, not on a clock) until the run thread has done `ticks` ticks
bool wait_for_tick(PlaybackController& p, int ticks) {
  return QTest::qWaitFor([&] { return p.tick() >= ticks; }, kTimeoutMs);
}
}  // namespace

class PlaybackControllerTest : public QObject {
  Q_OBJECT
  std::shared_ptr<const World> world_;
  std::shared_ptr<const Design> design_;

 private slots:
  void initTestCase() {
    auto task = find_task("aac");
    QVERIFY(task.ok());
    world_ = std::make_shared<const World>(*task);
    auto design = parse_design(kFig2Fsm);
    QVERIFY(design.ok());
    design_ = std::make_shared<const Design>(std::move(*design));
  }

  void loadsPausedAtTickZero() {
    PlaybackController p;
    QVERIFY(p.load(world_, design_, 3));
    QCOMPARE(p.tick(), 0);
    QVERIFY(!p.playing());
    QCOMPARE(p.totalTicks(), world_->task.ticks());
    views::ArenaSnapshot s;
    QVERIFY(p.takeSnapshot(s));
    QCOMPARE(static_cast<int>(s.robots.size()), world_->task.robot_count);
    QCOMPARE(s.tick, 0);
  }

  void singleStepsAdvanceOneTickEach() {
    PlaybackController p;
    QVERIFY(p.load(world_, design_, 3));
    for (int i = 0; i < 5; ++i) p.stepOnce();
    QVERIFY(wait_for_tick(p, 5));
    QCOMPARE(p.tick(), 5);
    QCOMPARE(p.historyFrames(), 6);
    QVERIFY(!p.playing());
  }

  void historyMatchesAHeadlessRunAndTheFinalScoreToo() {
    std::vector<std::vector<Pose>> poses;
    auto headless = evaluate_run(*world_, *design_, 11, {}, [&](const Simulation& s) {
      poses.emplace_back(s.poses().begin(), s.poses().end());
    });
    QVERIFY(headless.ok());
    PlaybackController p;
    QSignalSpy finished(&p, &PlaybackController::runFinished);
    QVERIFY(p.load(world_, design_, 11));
    p.setSpeed(PlaybackController::kMaxSpeed);
    p.play();
    QVERIFY(finished.wait(kTimeoutMs));
    QVERIFY(p.finished());
    QCOMPARE(p.finalScore(), headless->score);
    QCOMPARE(finished.at(0).at(0).toDouble(), headless->score);
    QCOMPARE(p.historyFrames(), p.totalTicks() + 1);
    for (int t : {1, 100, p.totalTicks()}) {
      views::ArenaSnapshot s;
      QVERIFY(p.historySnapshot(t, s));
      QCOMPARE(s.tick, t);
      for (size_t i = 0; i < s.robots.size(); ++i) QCOMPARE(s.robots[i].pose, poses[t - 1][i]);
    }
    views::ArenaSnapshot none;
    QVERIFY(!p.historySnapshot(p.totalTicks() + 1, none));
  }

  void resetReturnsToTheSamePlacement() {
    PlaybackController p;
    QVERIFY(p.load(world_, design_, 5));
    views::ArenaSnapshot first;
    QVERIFY(p.historySnapshot(0, first));
    for (int i = 0; i < 10; ++i) p.stepOnce();
    QVERIFY(wait_for_tick(p, 10));
    p.reset();
    QCOMPARE(p.tick(), 0);
    views::ArenaSnapshot again;
    QVERIFY(p.historySnapshot(0, again));
    for (size_t i = 0; i < first.robots.size(); ++i) QCOMPARE(again.robots[i].pose, first.robots[i].pose);
  }

  void unshownTicksHaveTheHeadlessF_data() {
    QTest::addColumn<QString>("task");
    QTest::newRow("aac (count)") << "aac";
    QTest::newRow("lcn (coverage of the final poses)") << "lcn";
    QTest::newRow("foraging (deliveries over the whole run)") << "foraging";
  }
  void unshownTicksHaveTheHeadlessF() {
    QFETCH(QString, task);
    auto t = find_task(task.toStdString());
    QVERIFY(t.ok());
    auto world = std::make_shared<const World>(*t);
    std::vector<double> headless_f;  // F if the run ended at tick k + 1
    auto headless = evaluate_run(*world, *design_, 7, {}, [&](const Simulation& s) {
      headless_f.push_back(s.objective_now().value);
    });
    QVERIFY(headless.ok());
    PlaybackController p;
    QSignalSpy finished(&p, &PlaybackController::runFinished);
    QVERIFY(p.load(world, design_, 7));
    p.setVisualisation(false);  // no snapshot while playing: F is recorded at the last tick only
    p.setSpeed(PlaybackController::kMaxSpeed);
    p.play();
    QVERIFY(finished.wait(kTimeoutMs));
    const std::vector<double> recorded = p.objectiveHistory();
    QVERIFY(std::isnan(recorded[p.totalTicks() / 2]));  // the middle of the run was never shown
    // forwards, then backwards (a fresh measure), then a snapshot's F
    for (int tick : {1, 2, 300, 301, p.totalTicks() / 2, p.totalTicks() - 1, p.totalTicks(), 5, 1}) {
      const ObjectiveResult f = p.objectiveAt(tick);
      QCOMPARE(f.value, headless_f[tick - 1]);
    }
    views::ArenaSnapshot s;
    QVERIFY(p.historySnapshot(450, s));
    QCOMPARE(s.objective, headless_f[449]);
    QVERIFY(std::isnan(p.objectiveAt(p.totalTicks() + 1).value));
  }

  void pauseStopsTheRun() {
    PlaybackController p;
    QVERIFY(p.load(world_, design_, 5));
    p.setSpeed(1000);
    p.play();
    QVERIFY(wait_for_tick(p, 3));
    p.pause();
    QVERIFY(!p.playing());
    const int stopped = p.tick();  // pause() returns once no tick is in progress
    QVERIFY(stopped < p.totalTicks());
    p.stepOnce();  // a paused run takes single steps only: one step is exactly one tick more
    QVERIFY(wait_for_tick(p, stopped + 1));
    QCOMPARE(p.tick(), stopped + 1);
  }
};

QTEST_MAIN(PlaybackControllerTest)
#include "playback_controller_test.moc"
