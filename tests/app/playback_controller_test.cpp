// The playback controller: single steps, reset, scrubbing history equal to a headless run's poses,
// the final score equal to evaluate_run's, pacing only by speed (never by the wall clock here).
#include <QSignalSpy>
#include <QtTest>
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
