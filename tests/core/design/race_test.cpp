#include "core/design/race.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "fake_evaluator.h"

namespace automode {
namespace {

std::vector<RaceCandidate> candidates(int n) {
  std::vector<RaceCandidate> c;
  for (int i = 0; i < n; ++i) c.push_back({i + 1, "design-" + std::to_string(i), {}});
  return c;
}

TEST(Race, FirstTestAfterFiveInstancesAndFirstBatchDispatchedAtOnce) {
  testing::FakeEvaluator eval;
  InstanceList instances(3);
  RaceSettings s;
  s.budget = 1000;
  std::vector<RaceStep> steps;
  const RaceResult r = run_race(candidates(20), s, instances, eval, [&](const RaceStep& st) { steps.push_back(st); });
  ASSERT_GE(steps.size(), 5u);
  for (int t = 0; t < 4; ++t) EXPECT_FALSE(steps[t].tested) << t;
  EXPECT_TRUE(steps[4].tested);
  EXPECT_EQ(steps[0].runs_used, 100);  // 20 candidates × 5 instances in the first batch
  EXPECT_LE(r.runs_used, 1000);
  EXPECT_EQ(r.runs_used, eval.runs);
}

TEST(Race, StopsAtOneSurvivorOrWhenTheNextTaskIsUnaffordable) {
  testing::FakeEvaluator eval(0.05);  // little noise: quality decides quickly
  InstanceList instances(4);
  RaceSettings s;
  s.budget = 100000;
  const RaceResult r = run_race(candidates(10), s, instances, eval);
  EXPECT_EQ(r.stop_reason, "survivors");
  EXPECT_EQ(r.ranking.size(), 1u);

  testing::FakeEvaluator tight(10.0);  // noise hides quality: few eliminations
  InstanceList more(4);
  s.budget = 60;
  const RaceResult b = run_race(candidates(10), s, more, tight);
  EXPECT_EQ(b.stop_reason, "budget");
  EXPECT_LE(b.runs_used, 60);
  EXPECT_GE(b.runs_used + static_cast<long>(b.ranking.size()), 60 - 10);
}

TEST(Race, SameSeedsForEveryCandidateOfATask) {
  struct Recorder : RunEvaluator {
    using RunEvaluator::run;
    std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override {
      for (const auto& r : batch) seeds_by_task[r.instance].insert(r.seed);
      (void)on_done;
      return std::vector<RunOutcome>(batch.size());
    }
    std::map<int, std::set<uint64_t>> seeds_by_task;
  } rec;
  InstanceList instances(5);
  RaceSettings s;
  s.budget = 200;
  run_race(candidates(8), s, instances, rec);
  for (const auto& [task, seeds] : rec.seeds_by_task) EXPECT_EQ(seeds.size(), 1u) << task;
}

TEST(Race, ElitesAreTheBestDistinctDesigns) {
  testing::FakeEvaluator eval(10.0);
  InstanceList instances(6);
  RaceSettings s;
  s.budget = 100;
  s.min_survival = 3;
  auto c = candidates(6);
  c[1].design = c[0].design;  // a duplicate parameter vector
  const RaceResult r = run_race(c, s, instances, eval);
  std::set<std::string> designs;
  for (int64_t id : r.elites) designs.insert(c[id - 1].design);
  EXPECT_EQ(designs.size(), r.elites.size());
  EXPECT_LE(r.elites.size(), 3u);
}

TEST(Race, EliteWeightsFollowIrace) {
  const auto w = elite_weights(3);  // (3, 2, 1) / 6
  ASSERT_EQ(w.size(), 3u);
  EXPECT_DOUBLE_EQ(w[0], 0.5);
  EXPECT_DOUBLE_EQ(w[1], 2.0 / 6);
  EXPECT_DOUBLE_EQ(w[2], 1.0 / 6);
}

TEST(InstanceList, DistinctSeedsInRangeReproducibleFromTheMasterSeed) {
  InstanceList a(42), b(42), c(43);
  std::set<uint64_t> seen;
  for (int i = 1; i <= 2000; ++i) {
    const uint64_t s = a.seed(i);
    EXPECT_GE(s, 1u);
    EXPECT_LE(s, (1ULL << 31) - 1);
    EXPECT_TRUE(seen.insert(s).second);
    EXPECT_EQ(s, b.seed(i));
  }
  EXPECT_NE(a.seed(1), c.seed(1));
}

}  // namespace
}  // namespace automode
