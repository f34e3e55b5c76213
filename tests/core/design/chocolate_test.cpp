#include "core/design/chocolate.h"

#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"
#include "fake_evaluator.h"

namespace automode {
namespace {

struct Iterations : DesignObserver {
  void on_iteration(int j, int n, long b, int e) override { rows.push_back({j, n, b, e}); }
  void on_soft_restart(int, int) override { ++restarts; }
  struct Row {
    int j, n;
    long b;
    int e;
  };
  std::vector<Row> rows;
  int restarts = 0;
};

// design-methods.md §5.3 and §9: B = 200 000, d = 133
TEST(Chocolate, PaperBudgetSplit) {
  const ParameterSpace space = ParameterSpace::pfsm();
  ChocolateSettings s;
  EXPECT_EQ(chocolate_default_count(space), 9);
  EXPECT_EQ(chocolate_minimum_budget(s, space), 900);
  testing::FakeEvaluator eval;
  InstanceList instances(1);
  Iterations obs;
  const DesignResult r = run_chocolate(s, space, instances, eval, &obs);
  ASSERT_GE(obs.rows.size(), 9u);
  EXPECT_EQ(obs.rows[0].b, 22222);
  EXPECT_EQ(obs.rows[0].n, 1024);
  for (const auto& row : obs.rows) EXPECT_LE(row.n, 1024);
  // the elites of race 1 go on to race 2: at most minSurvival = 9 (a test can drop below it)
  EXPECT_GE(obs.rows[1].e, 1);
  EXPECT_LE(obs.rows[1].e, 9);
  EXPECT_LE(r.runs_used, 200000);
  EXPECT_EQ(r.runs_used, eval.runs);  // every simulation counts
  EXPECT_GT(r.runs_used, 190000);     // the split uses nearly all of it
  EXPECT_TRUE(read_fsm(r.best).ok()) << r.best;
}

TEST(Chocolate, SameSeedSameDesignAndBudgetIsNeverExceeded) {
  const ParameterSpace space = ParameterSpace::pfsm();
  for (long budget : {900L, 2500L, 7000L}) {
    ChocolateSettings s;
    s.budget = budget;
    s.seed = 5;
    testing::FakeEvaluator e1, e2;
    InstanceList i1(5), i2(5);
    const DesignResult a = run_chocolate(s, space, i1, e1);
    const DesignResult b = run_chocolate(s, space, i2, e2);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(a.runs_used, b.runs_used);
    EXPECT_LE(a.runs_used, budget);
    EXPECT_FALSE(a.best.empty());
  }
}

TEST(Chocolate, ImprovesOnTheFirstRace) {
  // with a quality signal, later iterations find designs at least as good as the first race's
  const ParameterSpace space = ParameterSpace::pfsm();
  ChocolateSettings s;
  s.budget = 20000;
  testing::FakeEvaluator eval(0.1);
  InstanceList instances(9);
  struct Best : DesignObserver {
    void on_race_end(int, const RaceResult& r) override { means.push_back(r.mean_costs.front()); }
    std::vector<double> means;
  } obs;
  run_chocolate(s, space, instances, eval, &obs);
  ASSERT_GE(obs.means.size(), 3u);
  EXPECT_LE(obs.means.back(), obs.means.front() + 0.05);
}

}  // namespace
}  // namespace automode

namespace automode {
namespace {

// design-methods.md §7.1: elites keep their runs and are protected until the old instances pass
TEST(Chocolate, ElitistRacingReusesEliteRunsAndMeetsItsMinimum) {
  const ParameterSpace space = ParameterSpace::pfsm();
  ChocolateSettings s;
  s.elitist = true;
  EXPECT_EQ(chocolate_minimum_budget(s, space), 1350);  // irace 3.5 says the same for d = 133
  s.budget = 20000;
  testing::FakeEvaluator eval(0.2);
  InstanceList instances(12);
  struct Obs : DesignObserver {
    void on_iteration(int, int n, long, int e) override { rows.emplace_back(n, e); }
    void on_race_step(const RaceStep& st) override { steps.push_back(st); }
    std::vector<std::pair<int, int>> rows;
    std::vector<RaceStep> steps;
  } obs;
  const DesignResult r = run_chocolate(s, space, instances, eval, &obs);
  EXPECT_EQ(r.runs_used, eval.runs);
  EXPECT_LE(r.runs_used, 20000);
  ASSERT_GE(obs.rows.size(), 2u);
  // in race 2 the elites do not run on the instances they have: its first batch is smaller than
  // (elites + new) × 5
  const auto& second = obs.rows[1];
  long race2_first = -1;
  for (const auto& st : obs.steps)
    if (st.iteration == 2 && st.task == 5) race2_first = st.runs_used;
  ASSERT_GT(race2_first, 0);
  EXPECT_LT(race2_first, static_cast<long>(second.first) * 5);
  // and the same seed gives the same design
  testing::FakeEvaluator again(0.2);
  InstanceList same(12);
  EXPECT_EQ(run_chocolate(s, space, same, again).best, r.best);
}

}  // namespace
}  // namespace automode
