// Issue 14's hostile inputs, through the CLI as a user meets them: each was a crash or a hang.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::slurp;

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "hostile_" + name;
  std::ofstream(path) << content;
  return path;
}

std::string deep_arrays(int depth) { return std::string(static_cast<size_t>(depth), '[') + std::string(static_cast<size_t>(depth), ']'); }

// F1: the task inside a design.json was dumped recursively and overflowed the stack (SIGSEGV)
TEST(HostileInputCli, DeepNestingInADesignFileIsExitTwoNamingTheFile) {
  const std::string design = temp_file("deep_design.json", R"({"format": "automode-studio-design/1", "task": "smoke", "task_file": )" +
                                                               deep_arrays(100000) + R"(, "best": {"fsm": "--nstates 1 --s0 0"}})");
  for (const char* command : {"evaluate --runs 1 --design ", "fsm check --design "}) {
    const auto r = run_cli(std::string(command) + design);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find(design), std::string::npos) << r.err;
  }
}

TEST(HostileInputCli, DeepNestingInATaskAndAStudyFileIsExitTwoWithLineAndColumn) {
  const std::string task = temp_file("deep_task.json", "{\"format\": \"automode-task/1\",\n \"arena\": " + deep_arrays(100000) + "}");
  const auto t = run_cli("tasks check " + task);
  EXPECT_EQ(t.exit_code, 2);
  EXPECT_NE(t.err.find(task + ": line 2, column"), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("nested deeper than 256 levels"), std::string::npos) << t.err;
  const std::string study = temp_file("deep_study.json", "{\"name\": " + deep_arrays(100000) + "}");
  const auto s = run_cli("study check " + study);
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE((s.out + s.err).find(study + ": line 1, column 265: nested deeper than 256 levels"), std::string::npos) << s.out << s.err;
}

// F4: `quality -o` where no directory can be made was an uncaught filesystem_error (SIGABRT)
TEST(HostileInputCli, QualityOnAnUncreatableOutputIsExitTwoNamingIt) {
  const std::string blocker = temp_file("quality_blocker", "a file, not a directory");
  const auto r = run_cli("quality --task smoke --budget 300 --designs 1 --assess 1 --methods vanilla -o " + blocker + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(blocker + "/out: cannot create the directory"), std::string::npos) << r.err;
}

// F5: the objective's grid was built before anything bounded it, growing by ~60 MB/s
TEST(HostileInputCli, AFineGridOnAHugeArenaIsRefusedBeforeItIsBuilt) {
  auto task = nlohmann::json::parse(slurp(std::string(AUTOMODE_SOURCE_DIR) + "/resources/tasks/lcn.json"));
  task["conformance"] = "legacy";
  task["arena"]["side_m"] = 100.0;
  task["objective"]["grid_h"] = 0.001;
  const std::string path = temp_file("huge_grid.json", task.dump());
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_cli("tasks check " + path);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("objective.grid_h: 0.001 on an arena of side 100 m gives"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 30.0) << "the grid was built";  // a hang guard, not a timing claim
}

// F10: --budget 0 said "expected --method, --task and --budget", as if it were missing
TEST(HostileInputCli, ABudgetOfZeroIsNamedAsOutOfRange) {
  const auto r = run_cli("design --method vanilla --task smoke --budget 0 --out " + ::testing::TempDir() + "hostile_budget0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--budget: Value 0 not in range 1 to 100000000"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(::testing::TempDir() + "hostile_budget0"));
}

}  // namespace
}  // namespace automode
