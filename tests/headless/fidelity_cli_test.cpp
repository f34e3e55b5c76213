// automode fidelity --reference FILE.csv: a reference made of the studio's own scores agrees with
// itself, a scaled one shows the scale in the relative difference, the id + --fsm-list form and
// --task-file mapping, and bad input names the file, the line and the token with exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace automode::testing {
namespace {

namespace fs = std::filesystem;

// attraction and a random walk score differently on AAC over a few seeds
const std::vector<std::pair<std::string, std::string>> kFsms = {{"ATT", "--nstates 1 --s0 4 --att0 1.03"},
                                                                 {"WALK", "--nstates 1 --s0 0 --rwm0 5"}};
constexpr int kSeeds = 3;

// the studio's own scores of `fsm` on AAC, seeds 1…kSeeds
std::vector<double> own_scores(const std::string& fsm) {
  const CliResult r = run_cli("evaluate --task aac --fsm '" + fsm + "' --runs " + std::to_string(kSeeds) +
                              " --seed 1 --jobs 1 --format json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::vector<double> out;
  for (const auto& run : j["runs"]) out.push_back(run["score"].get<double>());
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = temp_path(name + "_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << text;
  return path;
}

// rows of a CSV without quoted commas, keyed by the column `key`
std::map<std::string, std::map<std::string, std::string>> rows(const std::string& csv, const std::string& key) {
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> header;
  std::map<std::string, std::map<std::string, std::string>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    if (header.empty()) {
      header = f;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < f.size() && i < header.size(); ++i) row[header[i]] = f[i];
    out[row[key]] = row;
  }
  return out;
}

// a reference CSV of task,id,fsm,seed,score: the own scores times `factor`
std::string reference_csv(const std::map<std::string, std::vector<double>>& scores, double factor) {
  std::ostringstream s;
  s << "task,id,fsm,seed,score\n";
  for (const auto& [id, fsm] : kFsms)
    for (int k = 0; k < kSeeds; ++k) s << "AAC," << id << "," << fsm << "," << k + 1 << "," << factor * scores.at(id)[k] << "\n";
  return s.str();
}

// the own scores, evaluated once for the suite
const std::map<std::string, std::vector<double>>& own() {
  static const std::map<std::string, std::vector<double>> scores = [] {
    std::map<std::string, std::vector<double>> out;
    for (const auto& [id, fsm] : kFsms) out[id] = own_scores(fsm);
    return out;
  }();
  return scores;
}

class FidelityCli : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const auto& [id, fsm] : kFsms) ASSERT_EQ(own().at(id).size(), size_t(kSeeds)) << id;
  }
  const std::map<std::string, std::vector<double>>& scores_ = own();
};

TEST_F(FidelityCli, OwnScoresAsTheReferenceAgree) {
  const std::string ref = write("fid_own", reference_csv(scores_, 1));
  const std::string out = temp_path("fid_own_out_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const CliResult r = run_cli("fidelity --reference " + ref + " --jobs 1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("fidelity AAC ATT (1/2)"), std::string::npos) << r.err;  // progress as evaluate's
  EXPECT_NE(r.out.find("Spearman 1.000"), std::string::npos) << r.out;
  const auto pairs = rows(slurp(out + "/pairs.csv"), "id");
  ASSERT_EQ(pairs.size(), 2u);
  for (const auto& [id, fsm] : kFsms) {
    const auto& p = pairs.at(id);
    EXPECT_EQ(p.at("task_here"), "aac");
    EXPECT_EQ(p.at("seeds"), std::to_string(kSeeds));
    EXPECT_DOUBLE_EQ(std::stod(p.at("here_median")), median(scores_.at(id)));
    EXPECT_EQ(p.at("here_median"), p.at("reference_median"));
    EXPECT_EQ(p.at("relative_difference"), "0");
    EXPECT_EQ(p.at("mann_whitney_p"), "1");
    EXPECT_EQ(p.at("within"), "TRUE");
  }
  const auto tasks = rows(slurp(out + "/tasks.csv"), "task");
  ASSERT_EQ(tasks.count("AAC"), 1u);
  EXPECT_EQ(tasks.at("AAC").at("spearman"), "1");
  EXPECT_EQ(tasks.at("AAC").at("share_here_higher"), "0");
  EXPECT_EQ(tasks.at("AAC").at("share_here_lower"), "0");
  EXPECT_EQ(tasks.at("AAC").at("share_within"), "1");
  const auto j = nlohmann::json::parse(slurp(out + "/fidelity.json"));
  ASSERT_TRUE(j["version"].is_string());
  EXPECT_EQ(run_cli("--version").out, "automode " + j["version"].get<std::string>() + "\n");
  EXPECT_EQ(j["reference"]["file"], ref);
  EXPECT_EQ(j["seeds"]["first"], 1);
  EXPECT_EQ(j["settings"]["tolerance"], 0.15);
  EXPECT_EQ(j["settings"]["tasks"][0]["ticks"], 1200);
  ASSERT_EQ(j["pairs"].size(), 2u);
  EXPECT_EQ(j["pairs"][0]["here"], j["pairs"][0]["reference"]);
  const auto runs = slurp(out + "/runs.csv");
  EXPECT_EQ(runs.substr(0, runs.find('\n')), "task,id,seed,score");
  if (AUTOMODE_CLI_DRAWS == 0) {  // the engine build: the tables, no plots, and a note that says so
    EXPECT_FALSE(fs::exists(out + "/scatter-aac.svg"));
    EXPECT_NE(r.err.find("no scatter plots: this automode was built without Qt"), std::string::npos) << r.err;
    return;
  }
  for (const char* f : {"scatter-aac.svg", "scatter-aac.png"}) EXPECT_GT(fs::file_size(out + "/" + f), 1000u) << f;
  EXPECT_NE(slurp(out + "/scatter-aac.svg").find("median in reference"), std::string::npos);
}

