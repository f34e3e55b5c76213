#include "core/design/evostick.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "fake_evaluator.h"

namespace automode {
namespace {

// design-methods.md §8.3: G = floor((B − 1000) / 1000) = 199 at B = 200 000; minimum 2 000
TEST(EvoStick, GenerationsFitTheBudgetWithThePostEvaluation) {
  EvoStickSettings s;
  EXPECT_EQ(evostick_generations(s), 199);
  EXPECT_EQ(evostick_minimum_budget(s), 2000);
  s.budget = 2999;
  EXPECT_EQ(evostick_generations(s), 1);
}

TEST(EvoStick, EveryRunCountsAndGenerationsShareTheirSeeds) {
  struct Recorder : RunEvaluator {
    using RunEvaluator::run;
    std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override {
      std::vector<RunOutcome> out;
      for (const auto& r : batch) {
        seeds[r.iteration].insert(r.seed);
        designs[r.iteration].insert(r.design);
        RunOutcome o;
        o.cost = static_cast<double>(std::hash<std::string>{}(r.design) % 100);
        out.push_back(o);
      }
      runs += static_cast<long>(batch.size());
      (void)on_done;
      return out;
    }
    std::map<int, std::set<uint64_t>> seeds;
    std::map<int, std::set<std::string>> designs;
    long runs = 0;
  } rec;
  EvoStickSettings s;
  s.budget = 5500;  // 4 generations + post-evaluation = 5000 runs
  InstanceList instances(3);
  const EvoStickResult r = run_evostick(s, instances, rec);
  EXPECT_EQ(r.generations, 4);
  EXPECT_EQ(r.runs_used, 5000);
  EXPECT_EQ(rec.runs, 5000);
  for (int g = 1; g <= 5; ++g) EXPECT_EQ(rec.seeds[g].size(), 10u) << g;  // 10 shared seeds per generation
  std::set<uint64_t> all;
  for (const auto& [g, seeds] : rec.seeds) all.insert(seeds.begin(), seeds.end());
  EXPECT_EQ(all.size(), 50u);  // new seeds every generation
  // the 20 elites survive unchanged into the next generation
  int kept = 0;
  for (const auto& d : rec.designs[2]) kept += rec.designs[1].count(d);
  EXPECT_GE(kept, 20);
  for (double w : r.best) {
    EXPECT_GE(w, -5.0);
    EXPECT_LE(w, 5.0);
  }
}

TEST(EvoStick, SameSeedSameWinner) {
  EvoStickSettings s;
  s.budget = 3000;
  testing::FakeEvaluator e1, e2;
  InstanceList i1(8), i2(8);
  EXPECT_EQ(run_evostick(s, i1, e1).best, run_evostick(s, i2, e2).best);
  EXPECT_EQ(weights_design(run_evostick(s, i1, e1).best).rfind("weights:", 0), 0u);
}

}  // namespace
}  // namespace automode
