#include "core/design/vanilla.h"

#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"
#include "fake_evaluator.h"

namespace automode {
namespace {

// design-methods.md §4 and §9: 1024 candidates, first test after 5 · 1024 = 5120 runs
TEST(Vanilla, PaperBudgetRacesTheCappedCandidateSet) {
  VanillaSettings s;
  EXPECT_EQ(vanilla_candidates(s), 1024);
  s.budget = 600;
  EXPECT_EQ(vanilla_candidates(s), 100);
  EXPECT_EQ(vanilla_minimum_budget(s), 12);

  VanillaSettings paper;
  testing::FakeEvaluator eval(0.3);
  InstanceList instances(2);
  struct Steps : DesignObserver {
    void on_race_step(const RaceStep& st) override { steps.push_back(st); }
    std::vector<RaceStep> steps;
  } obs;
  const DesignResult r = run_vanilla(paper, ParameterSpace::pfsm(), instances, eval, &obs);
  ASSERT_GE(obs.steps.size(), 5u);
  EXPECT_EQ(obs.steps[4].runs_used, 5120);
  EXPECT_TRUE(obs.steps[4].tested);
  EXPECT_LE(r.runs_used, 200000);
  EXPECT_EQ(r.runs_used, eval.runs);
  EXPECT_TRUE(read_fsm(r.best).ok()) << r.best;
  // minSurvival 1: the race ends with one survivor or with the budget
  EXPECT_TRUE(r.stop_reason == "survivors" || r.stop_reason == "budget") << r.stop_reason;
}

}  // namespace
}  // namespace automode
