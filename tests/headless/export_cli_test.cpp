// automode export: the three deployment targets as a user runs them, and bad input (exit 2).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::slurp;
using testing::temp_path;

const std::string kCanonical =
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1";
const std::string kNamed =
    "--nstates 2 --s0 attraction --alpha0 5 --n0 1 --n0x0 1 --c0x0 black-floor --beta0x0 1 --s1 stop --n1 2 "
    "--n1x0 0 --c1x0 fixed-probability --beta1x0 0.25 --n1x1 0 --c1x1 gray-floor --beta1x1 1";

std::string write(const std::string& name, const std::string& content) {
  const std::string path = temp_path(name);
  std::ofstream(path) << content;
  return path;
}

std::string weights_text() {
  std::string w;
  for (int i = 0; i < 50; ++i) w += std::to_string((i % 11) - 5) + (i < 49 ? " " : "\n");
  return w;
}

TEST(ExportCli, AutomodePrintsTheCanonicalString) {
  auto r = run_cli("export --to automode --fsm '" + kNamed + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, kCanonical + "\n");
}

TEST(ExportCli, DesignTakesEveryDesignFileKind) {
  const std::string fsm_file =
      write("export_design.fsm", "{\"format\": \"automode-studio-fsm/1\", \"fsm\": \"" + kNamed + "\", \"layout\": null}");
  const std::string text_file = write("export_design.txt", kCanonical + "\n");
  const std::string design_json = write("export_design.json", "{\"best\": {\"fsm\": \"" + kCanonical + "\"}}");
  for (const std::string& f : {fsm_file, text_file, design_json}) {
    auto r = run_cli("export --to automode --design " + f);
    ASSERT_EQ(r.exit_code, 0) << f << ": " << r.err;
    EXPECT_EQ(r.out, kCanonical + "\n") << f;
  }
  const std::string weights = write("export_weights.txt", weights_text());
  auto neat = run_cli("export --to neat --design " + weights);
  ASSERT_EQ(neat.exit_code, 0) << neat.err;
  EXPECT_NE(neat.out.find("genomestart 1\n"), std::string::npos);
  EXPECT_NE(neat.out.find("\ngene 1 1 26 -5 0 1 -5 1\n"), std::string::npos) << neat.out;  // w[0]: input 0 → left
  EXPECT_NE(neat.out.find("\ngene 1 1 27 -2 0 2 -2 1\n"), std::string::npos);  // w[25] = (25 % 11) − 5: input 0 → right
}

