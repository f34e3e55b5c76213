#include "core/design/race.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <numeric>
#include <set>

#include "core/statistics/friedman.h"
#include "core/statistics/two_candidate_test.h"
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

// Costs on a coarse grid, so that rows tie within and |δ| tie across rows: candidate "q<quality>-<n>"
// costs its quality plus a noise drawn from the design and the seed, rounded to 0.5; two designs
// of equal quality draw the same noise on a quarter of the seeds (zero δ).
class GridEvaluator : public RunEvaluator {
 public:
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override {
    std::vector<RunOutcome> out;
    for (const auto& r : batch) {
      const double quality = std::stod(r.design.substr(1, r.design.find('-') - 1));
      const uint64_t h = std::hash<std::string>{}(r.design);
      const bool same = r.seed % 4 == 0;
      RandomStream n(same ? r.seed : h ^ r.seed, StreamKind::Measure, 3);
      RunOutcome o;
      o.cost = quality + std::round(noise * n.uniform() * 2) / 2;
      out.push_back(o);
      if (on_done) on_done(out.size() - 1, o);
    }
    return out;
  }
  double noise = 8;
};

std::vector<RaceCandidate> graded(const std::vector<double>& qualities) {
  std::vector<RaceCandidate> c;
  for (size_t i = 0; i < qualities.size(); ++i)
    c.push_back({static_cast<int64_t>(i + 1), "q" + std::to_string(qualities[i]) + "-" + std::to_string(i), {}});
  return c;
}

