// The seed test runner: the same scores as evaluate_seeds, progress up to the total, the result
// on the GUI thread, cancel and destruction while running.
#include <QSignalSpy>
#include <QtTest>
#include <memory>

#include "app/seed_test_runner.h"
#include "simulation/design.h"
#include "simulation/evaluation.h"
#include "tasks/task_catalog.h"

using namespace automode;
using namespace automode::studio;

namespace {
const QString kFsm =
    "--nstates 3 --s0 0 --rwm0 52 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.8 --n0x1 0 --c0x1 2 --p0x1 0.69 --s1 3 --n1 3 "
    "--n1x0 1 --c1x0 3 --p1x0 9 --w1x0 13.48 --n1x1 0 --c1x1 3 --p1x1 4 --w1x1 7.78 --n1x2 0 --c1x2 2 --p1x2 0.84 "
    "--s2 1 --n2 1 --n2x0 0 --c2x0 1 --p2x0 0.32";
constexpr int kTimeoutMs = 60000;
}  // namespace

class SeedTestRunnerTest : public QObject {
  Q_OBJECT
  std::shared_ptr<const World> world_;

 private slots:
  void initTestCase() {
    auto task = find_task("smoke");
    QVERIFY(task.ok());
    world_ = std::make_shared<const World>(*task);
  }

  void givesTheScoresOfEvaluateSeeds() {
    SeedTestRunner runner;
    QSignalSpy progress(&runner, &SeedTestRunner::progress);
    QSignalSpy finished(&runner, &SeedTestRunner::finished);
    QVERIFY(runner.start(world_, kFsm, 7, 3, 2));
    QVERIFY(runner.running());
    QVERIFY(!runner.start(world_, kFsm, 7, 3, 2));  // one test at a time
    QVERIFY(finished.wait(kTimeoutMs));
    QVERIFY(!runner.running());
    const auto r = finished.at(0).at(0).value<SeedTestResult>();

    auto design = parse_design(kFsm.toStdString());
    QVERIFY(design.ok());
    const auto expected = evaluate_seeds(*world_, *design, {7, 8, 9}, 1);
    QCOMPARE(r.seeds, (std::vector<quint64>{7, 8, 9}));
    QCOMPARE(r.scores.size(), size_t(3));
    for (size_t k = 0; k < 3; ++k) {
      QVERIFY(expected[k].ok());
      QCOMPARE(r.scores[k], expected[k]->score);  // exactly: a score depends only on its seed
    }
    QCOMPARE(r.mean, mean_of(r.scores));
    QCOMPARE(r.median, median_of(r.scores));
    QCOMPARE(r.design, kFsm);
    QCOMPARE(r.task_id, QString("smoke"));
    QVERIFY(r.failures.empty());
    QVERIFY(!r.cancelled);
    QVERIFY(r.wall_seconds > 0);

    // progress counts up to the total, never beyond
    QVERIFY(progress.count() >= 1);
    int last = 0;
    for (const auto& args : progress) {
      QCOMPARE(args.at(1).toInt(), 3);
      QVERIFY(args.at(0).toInt() > last);
      last = args.at(0).toInt();
    }
    QCOMPARE(last, 3);
  }

  void refusesBadInput() {
    SeedTestRunner runner;
    QVERIFY(!runner.start(world_, "--nstates 9", 1, 3, 1));
    QVERIFY(!runner.lastError().isEmpty());
    QVERIFY(!runner.start(nullptr, kFsm, 1, 3, 1));
    QVERIFY(!runner.start(world_, kFsm, 1, 0, 1));
    QVERIFY(!runner.running());
  }

  void cancelStopsEarlyWithTheSeedsDone() {
    SeedTestRunner runner;
    QSignalSpy finished(&runner, &SeedTestRunner::finished);
    connect(&runner, &SeedTestRunner::progress, &runner, [&] { runner.cancel(); });
    QVERIFY(runner.start(world_, kFsm, 1, 400, 2));
    QVERIFY(finished.wait(kTimeoutMs));
    const auto r = finished.at(0).at(0).value<SeedTestResult>();
    QVERIFY(r.cancelled);
    QVERIFY(r.seeds.size() < 400);
    QCOMPARE(r.scores.size(), r.seeds.size());
    QVERIFY(!r.seeds.empty());
    QCOMPARE(r.seeds.front(), quint64(1));
    // the runner is ready for the next test
    QVERIFY(runner.start(world_, kFsm, 1, 1, 1));
    QVERIFY(finished.wait(kTimeoutMs));
  }

  void destroyingWhileRunningStopsCleanly() {
    auto runner = std::make_unique<SeedTestRunner>();
    QVERIFY(runner->start(world_, kFsm, 1, 400, 2));
    runner.reset();  // joins after the runs in flight; no signal reaches a dead object
    QCoreApplication::processEvents();
  }
};

QTEST_MAIN(SeedTestRunnerTest)
#include "seed_test_runner_test.moc"
