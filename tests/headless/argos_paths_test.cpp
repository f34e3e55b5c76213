// `automode export --to argos` takes AutoMoDe's library and the loop functions' build from the
// option, else the environment, else $XDG_CONFIG_HOME/automode-studio/argos.json, else the default;
// a bad config file is exit 2 naming the file and the key. Run as a user runs the CLI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::temp_path;

const std::string kExport = "export --to argos --task aac --fsm '--nstates 1 --s0 1'";

// the environment of the CLI runs of one test, restored after it
class ArgosPathsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : {"XDG_CONFIG_HOME", "AUTOMODE_LIBRARY", "AUTOMODE_LOOP_FUNCTIONS_BUILD"}) {
      const char* v = std::getenv(name);
      saved_.push_back({name, v ? std::optional<std::string>(v) : std::nullopt});
      ::unsetenv(name);
    }
    config_home_ = temp_path("argos_paths_config_" + std::to_string(::getpid()));
    std::filesystem::create_directories(config_home_ + "/automode-studio");
    ::setenv("XDG_CONFIG_HOME", config_home_.c_str(), 1);
  }
  void TearDown() override {
    std::filesystem::remove_all(config_home_);
    for (const auto& [name, value] : saved_) {
      if (value) ::setenv(name.c_str(), value->c_str(), 1);
      else ::unsetenv(name.c_str());
    }
  }
  std::string write_config(const std::string& text) {
    const std::string path = config_home_ + "/automode-studio/argos.json";
    std::ofstream(path) << text;
    return path;
  }
  static std::string library(const std::string& xml) { return attribute_after(xml, "<automode_controller", "library"); }
  static std::string loop_library(const std::string& xml) { return attribute_after(xml, "<loop_functions", "library"); }

 private:
  static std::string attribute_after(const std::string& xml, const std::string& tag, const std::string& name) {
    const size_t at = xml.find(tag);
    if (at == std::string::npos) return "<no " + tag + ">";
    const size_t start = xml.find(name + "=\"", at) + name.size() + 2;
    return xml.substr(start, xml.find('"', start) - start);
  }
  std::string config_home_;
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

TEST_F(ArgosPathsCli, DefaultsWhenNothingIsSetAndTheNoteSaysHowToSetThem) {
  auto r = run_cli(kExport);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(library(r.out), "AutoMoDe/build/src/libautomode.so");
  EXPECT_EQ(loop_library(r.out), "experiments-loop-functions/build/loop-functions/chocolate/AAC/libchocolate_aac_loopfunc.so");
  EXPECT_NE(r.err.find("default; set --automode-library, $AUTOMODE_LIBRARY or \"automode_library\" in "), std::string::npos)
      << r.err;
}

TEST_F(ArgosPathsCli, OptionBeatsEnvironmentBeatsConfig) {
  const std::string config =
      write_config(R"({"automode_library": "/cfg/libautomode.so", "loop_functions_build": "/cfg/elf"})");
  auto from_config = run_cli(kExport);
  ASSERT_EQ(from_config.exit_code, 0) << from_config.err;
  EXPECT_EQ(library(from_config.out), "/cfg/libautomode.so");
  EXPECT_EQ(loop_library(from_config.out), "/cfg/elf/loop-functions/chocolate/AAC/libchocolate_aac_loopfunc.so");
  EXPECT_NE(from_config.err.find("(from " + config + ": \"automode_library\")"), std::string::npos) << from_config.err;

  ::setenv("AUTOMODE_LIBRARY", "/env/libautomode.so", 1);
  auto from_env = run_cli(kExport);
  ASSERT_EQ(from_env.exit_code, 0) << from_env.err;
  EXPECT_EQ(library(from_env.out), "/env/libautomode.so");
  EXPECT_EQ(loop_library(from_env.out), "/cfg/elf/loop-functions/chocolate/AAC/libchocolate_aac_loopfunc.so");
  EXPECT_NE(from_env.err.find("(from $AUTOMODE_LIBRARY)"), std::string::npos) << from_env.err;

  ::setenv("AUTOMODE_LOOP_FUNCTIONS_BUILD", "/env/elf", 1);
  auto from_option = run_cli(kExport + " --automode-library /opt/libautomode.so");
  ASSERT_EQ(from_option.exit_code, 0) << from_option.err;
  EXPECT_EQ(library(from_option.out), "/opt/libautomode.so");
  EXPECT_EQ(loop_library(from_option.out), "/env/elf/loop-functions/chocolate/AAC/libchocolate_aac_loopfunc.so");
  EXPECT_NE(from_option.err.find("(from --automode-library)"), std::string::npos) << from_option.err;
}

TEST_F(ArgosPathsCli, WithoutXdgConfigHomeTheFileIsUnderHome) {
  const std::string home = temp_path("argos_paths_home_" + std::to_string(::getpid()));
  std::filesystem::create_directories(home + "/.config/automode-studio");
  std::ofstream(home + "/.config/automode-studio/argos.json") << R"({"automode_library": "/home-cfg/libautomode.so"})";
  ::unsetenv("XDG_CONFIG_HOME");
  const char* old_home = std::getenv("HOME");
  const std::string saved_home = old_home ? old_home : "";
  ::setenv("HOME", home.c_str(), 1);
  auto r = run_cli(kExport);
  if (old_home) ::setenv("HOME", saved_home.c_str(), 1);
  else ::unsetenv("HOME");
  std::filesystem::remove_all(home);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(library(r.out), "/home-cfg/libautomode.so");
}

TEST_F(ArgosPathsCli, ABadConfigIsExitTwoNamingTheFileAndKey) {
  struct Case {
    std::string text, message;
  };
  for (const Case& c : std::vector<Case>{
           {R"({"automode_library": 3})", "\"automode_library\" must be a non-empty path string, got 3"},
           {R"({"loop_functions_build": ""})", "\"loop_functions_build\" must be a non-empty path string"},
           {R"({"automode_libary": "/x.so"})", "unknown key \"automode_libary\""},
           {R"(["/x.so"])", "expected a JSON object"},
           {R"({"automode_library": "/x.so",)", "not valid JSON (byte "},
       }) {
    const std::string path = write_config(c.text);
    auto r = run_cli(kExport);
    EXPECT_EQ(r.exit_code, 2) << c.text << "\n" << r.err;
    EXPECT_NE(r.err.find(path + ": " + c.message), std::string::npos) << c.text << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.text;
  }
  // both paths on the command line: the file is not read
  write_config("not json");
  auto r = run_cli(kExport + " --automode-library /a.so --loop-functions-build /b");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace automode
