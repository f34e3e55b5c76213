// The U-Human workflow from the command line (issue 6): a skeleton generated, filled with an
// obstacle-avoidance controller, built with CMake against the in-tree header, evaluated, recorded
// and benchmarked; bad libraries and existing directories exit 2 with a message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "cli_runner.h"

namespace automode::testing {
namespace {

namespace fs = std::filesystem;

std::string fresh(const std::string& name) {
  const std::string d = ::testing::TempDir() + "controller_cli_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string lib(const std::string& name) { return std::string(AUTOMODE_LIB_DIR) + "/lib" + name + ".so"; }

void replace_in(const std::string& path, const std::string& from, const std::string& to) {
  std::string text = slurp(path);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(path) << text;
}

TEST(ControllerCli, TheSkeletonBuildsLeavesTheRobotsStillAndCanBeFilledWithObstacleAvoidance) {
  const std::string dir = fresh("skeleton") + "/Avoider";
  auto made = run_cli("controller new Avoider -o " + dir + " --task sca");
  ASSERT_EQ(made.exit_code, 0) << made.err;
  for (const char* f : {"CMakeLists.txt", "Avoider.cpp", "run.sh", "README.md"}) EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_TRUE((fs::status(dir + "/run.sh").permissions() & fs::perms::owner_exec) != fs::perms::none);
  // commented instructions for every RM1 variable
  const std::string source = slurp(dir + "/Avoider.cpp");
  for (const char* v : {"in.proximity(", "in.light(", "in.ground(", "in.neighbour_count()", "in.neighbour(m)", "random.uniform()"})
    EXPECT_NE(source.find(v), std::string::npos) << v;

  const std::string build = "cmake -S " + dir + " -B " + dir + "/build > " + dir + "/cmake.log 2>&1 && cmake --build " +
                            dir + "/build >> " + dir + "/cmake.log 2>&1";
  ASSERT_EQ(std::system(build.c_str()), 0) << slurp(dir + "/cmake.log");
  const std::string so = dir + "/build/libAvoider.so";
  ASSERT_TRUE(fs::exists(so));
  auto still = run_cli("evaluate --controller " + so + " --task sca --runs 2 --format csv");
  ASSERT_EQ(still.exit_code, 0) << still.err;
  auto check = run_cli("controller check " + so);
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_NE(check.out.find("controller Avoider, ABI version 1"), std::string::npos) << check.out;

  // standing still, nobody moves: every recorded pose at the last tick equals the first
  const std::string poses = dir + "/still.csv";
  auto recorded = run_cli("record --controller " + so + " --task sca --seed 3 -o " + poses);
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  std::ifstream in(poses);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "t,robot,x,y,theta,state");
  std::vector<std::string> first, last;
  while (std::getline(in, line)) {
    const std::string t = line.substr(0, line.find(','));
    const std::string rest = line.substr(line.find(',') + 1);
    if (t == "0.1") first.push_back(rest);
    if (t == "120") last.push_back(rest);
  }
  ASSERT_EQ(first.size(), 20u);
  EXPECT_EQ(first, last);

  replace_in(dir + "/Avoider.cpp", "    (void)in;\n", "");
  replace_in(dir + "/Avoider.cpp", "    return {0.0, 0.0};",
             "    const double l = in.proximity(0) + in.proximity(1), r = in.proximity(7) + in.proximity(6);\n"
             "    if (l + r < 0.05) return {0.12, 0.12};\n"
             "    return l > r ? Wheels{0.12, -0.12} : Wheels{-0.12, 0.12};");
  const std::string rebuild = "cmake --build " + dir + "/build >> " + dir + "/cmake.log 2>&1";
  ASSERT_EQ(std::system(rebuild.c_str()), 0) << slurp(dir + "/cmake.log");
  auto moving = run_cli("record --controller " + so + " --task sca --seed 3 -o " + dir + "/moving.csv");
  ASSERT_EQ(moving.exit_code, 0) << moving.err;
  EXPECT_NE(slurp(dir + "/moving.csv"), slurp(poses));
  auto bench = run_cli("bench --controller " + so + " --task sca --runs 2 --jobs 1");
  EXPECT_EQ(bench.exit_code, 0) << bench.err;
}

TEST(ControllerCli, AnExistingDirectoryIsRefusedAndLeftUntouched) {
  const std::string dir = fresh("exists");
  std::ofstream(dir + "/mine.txt") << "keep";
  auto r = run_cli("controller new Avoider -o " + dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + ": already exists"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(dir + "/mine.txt"), "keep");
  EXPECT_FALSE(fs::exists(dir + "/CMakeLists.txt"));
  auto bad = run_cli("controller new 'my controller' -o " + dir + "/x");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("expected letters, digits and '_' only"), std::string::npos) << bad.err;
}

TEST(ControllerCli, ALibraryWithoutTheEntryPointOrWithAnotherAbiExits2) {
  auto none = run_cli("evaluate --controller " + lib("controller_no_entry") + " --task aac --runs 1");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("no symbol automode_controller_entry"), std::string::npos) << none.err;
  auto abi = run_cli("record --controller " + lib("controller_wrong_abi") + " --task aac -o /dev/null");
  EXPECT_EQ(abi.exit_code, 2);
  EXPECT_NE(abi.err.find("ABI version 99, expected 1"), std::string::npos) << abi.err;
  auto missing = run_cli("bench --controller /nonexistent.so --task aac");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent.so: no such file"), std::string::npos) << missing.err;
}

TEST(ControllerCli, ACrashingControllerIsReportedWithTheSeedAndTheCliDoesNotCrash) {
  auto r = run_cli("evaluate --controller " + lib("controller_crash") + " --task aac --runs 2 --seed 9");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.exit_code, -1);  // exited, not killed by a signal
  EXPECT_TRUE(std::regex_search(r.err, std::regex("seed 9: controller .*libcontroller_crash.so: the controller (crashed with signal|exited with status)")))
      << r.err;
}

}  // namespace
}  // namespace automode::testing
