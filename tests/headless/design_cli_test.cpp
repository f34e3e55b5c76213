// `automode design` end to end on the small smoke task: every method, --jobs, kill -9 and
// --resume, bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::slurp;

std::string dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "design_cli_" + name;
  std::filesystem::remove_all(d);
  return d;
}

TEST(DesignCli, EveryMethodWritesItsFilesAndJobsDoNotMatter) {
  for (const auto& [method, budget] : std::vector<std::pair<std::string, int>>{{"vanilla", 300}, {"chocolate", 900}, {"evostick", 2000}}) {
    const std::string one = dir(method + "_j1"), two = dir(method + "_j2");
    auto a = run_cli("design --method " + method + " --task smoke --budget " + std::to_string(budget) +
                     " --seed 4 --jobs 1 --quiet --out " + one);
    ASSERT_EQ(a.exit_code, 0) << a.err;
    auto b = run_cli("design --method " + method + " --task smoke --budget " + std::to_string(budget) +
                     " --seed 4 --jobs 2 --quiet --out " + two);
    ASSERT_EQ(b.exit_code, 0) << b.err;
    EXPECT_EQ(slurp(one + "/design.json"), slurp(two + "/design.json")) << method;
    const auto j = nlohmann::json::parse(slurp(one + "/design.json"));
    EXPECT_EQ(j["method"], method);
    EXPECT_EQ(j["budget"], budget);
    EXPECT_EQ(j["seed"], 4);
    EXPECT_LE(j["simulations_used"].get<int>(), budget);
    EXPECT_TRUE(j["best"].contains(method == "evostick" ? "weights" : "fsm"));
    EXPECT_TRUE(j["best"].contains("mean_score"));
    EXPECT_TRUE(j.contains("version"));
    // the ledger has a header and one row per simulation
    const std::string ledger = slurp(one + "/evaluations.csv");
    EXPECT_EQ(std::count(ledger.begin(), ledger.end(), '\n') - 1, j["simulations_used"].get<int>());
    EXPECT_FALSE(slurp(one + "/log.jsonl").empty());
    // the design file evaluates
    auto e = run_cli("evaluate --design " + one + "/design.json --runs 2 --format json");
    ASSERT_EQ(e.exit_code, 0) << e.err;
    EXPECT_EQ(nlohmann::json::parse(e.out)["task"], "smoke");  // the id of resources/tasks/smoke.json
  }
}

TEST(DesignCli, KillNineThenResumeGivesTheUninterruptedResult) {
  const std::string whole = dir("whole"), killed = dir("killed");
  auto a = run_cli("design --method chocolate --task smoke --budget 3000 --seed 9 --quiet --out " + whole);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  // killed with SIGKILL right after the ledger's row 300 is written: a known moment, no race
  const auto k = run_cli("design --method chocolate --task smoke --budget 3000 --seed 9 --jobs 2 --quiet --out " + killed,
                         "AUTOMODE_TEST_KILL_AT_LEDGER_ROW=300");
  EXPECT_TRUE(k.exit_code == -1 || k.exit_code == 128 + 9) << "not killed: " << k.exit_code << " " << k.err;
  EXPECT_FALSE(std::filesystem::exists(killed + "/design.json"));
  const std::string l = slurp(killed + "/evaluations.csv");
  EXPECT_EQ(std::count(l.begin(), l.end(), '\n'), 1 + 300);
  auto r = run_cli("design --resume " + killed + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(whole + "/design.json"), slurp(killed + "/design.json"));
  EXPECT_EQ(slurp(whole + "/log.jsonl"), slurp(killed + "/log.jsonl"));
  // resuming a finished design changes nothing
  auto again = run_cli("design --resume " + killed + " --quiet");
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_EQ(slurp(whole + "/design.json"), slurp(killed + "/design.json"));
}

TEST(DesignCli, BadInputIsExitTwoAndWritesNothing) {
  const std::string d = dir("bad");
  auto low = run_cli("design --method chocolate --task smoke --budget 100 --out " + d);
  EXPECT_EQ(low.exit_code, 2);
  EXPECT_NE(low.err.find("minimum of 900"), std::string::npos) << low.err;
  EXPECT_FALSE(std::filesystem::exists(d));
  auto evo = run_cli("design --method evostick --task smoke --budget 1999 --out " + d);
  EXPECT_EQ(evo.exit_code, 2);
  EXPECT_NE(evo.err.find("2000"), std::string::npos) << evo.err;
  auto method = run_cli("design --method irace --task smoke --budget 1000 --out " + d);
  EXPECT_EQ(method.exit_code, 2);
  auto task = run_cli("design --method vanilla --task nope --budget 1000 --out " + d);
  EXPECT_EQ(task.exit_code, 2);
  EXPECT_NE(task.err.find("unknown task"), std::string::npos) << task.err;
  std::filesystem::create_directories(d);
  std::ofstream(d + "/mine.txt") << "precious";
  auto exists = run_cli("design --method vanilla --task smoke --budget 300 --out " + d);
  EXPECT_EQ(exists.exit_code, 2);
  EXPECT_NE(exists.err.find("already exists"), std::string::npos) << exists.err;
  EXPECT_EQ(slurp(d + "/mine.txt"), "precious");
  auto corrupt = run_cli("design --resume " + d);  // no settings.json
  EXPECT_EQ(corrupt.exit_code, 2);
  std::ofstream(d + "/settings.json") << "{not json";
  auto broken = run_cli("design --resume " + d);
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("settings.json"), std::string::npos) << broken.err;
}

TEST(DesignCli, IraceFilesAndTheTargetRunnerContract) {
  auto p = run_cli("irace parameters");
  ASSERT_EQ(p.exit_code, 0);
  EXPECT_NE(p.out.find("NumStates"), std::string::npos);
  EXPECT_NE(p.out.find("N0x0"), std::string::npos);
  const std::string d = dir("scenario");
  auto s = run_cli("irace scenario --task smoke --budget 1000 -o " + d);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  for (const char* f : {"scenario.txt", "parameters.txt", "instances.txt", "target-runner", "task.json"})
    EXPECT_TRUE(std::filesystem::exists(d + "/" + f)) << f;
  // exactly one number on stdout, nothing on stderr
  auto r = run_cli("irace target-runner 1 1 77 " + d + "/task.json --nstates 1 --s0 0 --rwm0 10");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  EXPECT_NO_THROW((void)std::stod(r.out));
}

}  // namespace
}  // namespace automode

namespace automode {
namespace {

TEST(QualityCli, WritesPerRunScoresAndASummaryAndReusesFinishedDesigns) {
  const std::string d = ::testing::TempDir() + "quality_cli";
  std::filesystem::remove_all(d);
  const std::string cmd = "quality --task smoke --budget 300 --designs 2 --assess 3 --random 5 --random-runs 2 --methods vanilla -o " + d;
  auto r = testing::run_cli(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(testing::slurp(d + "/quality.json"));
  EXPECT_EQ(j["methods"]["vanilla"]["design_means"].size(), 2u);
  EXPECT_TRUE(j["methods"].contains("random-best"));
  const std::string csv = testing::slurp(d + "/quality.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 3 + 3);  // header, designs, random best
  const std::string before = testing::slurp(d + "/vanilla-1/design.json");
  auto again = testing::run_cli(cmd);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(testing::slurp(d + "/quality.csv"), csv);
  EXPECT_EQ(testing::slurp(d + "/vanilla-1/design.json"), before);
}

}  // namespace
}  // namespace automode