TEST_F(FidelityCli, ScaledReferenceShowsInTheRelativeDifference) {
  const std::string ref = write("fid_scaled", reference_csv(scores_, 2));
  const CliResult r = run_cli("fidelity --reference " + ref + " --jobs 1 --tolerance 0.3 --out " +
                              temp_path("fid_scaled_out_" + std::to_string(::getpid())));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto pairs = rows(slurp(temp_path("fid_scaled_out_" + std::to_string(::getpid())) + "/pairs.csv"), "id");
  for (const auto& [id, fsm] : kFsms) {
    const double here = median(scores_.at(id)), there = 2 * here;
    ASSERT_GT(here, 0) << id;
    const auto& p = pairs.at(id);
    EXPECT_NEAR(std::stod(p.at("relative_difference")), (here - there) / there, 1e-12);  // −0.5
    EXPECT_EQ(p.at("within"), "FALSE");  // |−50 %| > 30 %
    EXPECT_LT(std::stod(p.at("mann_whitney_p")), 1);
  }
  const auto tasks = rows(slurp(temp_path("fid_scaled_out_" + std::to_string(::getpid())) + "/tasks.csv"), "task");
  EXPECT_EQ(tasks.at("AAC").at("spearman"), "1");  // scaling keeps the order
  EXPECT_EQ(tasks.at("AAC").at("share_here_lower"), "1");
  EXPECT_EQ(tasks.at("AAC").at("tolerance"), "0.3");
}

TEST_F(FidelityCli, IdsThroughAnFsmListAndTasksMappedCaseInsensitively) {
  std::ostringstream list, ref;
  list << "id,kind,fsm\n";
  for (const auto& [id, fsm] : kFsms) list << id << ",\"hand-written, for the test\"," << fsm << "\n";
  ref << "task,id,seed,score\n";
  for (const auto& [id, fsm] : kFsms)
    for (int k = 0; k < kSeeds; ++k) ref << (k % 2 ? "mine" : "MINE") << "," << id << "," << k + 1 << "," << scores_.at(id)[k] << "\n";
  const CliResult r = run_cli("fidelity --reference " + write("fid_ids", ref.str()) + " --fsm-list " +
                              write("fid_list", list.str()) + " --task-file Mine=aac --jobs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("MINE (aac): 2 pairs, Spearman 1.000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ATT"), std::string::npos) << r.out;
}

// a bad reference: exit 2, one message naming every `expected` part
void expect_bad(const std::string& name, const std::string& csv, const std::vector<std::string>& expected,
                const std::string& extra = "") {
  const std::string path = write(name, csv);
  const CliResult r = run_cli("fidelity --reference " + path + " --jobs 1 " + extra);
  EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
  for (const std::string& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << name << ": " << e << " in " << r.err;
}

TEST(FidelityCliBadInput, NamesFileLineAndToken) {
  const std::string fsm = "--nstates 1 --s0 0 --rwm0 5";
  expect_bad("fid_no_score", "task,fsm,seed\nAAC," + fsm + ",1\n", {"fid_no_score", ":1:", "\"score\""});
  expect_bad("fid_no_fsm", "task,seed,score\nAAC,1,5\n", {":1:", "\"fsm\"", "\"id\""});
  expect_bad("fid_id_no_list", "task,id,seed,score\nAAC,R1,1,5\n", {":1:", "--fsm-list"});
  expect_bad("fid_task", "task,fsm,seed,score\nAAC," + fsm + ",1,5\nNOPE," + fsm + ",1,5\n",
             {"fid_task", ":3:", "unknown task \"NOPE\"", "--task-file NOPE=PATH"});
  expect_bad("fid_fsm", "task,fsm,seed,score\nAAC,--nstates 1 --s0 9,1,5\n", {":2:", "--s0 9"});
  expect_bad("fid_score", "task,fsm,seed,score\nAAC," + fsm + ",1,5\nAAC," + fsm + ",2,abc\n",
             {"fid_score", ":3:", "score \"abc\""});
  expect_bad("fid_seed", "task,fsm,seed,score\nAAC," + fsm + ",x1,5\n", {":2:", "seed \"x1\""});
  expect_bad("fid_twice", "task,fsm,seed,score\nAAC," + fsm + ",1,5\nAAC," + fsm + ",1,6\n", {":3:", "twice"});
  expect_bad("fid_fields", "task,fsm,seed,score\nAAC," + fsm + ",1\n", {":2:", "3 fields"});
  expect_bad("fid_map", "task,fsm,seed,score\nAAC," + fsm + ",1,5\n", {"--task-file AAC: expected ID=PATH"},
             "--task-file AAC");
  expect_bad("fid_unlisted", "task,id,seed,score\nAAC,R9,1,5\n", {":2:", "\"R9\""},
             "--fsm-list " + write("fid_list_a", "id,fsm\nR1," + fsm + "\n"));
  const CliResult missing = run_cli("fidelity --reference /nonexistent/ref.csv");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/ref.csv"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace automode::testing
