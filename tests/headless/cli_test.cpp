// End-to-end checks of the automode CLI (issue: the `automode` command set), run as a user would.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::temp_path;

const std::string kFig2 =
    "'--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1'";
const std::string kFig2Named =
    "'--nstates 2 --s0 attraction --alpha0 5 --n0 1 --n0x0 1 --c0x0 black-floor --beta0x0 1 --s1 stop --n1 2 "
    "--n1x0 0 --c1x0 fixed-probability --beta1x0 0.25 --n1x1 0 --c1x1 gray-floor --beta1x1 1'";

TEST(Cli, EvaluateBothDialectsGiveTheSameScoresOnEveryTask) {
  for (const char* task : {"sca", "lcn", "cfa", "spc", "aac", "aggregation", "foraging"}) {
    auto a = run_cli(std::string("evaluate --task ") + task + " --fsm " + kFig2 + " --runs 2 --format json");
    auto b = run_cli(std::string("evaluate --task ") + task + " --fsm " + kFig2Named + " --runs 2 --format json");
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_EQ(a.out, b.out) << task;
    auto j = nlohmann::json::parse(a.out);
    EXPECT_EQ(j["runs"].size(), 2u);
    EXPECT_EQ(j["seed"], 1);
    EXPECT_EQ(j["runs"][1]["seed"], 2);
    EXPECT_TRUE(j.contains("mean") && j.contains("median") && j.contains("direction") && j.contains("task"));
    EXPECT_TRUE(j["runs"][0]["flags"].is_array());
  }
}

TEST(Cli, ScoresDoNotDependOnJobs) {
  auto one = run_cli("evaluate --task aac --fsm " + kFig2 + " --runs 4 --seed 11 --jobs 1 --format csv");
  auto two = run_cli("evaluate --task AAC --fsm " + kFig2 + " --runs 4 --seed 11 --jobs 2 --format csv");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(one.out.substr(0, 17), "seed,score,flags\n");
}

TEST(Cli, RecordedRunRescoresToTheEvaluatedScore) {
  const std::string csv = temp_path("record_spc.csv");
  auto rec = run_cli("record --task spc --fsm " + kFig2 + " --seed 5 -o " + csv);
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  auto score = run_cli("score --task spc --trajectory " + csv);
  ASSERT_EQ(score.exit_code, 0) << score.err;
  auto eval = run_cli("evaluate --task spc --fsm " + kFig2 + " --seed 5 --runs 1 --format csv");
  ASSERT_EQ(eval.exit_code, 0);
  // last line of score is the score alone; evaluate's CSV row is "5,<score>,<flags>"
  std::string last = score.out.substr(score.out.rfind('\n', score.out.size() - 2) + 1);
  last.pop_back();
  const std::string row = eval.out.substr(eval.out.find('\n') + 1);
  EXPECT_EQ(row.substr(0, row.find(',', 2) + 1), "5," + last + ",");
  // the file has a header and 1200 ticks x 20 robots
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,robot,x,y,theta,state");
  int lines = 0;
  std::string line, first;
  while (std::getline(in, line)) {
    if (lines == 0) first = line;
    ++lines;
  }
  EXPECT_EQ(lines, 1200 * 20);
  EXPECT_EQ(first.substr(0, 6), "0.1,1,");
}