bool same_bits(double a, double b) { return std::isnan(a) ? std::isnan(b) : std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

// Recomputes every step of a non-elitist race without failures from all its rows, as
// design-methods.md §3 states it, and requires the race's incremental figures to the bit.
void expect_steps_as_from_scratch(const std::vector<RaceCandidate>& candidates, const RaceSettings& s,
                                  const RaceResult& r, const std::vector<RaceStep>& steps) {
  std::vector<int64_t> alive;
  for (const auto& c : candidates) alive.push_back(c.id);
  std::vector<int> instances;
  auto column = [&](int64_t id) {
    std::vector<double> costs;
    for (int i : instances) costs.push_back(r.costs.at(id).at(i));
    return costs;
  };
  auto matrix = [&] {
    std::vector<std::vector<double>> rows(instances.size());
    for (int64_t id : alive) {
      const std::vector<double> costs = column(id);
      for (size_t t = 0; t < costs.size(); ++t) rows[t].push_back(costs[t]);
    }
    return rows;
  };
  int pair_tests = 0, friedman_tests = 0;
  for (const RaceStep& step : steps) {
    instances.push_back(step.instance);
    const int t = step.task;
    ASSERT_EQ(t, static_cast<int>(instances.size()));
    ASSERT_EQ(step.alive_before, static_cast<int>(alive.size()));
    std::vector<int64_t> eliminated;
    if (step.tested) {
      if (alive.size() == 2) {
        ++pair_tests;
        double p = 0;
        const PairVerdict v = two_candidate_test(column(alive[0]), column(alive[1]), s.alpha, &p);
        ASSERT_TRUE(same_bits(step.p_value, p)) << "task " << t << ": " << step.p_value << " vs " << p;
        ASSERT_TRUE(std::isnan(step.statistic));
        ASSERT_EQ(step.test, std::isnan(p) ? "dominance" : "wilcoxon");
        if (v == PairVerdict::DropFirst) eliminated.push_back(alive[0]);
        if (v == PairVerdict::DropSecond) eliminated.push_back(alive[1]);
      } else {
        ++friedman_tests;
        const FriedmanResult f = friedman_test(matrix());
        ASSERT_EQ(step.test, "friedman");
        ASSERT_TRUE(same_bits(step.statistic, f.statistic)) << "task " << t;
        ASSERT_TRUE(same_bits(step.p_value, f.p_value)) << "task " << t;
        if (f.defined && f.p_value < s.alpha) {
          const ConoverResult keep = conover_keep(f, t, s.alpha);
          for (size_t c = 0; c < alive.size(); ++c)
            if (!keep.keep[c]) eliminated.push_back(alive[c]);
        }
      }
    }
    ASSERT_EQ(step.eliminated, eliminated) << "task " << t;
    std::erase_if(alive, [&](int64_t id) { return std::count(eliminated.begin(), eliminated.end(), id) > 0; });
    if (t >= s.first_test) {  // before, the best's mean covers the whole first batch
      const int64_t best = alive[static_cast<size_t>(friedman_test(matrix()).best)];
      ASSERT_EQ(step.best, best) << "task " << t;
      const std::vector<double> costs = column(best);
      ASSERT_TRUE(same_bits(step.best_mean_cost, std::accumulate(costs.begin(), costs.end(), 0.0) / t)) << "task " << t;
    }
  }
  EXPECT_GT(pair_tests + friedman_tests, 0);
  ASSERT_FALSE(alive.empty());
  const FriedmanResult f = friedman_test(matrix());
  EXPECT_EQ(r.ranking.size(), alive.size());
  EXPECT_EQ(r.ranking.front(), alive[static_cast<size_t>(f.best)]);
}

TEST(Race, EveryTestAsIfRecomputedFromAllRows) {
  GridEvaluator eval;
  RaceSettings s;
  // many candidates: Friedman with ties, then two near-equal ones raced on zeros and tied |δ|
  std::vector<double> qualities = {0, 0};
  for (int i = 0; i < 18; ++i) qualities.push_back(2 + 0.25 * i);
  for (uint64_t seed : {7u, 13u}) {
    InstanceList instances(seed);
    s.budget = 1500;
    std::vector<RaceStep> steps;
    const auto c = graded(qualities);
    const RaceResult r = run_race(c, s, instances, eval, [&](const RaceStep& st) { steps.push_back(st); });
    EXPECT_EQ(r.stop_reason, "budget") << "the two near-equal candidates race to the end, ~700 tasks";
    expect_steps_as_from_scratch(c, s, r, steps);
  }
  // two candidates a little apart: the Wilcoxon test ends the race, the Hodges–Lehmann sign decides
  for (uint64_t seed : {9u, 10u, 11u}) {
    InstanceList instances(seed);
    s.budget = 2000;
    std::vector<RaceStep> steps;
    const auto c = graded({0.6, 0});
    const RaceResult r = run_race(c, s, instances, eval, [&](const RaceStep& st) { steps.push_back(st); });
    expect_steps_as_from_scratch(c, s, r, steps);
    EXPECT_EQ(r.stop_reason, "survivors");
    EXPECT_EQ(r.ranking, std::vector<int64_t>{2});
  }
}

// Near-equal pair for the timing below: the second candidate's cost differs from the first's by
// ±m on consecutive instances (m on a 0.25 grid, 0 on one instance pair in 9), so the signed-rank
// test never rejects and the race runs to its budget, as the 7 318-instance Vanilla race did.
class NearEqualEvaluator : public RunEvaluator {
 public:
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override {
    std::vector<RunOutcome> out;
    for (const auto& r : batch) {
      RandomStream base(r.seed, StreamKind::Measure, 5);
      RunOutcome o;
      o.cost = std::round(100 * base.uniform());
      if (r.design == "second") {
        const int pair = (r.instance + 1) / 2;
        const double m = 0.25 * static_cast<double>(pair * 7919 % 9);
        o.cost += r.instance % 2 ? m : -m;
      } else if (r.design != "first") {
        // the rest: worse, and the further down the list the worse, so the first tests drop them
        o.cost += 1000 + 5.0 * static_cast<double>(r.candidate) +
                  static_cast<double>((std::hash<std::string>{}(r.design) ^ r.seed) % 100);
      }
      out.push_back(o);
      if (on_done) on_done(out.size() - 1, o);
    }
    return out;
  }
};

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Not a test: the optimiser's CPU time in a Vanilla-sized race that ends as two near-equal
// candidates through ~7 400 instances, beside what recomputing its tests from all rows costs
// (run with --gtest_also_run_disabled_tests).
TEST(RaceBenchmark, DISABLED_LongTwoCandidateRace) {
  NearEqualEvaluator eval;
  InstanceList instances(1);
  std::vector<RaceCandidate> c = {{1, "first", {}}, {2, "second", {}}};
  for (int i = 3; i <= 1024; ++i) c.push_back({i, "loser-" + std::to_string(i), {}});
  RaceSettings s;
  s.budget = 20000;
  std::vector<RaceStep> steps;
  const double start = cpu_seconds();
  const RaceResult r = run_race(c, s, instances, eval, [&](const RaceStep& st) { steps.push_back(st); });
  const double race_s = cpu_seconds() - start;
  // the statistics the race computed before, from all rows at every step
  const double replay_start = cpu_seconds();
  std::vector<double> a, b;
  int tests = 0;
  for (const RaceStep& st : steps) {
    a.push_back(r.costs.at(1).at(st.instance));
    b.push_back(r.costs.at(2).at(st.instance));
    if (st.alive_before != 2) continue;
    std::vector<std::vector<double>> rows;
    for (size_t t = 0; t < a.size(); ++t) rows.push_back({a[t], b[t]});
    friedman_test(rows);
    two_candidate_test(a, b, s.alpha);
    ++tests;
  }
  const double replay_s = cpu_seconds() - replay_start;
  std::printf("race: %d tasks, %ld runs, %d two-candidate tests; run_race %.3f s CPU (%.1f us per step); "
              "its two-candidate tests recomputed from all rows %.3f s CPU\n",
              r.tasks, r.runs_used, tests, race_s, 1e6 * race_s / r.tasks, replay_s);
  EXPECT_EQ(r.ranking.size(), 2u);
}

}  // namespace
}  // namespace automode
