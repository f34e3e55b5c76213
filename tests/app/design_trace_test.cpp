// A design's convergence read from its directory: the best's estimate after every race step and
// each race's elites, from log.jsonl and evaluations.csv, the same for a finished directory and
// for one followed while it is cancelled and resumed (the resume rewrites its log).
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/design_runner.h"
#include "app/design_trace.h"
#include "core/version.h"
#include "simulation/design.h"
#include "simulation/run_evaluator_threads.h"
#include "tasks/task_catalog.h"
#include "tasks/task_file.h"

using namespace automode;
using namespace automode::studio;

namespace {
constexpr int kTimeoutMs = 120000;

DesignSettings settings() {
  DesignSettings s;
  s.method = "chocolate";
  s.task_name = "smoke";
  s.task_text = *find_task_text("smoke");
  s.budget = 900;
  s.seed = 5;
  s.version = kAutomodeVersion;
  return s;
}

void read_all(DesignTrace& t) {
  for (int k = 0; k < 1000 && (t.update() || !t.caughtUp()); ++k) {
  }
}

nlohmann::json design_json(const QString& dir) {
  std::ifstream in((dir + "/design.json").toStdString());
  return nlohmann::json::parse(in);
}

bool same(const std::vector<ConvergencePoint>& a, const std::vector<ConvergencePoint>& b) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k)
    if (a[k].runs != b[k].runs || a[k].cost != b[k].cost || a[k].iteration != b[k].iteration || a[k].candidate != b[k].candidate)
      return false;
  return true;
}
}  // namespace

class DesignTraceTest : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;

 private slots:
  void aFinishedDesignsConvergenceEndsAtItsResult() {
    const QString dir = tmp_.path() + "/whole";
    auto job = DesignJob::create(dir.toStdString(), settings());
    QVERIFY(job.ok());
    const World world(*parse_task_json(job->settings().task_text, "smoke"));
    ThreadedRunEvaluator threads(world, 2);
    QVERIFY(job->run(threads).ok());

    DesignTrace t;
    t.setDirectory(dir);
    read_all(t);
    const nlohmann::json result = design_json(dir);
    QVERIFY(t.best().size() > 5);
    QVERIFY(!t.elites().empty());
    long last = 0;
    for (const ConvergencePoint& p : t.best()) {
      QVERIFY(p.runs >= last);
      last = p.runs;
    }
    QVERIFY(last <= result["simulations_used"].get<long>());
    // one point per elite of every race, each race's at its end
    int iterations = 0;
    for (const ConvergencePoint& e : t.elites()) iterations = std::max(iterations, e.iteration);
    QCOMPARE(iterations, result["iterations"].get<int>());
    // the current best at the end is the design's result
    QCOMPARE(t.currentBest(), result["best"]["fsm"].get<std::string>());
    QCOMPARE(t.best().back().cost, result["best"]["mean_cost"].get<double>());
    QVERIFY(parse_design(t.currentBest()).ok());
  }

  void aCancelledAndResumedDesignIsFollowedToTheSameCurve() {
    DesignTrace whole;
    whole.setDirectory(tmp_.path() + "/whole");
    read_all(whole);
    QVERIFY(!whole.best().empty());

    const QString cut = tmp_.path() + "/cut";
    DesignTrace t;
    t.setDirectory(cut);
    DesignRunner runner;
    QSignalSpy finished(&runner, &DesignRunner::finished);
    QSignalSpy cancelled(&runner, &DesignRunner::cancelled);
    auto cutter = connect(&runner, &DesignRunner::progress, &runner, [&](const DesignProgress& p) {
      t.update();  // followed while it runs
      if (p.runs_done >= 300) runner.cancel();
    });
    QVERIFY(runner.start(settings(), cut, 2));
    QVERIFY(cancelled.wait(kTimeoutMs));
    read_all(t);
    QVERIFY(!t.best().empty());
    QVERIFY(t.best().size() < whole.best().size());
    QVERIFY(!t.currentBest().empty());

    disconnect(cutter);
    connect(&runner, &DesignRunner::progress, &runner, [&] { t.update(); });
    QVERIFY(runner.resume(cut, 2));
    QVERIFY(finished.wait(kTimeoutMs));
    read_all(t);
    QVERIFY(same(t.best(), whole.best()));
    QVERIFY(same(t.elites(), whole.elites()));
    QCOMPARE(t.currentBest(), whole.currentBest());
  }
};

QTEST_MAIN(DesignTraceTest)
#include "design_trace_test.moc"