TEST(ExportCli, NeatWritesTheGenomeFile) {
  const std::string out = temp_path("export_genome.txt");
  std::remove(out.c_str());
  auto r = run_cli("export --to neat --weights-file " + write("export_w2.txt", weights_text()) + " -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string genome = slurp(out);
  EXPECT_NE(genome.find("genomestart 1\ntrait 1 0.1 0 0 0 0 0 0 0\nnode 1 0 1 1\n"), std::string::npos);
  EXPECT_NE(genome.find("node 25 0 1 3\nnode 26 0 0 2\nnode 27 0 0 2\n"), std::string::npos);
  EXPECT_NE(genome.find("genomeend 1\n"), std::string::npos);
}

TEST(ExportCli, ArgosForAPaperTask) {
  const std::string out = temp_path("export_sca.argos");
  std::remove(out.c_str());
  auto r = run_cli("export --to argos --task sca --seed 5 --fsm '" + kCanonical + "' -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("chocolate_sca_loop_functions"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("known differences"), std::string::npos);
  const std::string xml = slurp(out);
  EXPECT_NE(xml.find("fsm-config=\"" + kCanonical + "\""), std::string::npos);
  EXPECT_NE(xml.find("random_seed=\"5\""), std::string::npos);
  EXPECT_NE(xml.find("<e-puck id=\"epuck20\">"), std::string::npos);
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout " + out).c_str()), 0) << "not well-formed XML";
  }
  // the e-pucks stand at the studio's placement for the seed: same seed, same file
  auto again = run_cli("export --to argos --task sca --seed 5 --fsm '" + kCanonical + "'");
  ASSERT_EQ(again.exit_code, 0);
  EXPECT_EQ(again.out, xml);
  auto other = run_cli("export --to argos --task sca --seed 6 --fsm '" + kCanonical + "'");
  EXPECT_NE(other.out, xml);
}

TEST(ExportCli, ArgosForATaskWithoutLoopFunction) {
  auto r = run_cli("export --to argos --task aggregation --fsm '" + kCanonical + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("No loop function exists for task aggregation"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("<loop_functions"), std::string::npos);
  EXPECT_NE(r.out.find("No loop function exists for task aggregation"), std::string::npos);
}

TEST(ExportCli, BadInputExitsWithTwoAndSaysWhy) {
  const std::string weights = write("export_w3.txt", weights_text());
  const std::string five_states =
      "--nstates 5 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 1 --s2 1 --s3 1 --s4 1";
  const std::string five_edges =
      "--nstates 2 --s0 1 --n0 5 --n0x0 0 --c0x0 5 --p0x0 0.5 --n0x1 0 --c0x1 5 --p0x1 0.5 --n0x2 0 --c0x2 5 "
      "--p0x2 0.5 --n0x3 0 --c0x3 5 --p0x3 0.5 --n0x4 0 --c0x4 5 --p0x4 0.5 --s1 1";
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases{
      {"export --to automode --fsm '" + five_states + "'", "nstates"},
      {"export --to argos --task sca --fsm '" + five_edges + "'", "--n0"},
      {"export --to automode --lenient --fsm '--nstates 1 --s0 0 --rwm0 0'", "outside the design space"},
      {"export --to automode --lenient --fsm '--nstates 1 --s0 4 --att0 9'", "not deployable with AutoMoDe"},
      {"export --to automode --weights-file " + weights, "EvoStick design"},
      {"export --to argos --task sca --weights-file " + weights, "use --to neat"},
      {"export --to neat --fsm '" + kCanonical + "'", "FSM cannot be exported as an ARGoS3-NEAT genome"},
      {"export --to argos --fsm '" + kCanonical + "'", "--to argos needs --task"},
      {"export --to argos --task nosuchtask --fsm '" + kCanonical + "'", "unknown task \"nosuchtask\""},
      {"export --to argos --task sca --seed 0 --fsm '" + kCanonical + "'", "--seed 0"},
      {"export --to robots --fsm '" + kCanonical + "'", "expected automode, argos or neat"},
      {"export --to automode --task sca --fsm '" + kCanonical + "'", "--task applies to --to argos only"},
      {"export --to automode --design " + temp_path("export_missing_file.fsm"), "export_missing_file.fsm"},
      {"export --to automode --design " + write("export_bad.fsm", "{\"fsm\": 3}"), "\"fsm\" must be a string"},
      {"export --to automode --design " + write("export_bad2.fsm", "{\"fsm\": \"--nstates 1 --s0 9\"}"),
       "export_bad2.fsm: \"fsm\""},
  };
  for (const Case& c : cases) {
    auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\nstderr: " << r.err;
    EXPECT_TRUE(r.out.empty() || r.out.find("genomestart") == std::string::npos) << c.args;
  }
}

TEST(ExportCli, OutputIsNotWrittenOnError) {
  const std::string out = temp_path("export_not_written.argos");
  std::remove(out.c_str());
  auto r = run_cli("export --to argos --task sca --lenient --fsm '--nstates 1 --s0 0 --rwm0 0' -o " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::ifstream(out).good());
}

TEST(ExportCli, ACHumanSessionRecordExportsItsSubmittedFsm) {
  // the bundled record of resources/studies/designs, as `automode evaluate --design` and studies read it
  const std::string record = std::string(AUTOMODE_SOURCE_DIR) + "/resources/studies/designs/c-human-sca.jsonl";
  const std::string text = slurp(record);
  const size_t at = text.rfind("\"fsm\":\"") + 7;
  const std::string submitted = text.substr(at, text.find('"', at) - at);
  auto r = run_cli("export --to automode --design " + record);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, submitted + "\n");
  auto evaluated = run_cli("evaluate --design " + record + " --task sca --runs 1 --format csv");
  EXPECT_EQ(evaluated.exit_code, 0) << evaluated.err;
}

TEST(ExportCli, AControllerLibraryIsNotAnFsmAndIsNamed) {
  const std::string lib = std::string(AUTOMODE_LIB_DIR) + "/libcontroller_still.so";
  auto r = run_cli("export --to automode --controller " + lib);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--controller " + lib + ": a U-Human controller library is C++"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace automode
