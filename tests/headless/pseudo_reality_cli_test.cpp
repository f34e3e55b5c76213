// automode evaluate --environment simulation|pseudo-reality [--profile FILE]
// (protocol-and-analysis.md §4.1): the built-in profile, a profile file, and their errors.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::temp_path;

const std::string kF4 =
    "'--nstates 4 --s0 0 --rwm0 20 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 3 --p0x1 3 --w0x1 2.5 --s1 1 "
    "--n1 1 --n1x0 0 --c1x0 5 --p1x0 0.02 --s2 4 --att2 3 --n2 1 --n2x0 2 --c2x0 4 --p2x0 2 --w2x0 5 --s3 3 --n3 2 "
    "--n3x0 1 --c3x0 0 --p3x0 1 --n3x1 0 --c3x1 2 --p3x1 0.5'";

std::string evaluate(const std::string& extra, const std::string& format = "csv", int jobs = 2) {
  auto r = run_cli("evaluate --task aac --fsm " + kF4 + " --runs 4 --seed 3 --jobs " + std::to_string(jobs) +
                   " --format " + format + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << extra << ": " << r.err;
  return r.out;
}

TEST(PseudoRealityCli, EvaluatesWithTheBuiltInProfile) {
  const std::string sim = evaluate("");
  EXPECT_EQ(evaluate("--environment simulation"), sim);
  const std::string pseudo = evaluate("--environment pseudo-reality");
  EXPECT_NE(pseudo, sim);
  EXPECT_EQ(evaluate("--environment pseudo-reality", "csv", 1), pseudo) << "reproducible whatever the threads";
  auto j = nlohmann::json::parse(evaluate("--environment pseudo-reality", "json"));
  EXPECT_EQ(j["environment"], "pseudo-reality");
  EXPECT_EQ(j["pseudo_reality_profile"]["name"], "default");
  EXPECT_EQ(j["pseudo_reality_profile"]["rab"]["loss_probability"], 0.9);
  EXPECT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(nlohmann::json::parse(evaluate("", "json"))["environment"], "simulation");
}

// A profile that spells out the design model (and no pre-run) reproduces the simulation exactly;
// the shipped default file reproduces the built-in profile.
TEST(PseudoRealityCli, ProfileFiles) {
  const std::string design_model = temp_path("design_model_profile.json");
  std::ofstream(design_model) << R"({
    "format": "automode-studio-pseudo-reality/1", "name": "design-model", "description": "no perturbation",
    "wheels": {"noise_sd": 0.05, "gain": [1, 1]},
    "proximity": {"rays": "labelled", "noise": 0.05, "gain": [1, 1]},
    "light": {"noise": 0.05, "intensity_factor": 1},
    "ground": {"noise": 0.05, "gray": 0.4980392156862745},
    "rab": {"loss_probability": 0.85, "range_noise_cm": 0, "bearing_noise_rad": 0, "range_bias_cm": [0, 0]},
    "initial_condition": {"prerun_s": 0, "prerun_fsm": "--nstates 1 --s0 0 --rwm0 50"}})";
  EXPECT_EQ(evaluate("--environment pseudo-reality --profile " + design_model), evaluate(""));
  const std::string shipped = std::string(AUTOMODE_SOURCE_DIR) + "/resources/pseudo-reality/default.json";
  EXPECT_EQ(evaluate("--environment pseudo-reality --profile " + shipped), evaluate("--environment pseudo-reality"));
  std::remove(design_model.c_str());
}

TEST(PseudoRealityCli, BadProfilesAreExitTwoNamingTheField) {
  const std::string bad = temp_path("bad_profile.json");
  std::ifstream in(std::string(AUTOMODE_SOURCE_DIR) + "/resources/pseudo-reality/default.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["ground"]["gray"] = 4.5;
  std::ofstream(bad) << j.dump();
  auto r = run_cli("evaluate --task aac --fsm " + kF4 + " --runs 1 --environment pseudo-reality --profile " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("bad_profile.json: field ground.gray: expected a number in [0, 1], got 4.5"), std::string::npos)
      << r.err;
  auto missing = run_cli("evaluate --task aac --fsm " + kF4 + " --runs 1 --environment pseudo-reality --profile /nonexistent.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent.json"), std::string::npos) << missing.err;
  auto stray = run_cli("evaluate --task aac --fsm " + kF4 + " --runs 1 --profile " + bad);
  EXPECT_EQ(stray.exit_code, 2);
  EXPECT_NE(stray.err.find("--environment pseudo-reality"), std::string::npos) << stray.err;
  auto unknown = run_cli("evaluate --task aac --fsm " + kF4 + " --runs 1 --environment reality");
  EXPECT_NE(unknown.exit_code, 0);
  std::remove(bad.c_str());
}

}  // namespace
}  // namespace automode
