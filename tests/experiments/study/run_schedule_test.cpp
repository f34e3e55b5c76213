// The run schedule (spec §3): interleaved rounds, reproducible from the study seed, assessment
// seeds shared by the methods and disjoint from every design's seeds (check 6).
#include "experiments/study/run_schedule.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "core/design/instance_list.h"
#include "experiments/design/run_ledger.h"
#include "study_fixtures.h"

namespace automode {
namespace {

using json = nlohmann::json;
using testing::parse_or_die;
using testing::table2_study;

TEST(RunSchedule, EveryRoundHoldsEveryMethodOnceOnTheSameSeed) {
  const Study s = parse_or_die(table2_study());
  const auto schedule = build_schedule(s);
  ASSERT_EQ(schedule.size(), 5u * 2 * 10 * 3);  // tasks × environments × runs × methods
  for (size_t i = 0; i < schedule.size(); ++i) EXPECT_EQ(schedule[i].order, static_cast<int>(i + 1));
  // blocks of 3 consecutive runs: one round of one task and environment
  for (size_t b = 0; b < schedule.size(); b += 3) {
    std::set<std::string> methods;
    for (size_t k = b; k < b + 3; ++k) {
      EXPECT_EQ(schedule[k].task, schedule[b].task);
      EXPECT_EQ(schedule[k].environment, schedule[b].environment);
      EXPECT_EQ(schedule[k].round, schedule[b].round);
      EXPECT_EQ(schedule[k].run_index, schedule[k].round);
      EXPECT_EQ(schedule[k].seed, schedule[b].seed);  // run r of every method on the same s_r
      methods.insert(schedule[k].method);
    }
    EXPECT_EQ(methods, (std::set<std::string>{"Chocolate", "Vanilla", "C-Human"}));
  }
  // tasks in study order, the environments within each task, rounds 1..10
  EXPECT_EQ(schedule.front().task, "sca");
  EXPECT_EQ(schedule.front().environment, "simulation");
  EXPECT_EQ(schedule[30].environment, "pseudo-reality");
  EXPECT_EQ(schedule[60].task, "lcn");
  EXPECT_EQ(schedule[57].round, 10);
}

TEST(RunSchedule, TheOrderWithinRoundsIsRandomNotFixed) {
  const auto schedule = build_schedule(parse_or_die(table2_study()));
  std::set<std::string> firsts;
  for (size_t b = 0; b < schedule.size(); b += 3) firsts.insert(schedule[b].method);
  EXPECT_EQ(firsts.size(), 3u);  // every method opens some round
}

TEST(RunSchedule, ReproducibleFromTheSeedAndDifferentForAnother) {
  const auto a = build_schedule(parse_or_die(table2_study()));
  const auto b = build_schedule(parse_or_die(table2_study()));
  json other = table2_study();
  other["seed"] = 2016;
  const auto c = build_schedule(parse_or_die(other));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  int different_method = 0, different_seed = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].method, b[i].method);
    EXPECT_EQ(a[i].seed, b[i].seed);
    different_method += a[i].method != c[i].method;
    different_seed += a[i].seed != c[i].seed;
  }
  EXPECT_GT(different_method, 50);
  EXPECT_EQ(different_seed, static_cast<int>(a.size()));
}

TEST(RunSchedule, SeedsAreInTheCliRangeSharedByEnvironmentsAndDistinctAcrossTasks) {
  const Study s = parse_or_die(table2_study());
  const auto seeds = study_assessment_seeds(s);
  std::set<uint64_t> all;
  for (const auto& [task, list] : seeds) {
    ASSERT_EQ(list.size(), 10u);
    for (uint64_t x : list) {
      EXPECT_GE(x, 1u);
      EXPECT_LE(x, (1ULL << 31) - 1);
      all.insert(x);
    }
  }
  EXPECT_EQ(all.size(), 50u);
  for (const ScheduledRun& r : build_schedule(s)) EXPECT_EQ(r.seed, seeds.at(r.task)[r.run_index - 1]);
}

