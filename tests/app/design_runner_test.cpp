// The GUI's design runner: a small Chocolate design on the smoke task gives what DesignJob gives
// run directly; a cancel leaves a directory whose resume writes the identical design.json.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/design_runner.h"
#include "core/version.h"
#include "simulation/run_evaluator_threads.h"
#include "tasks/task_catalog.h"
#include "tasks/task_file.h"

using namespace automode;
using namespace automode::studio;

namespace {
constexpr int kTimeoutMs = 120000;
constexpr long kBudget = 900;  // near Chocolate's minimum on smoke (tests/headless/design_cli_test.cpp)

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

DesignSettings settings(uint64_t seed) {
  DesignSettings s;
  s.method = "chocolate";
  s.task_name = "smoke";
  s.task_text = *find_task_text("smoke");
  s.budget = kBudget;
  s.seed = seed;
  s.version = kAutomodeVersion;
  return s;
}

// the reference: the same design run directly, as the CLI does
DesignResult run_directly(const std::string& dir, uint64_t seed) {
  auto job = DesignJob::create(dir, settings(seed));
  if (!job) qFatal("%s", job.error().message.c_str());
  auto task = parse_task_json(job->settings().task_text, "smoke");
  const World world(*task);
  ThreadedRunEvaluator threads(world, 2);
  auto result = job->run(threads);
  if (!result) qFatal("%s", result.error().message.c_str());
  return *result;
}
}  // namespace

class DesignRunnerTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  std::string dir(const char* name) { return (tmp_.path() + "/" + name).toStdString(); }

 private slots:
  void givesTheResultOfDesignJobRunDirectly() {
    const DesignResult direct = run_directly(dir("direct"), 4);
    DesignRunner runner;
    QSignalSpy progress(&runner, &DesignRunner::progress);
    QSignalSpy finished(&runner, &DesignRunner::finished);
    QSignalSpy failed(&runner, &DesignRunner::failed);
    QVERIFY2(runner.start(settings(4), QString::fromStdString(dir("runner")), 2), qPrintable(runner.lastError()));
    QVERIFY(runner.running());
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(failed.count(), 0);
    QVERIFY(!runner.running());
    QCOMPARE(finished.at(0).at(0).toString().toStdString(), direct.best);
    QCOMPARE(finished.at(0).at(1).toDouble(), direct.best_mean_cost);
    QCOMPARE(finished.at(0).at(2).toString().toStdString(), dir("runner"));
    QCOMPARE(slurp(dir("runner") + "/design.json"), slurp(dir("direct") + "/design.json"));
    // progress: runs counted up to what the design used, against the budget
    QVERIFY(progress.count() >= 1);
    long last = 0;
    for (const auto& args : progress) {
      const auto p = args.at(0).value<DesignProgress>();
      QCOMPARE(p.budget, kBudget);
      QVERIFY(p.runs_done >= last);
      last = p.runs_done;
    }
    QCOMPARE(last, direct.runs_used);

    // resuming a finished directory reports its result without running anything
    QVERIFY(runner.resume(QString::fromStdString(dir("runner")), 2));
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(finished.at(1).at(0).toString().toStdString(), direct.best);
    QCOMPARE(finished.at(1).at(1).toDouble(), direct.best_mean_cost);
  }

  void cancelThenResumeGivesTheUninterruptedDesign() {
    run_directly(dir("whole"), 9);
    DesignRunner runner;
    QSignalSpy finished(&runner, &DesignRunner::finished);
    QSignalSpy cancelled(&runner, &DesignRunner::cancelled);
    auto cutter = connect(&runner, &DesignRunner::progress, &runner, [&](const DesignProgress& p) {
      if (p.runs_done >= 20) runner.cancel();
    });
    const QString cut = QString::fromStdString(dir("cut"));
    QVERIFY(runner.start(settings(9), cut, 2));
    QVERIFY(cancelled.wait(kTimeoutMs));
    QCOMPARE(finished.count(), 0);
    QVERIFY(!runner.running());
    QVERIFY2(!std::filesystem::exists(dir("cut") + "/design.json"), "cancelled too late");
    const std::string ledger = slurp(dir("cut") + "/evaluations.csv");
    const long rows = std::count(ledger.begin(), ledger.end(), '\n') - 1;
    QVERIFY(rows >= 20);
    QVERIFY(rows < kBudget - 100);  // stopped within a few runs, not at the end

    disconnect(cutter);
    QVERIFY2(runner.resume(cut, 2), qPrintable(runner.lastError()));
    QVERIFY(finished.wait(kTimeoutMs));
    QCOMPARE(slurp(dir("cut") + "/design.json"), slurp(dir("whole") + "/design.json"));
    QCOMPARE(slurp(dir("cut") + "/log.jsonl"), slurp(dir("whole") + "/log.jsonl"));
  }

  void refusesWhatDesignJobRefuses() {
    DesignRunner runner;
    DesignSettings low = settings(1);
    low.budget = 100;  // below Chocolate's minimum
    QVERIFY(!runner.start(low, QString::fromStdString(dir("low"))));
    QVERIFY(runner.lastError().contains("minimum"));
    QVERIFY(!std::filesystem::exists(dir("low")));
    std::filesystem::create_directories(dir("taken"));
    QVERIFY(!runner.start(settings(1), QString::fromStdString(dir("taken"))));
    QVERIFY(runner.lastError().contains("already exists"));
    QVERIFY(!runner.resume(QString::fromStdString(dir("nothing-here"))));
    QVERIFY(!runner.running());
  }

  void destroyingWhileRunningStopsCleanly() {
    auto runner = std::make_unique<DesignRunner>();
    QVERIFY(runner->start(settings(2), QString::fromStdString(dir("dropped")), 2));
    runner.reset();
    QCoreApplication::processEvents();
    QVERIFY(!std::filesystem::exists(dir("dropped") + "/design.json"));
  }
};

QTEST_MAIN(DesignRunnerTest)
#include "design_runner_test.moc"