TEST(Cli, MalformedFsmIsExitTwoWithTheToken) {
  auto r = run_cli("evaluate --task aac --fsm '--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 9 --p0x0 1 --s1 1'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--c0x0"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  auto self = run_cli("fsm check --fsm '--nstates 2 --s0 stop --n0 1 --n0x0 0 --c0x0 fixed-probability --beta0x0 1 --s1 stop'");
  EXPECT_EQ(self.exit_code, 2);
  EXPECT_NE(self.err.find("self"), std::string::npos) << self.err;
}

TEST(Cli, FsmCheckTakesTheRemainingTokensLikeAutomodeMain) {
  auto r = run_cli("fsm check --nstates 1 --s0 0 --rwm0 20.0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "--nstates 1 --s0 0 --rwm0 20\n");
  auto legacy = run_cli("fsm check --fsm-config --nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1");
  EXPECT_EQ(legacy.exit_code, 0) << legacy.err;
}

TEST(Cli, FsmDotAndSvg) {
  auto dot = run_cli("fsm dot --fsm " + kFig2);
  ASSERT_EQ(dot.exit_code, 0) << dot.err;
  EXPECT_EQ(dot.out.rfind("digraph finite_state_machine{rankdir=LR;", 0), 0u);
  const std::string svg = temp_path("fig2.svg");
  auto r = run_cli("fsm svg --fsm " + kFig2 + " -o " + svg);
  if (AUTOMODE_CLI_GRAPHVIZ == 0) {  // built without Graphviz: said, and pointed at `fsm dot`
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("built without Graphviz"), std::string::npos) << r.err;
    return;
  }
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(testing::slurp(svg).find("<svg"), std::string::npos);
}

TEST(Cli, BadInputLeavesNoPartialFile) {
  const std::string csv = temp_path("never_written.csv");
  std::remove(csv.c_str());
  auto r = run_cli("record --task aac --fsm '--nstates 1 --s0 0' --seed 1 -o " + csv);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--rwm0"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(csv).good());
}

TEST(Cli, ScoreRejectsMalformedTrajectories) {
  const std::string bad = temp_path("bad.csv");
  std::ofstream(bad) << "t,robot,x,y,theta\n0.1,1,0,0,0\n0.2,99,0,0,0\n";
  auto r = run_cli("score --task aac --trajectory " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":3:"), std::string::npos) << r.err;  // names file and line
  std::ofstream(bad) << "t,robot,x,y,theta\n0.1,1,120,0,0\n";
  auto mm = run_cli("score --task aac --trajectory " + bad);
  EXPECT_EQ(mm.exit_code, 2);
  EXPECT_NE(mm.err.find("metres"), std::string::npos) << mm.err;
  auto missing = run_cli("score --task aac --trajectory /nonexistent/file.csv");
  EXPECT_EQ(missing.exit_code, 2);
}

TEST(Cli, TasksAndModules) {
  auto list = run_cli("tasks list");
  ASSERT_EQ(list.exit_code, 0);
  for (const char* id : {"sca", "lcn", "cfa", "spc", "aac", "aggregation", "foraging"})
    EXPECT_NE(list.out.find(std::string(id) + "\t"), std::string::npos) << id;
  auto show = run_cli("tasks show SCA");
  EXPECT_EQ(show.exit_code, 0);
  auto unknown = run_cli("tasks show nope");
  EXPECT_EQ(unknown.exit_code, 2);
  auto modules = run_cli("modules --json");
  ASSERT_EQ(modules.exit_code, 0);
  auto j = nlohmann::json::parse(modules.out);
  EXPECT_EQ(j["behaviours"].size(), 6u);
  EXPECT_EQ(j["conditions"].size(), 6u);
  EXPECT_EQ(j["behaviours"][0]["label"], "Exploration");
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* c : {"", "evaluate", "fsm", "fsm check", "fsm dot", "fsm svg", "modules", "tasks", "tasks list",
                        "tasks show", "tasks check", "record", "score", "bench", "irace", "irace target-runner"}) {
    auto r = run_cli(std::string(c) + " --help");
    EXPECT_EQ(r.exit_code, 0) << c;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << c;
  }
}

TEST(Cli, BenchJsonHasTheDocumentedFields) {
  auto r = run_cli("bench --task smoke --runs 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["tasks"].size(), 1u);
  const auto& t = j["tasks"][0];
  for (const char* k : {"task", "fsm", "runs", "ms_per_evaluation", "real_time_factor", "evaluations_per_second", "penetration"})
    EXPECT_TRUE(t.contains(k)) << k;
  EXPECT_TRUE(t["ms_per_evaluation"].contains("median"));
  EXPECT_TRUE(t["penetration"]["bound_met"].get<bool>());
}

}  // namespace
}  // namespace automode

namespace automode {
namespace {

// irace calls (design-methods.md §9): targetRunner CONFIG_ID INSTANCE_ID SEED INSTANCE followed by the candidate's switches
TEST(Cli, TargetRunnerPrintsTheCostOfOneRun) {
  auto r = testing::run_cli("irace target-runner 7 3 5 aac --nstates 1 --s0 0 --rwm0 20");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto eval = testing::run_cli("evaluate --task aac --fsm '--nstates 1 --s0 0 --rwm0 20' --seed 5 --runs 1 --format json");
  auto j = nlohmann::json::parse(eval.out);
  // AAC is maximised: the cost is −F
  EXPECT_DOUBLE_EQ(std::stod(r.out), -j["runs"][0]["score"].get<double>());
  auto spc = testing::run_cli("irace target-runner 7 3 5 spc --nstates 1 --s0 0 --rwm0 20");
  auto js = nlohmann::json::parse(
      testing::run_cli("evaluate --task spc --fsm '--nstates 1 --s0 0 --rwm0 20' --seed 5 --runs 1 --format json").out);
  EXPECT_DOUBLE_EQ(std::stod(spc.out), js["runs"][0]["score"].get<double>());  // minimised: cost = F
}

}  // namespace
}  // namespace automode