TEST(RunSchedule, ShuffledIsOnePermutationOfAllRuns) {
  json j = table2_study();
  j["assessment"]["order"] = "shuffled";
  j["assessment"]["environments"] = {"simulation"};
  const auto schedule = build_schedule(parse_or_die(j));
  ASSERT_EQ(schedule.size(), 150u);
  std::set<std::tuple<std::string, std::string, int>> seen;
  bool some_round_split = false;
  for (size_t b = 0; b < schedule.size(); b += 30) {
    for (size_t k = b; k < b + 30; ++k) {
      EXPECT_EQ(schedule[k].round, 0);
      EXPECT_TRUE(seen.insert({schedule[k].task, schedule[k].method, schedule[k].run_index}).second);
    }
    // unlike rounds, the first three runs need not be one round
    std::set<int> first_three{schedule[b].run_index, schedule[b + 1].run_index, schedule[b + 2].run_index};
    some_round_split = some_round_split || first_three.size() > 1;
  }
  EXPECT_EQ(seen.size(), 150u);
  EXPECT_TRUE(some_round_split);
}

TEST(RunSchedule, DesignSeedsDependOnMethodAndTask) {
  const Study s = parse_or_die(table2_study());
  const uint64_t a = study_design_seed(s, "Chocolate", "sca");
  EXPECT_EQ(a, study_design_seed(s, "Chocolate", "sca"));
  EXPECT_NE(a, study_design_seed(s, "Vanilla", "sca"));
  EXPECT_NE(a, study_design_seed(s, "Chocolate", "lcn"));
  EXPECT_GE(a, 1u);
  EXPECT_LE(a, (1ULL << 31) - 1);
}

TEST(RunSchedule, AssessmentSeedsAvoidEveryInstanceSeedOfTheStudysDesigns) {
  const Study s = parse_or_die(table2_study());
  std::set<uint64_t> assessment;
  for (const auto& [task, list] : study_assessment_seeds(s)) assessment.insert(list.begin(), list.end());
  for (const StudyMethod& m : s.methods) {
    if (!m.automatic()) continue;
    for (const StudyTask& t : s.tasks) {
      InstanceList instances(study_design_seed(s, m.name, t.key));
      for (int i = 1; i <= m.budget.at(t.key); ++i) ASSERT_FALSE(assessment.count(instances.seed(i))) << m.name << " " << t.key << " " << i;
    }
  }
}

TEST(RunSchedule, Check6FindsAClashInALedger) {
  const auto schedule = build_schedule(parse_or_die(table2_study()));
  const std::string path = ::testing::TempDir() + "run_schedule_ledger.csv";
  {
    std::ofstream out(path);
    out << kLedgerHeader << "\n";
    // the checks are not verified when only the seeds are read
    out << "1,d,chocolate,1,race,1,1,1,12345,0.5,-0.5,,3,v,1,\"--nstates 1 --s0 0\",0000000000000000\n";
    out << "2,d,chocolate,1,race,1,2,1," << schedule[4].seed << ",0.5,-0.5,,3,v,1,\"--nstates 1 --s0 0\",0000000000000000\n";
    out << "3,d,chocolate,1,race,1,3,1,777";  // torn
  }
  auto seeds = read_ledger_seeds(path);
  ASSERT_TRUE(seeds) << seeds.error().message;
  EXPECT_EQ(*seeds, (std::set<uint64_t>{12345, schedule[4].seed}));
  EXPECT_TRUE(check_seed_disjointness(schedule, {{"Chocolate on sca", path, {12345}}}).empty());
  const auto issues = check_seed_disjointness(schedule, {{"Chocolate on sca", path, *seeds}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_TRUE(issues[0].error);
  EXPECT_EQ(issues[0].message, "assessment seed " + std::to_string(schedule[4].seed) + " (task sca, run " +
                                   std::to_string(schedule[4].run_index) + ") is also a seed of the design Chocolate on sca (" + path +
                                   "): assessment seeds are disjoint from every design's seeds (check 6); choose another study seed");
  std::filesystem::remove(path);
}

TEST(RunSchedule, LedgerErrorsNameTheFile) {
  const std::string path = ::testing::TempDir() + "run_schedule_bad.csv";
  {
    std::ofstream out(path);
    out << "run,seed\n";
  }
  auto seeds = read_ledger_seeds(path);
  ASSERT_FALSE(seeds);
  EXPECT_EQ(seeds.error().message.rfind(path + ":1: not a run ledger", 0), 0u);
  EXPECT_FALSE(read_ledger_seeds(path + ".missing"));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace automode
