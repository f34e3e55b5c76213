// `automode bench --scores`, `--compare`, `--mix` and `--mix-generate` end to end on the smoke task.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::slurp;
using testing::temp_path;

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const std::string kList =
    "id,source,fsm\n"
    "EXPLORE,test,--nstates 1 --s0 0 --rwm0 50\n"
    "STOP,test,--nstates 1 --s0 1\n";

TEST(BenchScores, WritesTheScoresEvaluateGivesForSeedsOneToN) {
  const std::string list = temp_path("bench_scores_list.csv"), out = temp_path("bench_scores.csv");
  write(list, kList);
  std::filesystem::remove(out);
  auto r = run_cli("bench --scores --task smoke --runs 3 --jobs 2 --fsm-list " + list + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines_of(slurp(out));
  ASSERT_EQ(rows.size(), 1u + 2 * 3);
  EXPECT_EQ(rows[0], "task,fsm_id,seed,score");
  // the same runs as evaluate on seeds 1..3, in the same number format
  auto e = run_cli("evaluate --task smoke --fsm '--nstates 1 --s0 0 --rwm0 50' --runs 3 --format csv");
  const auto eval_rows = lines_of(e.out);
  for (int k = 1; k <= 3; ++k) {
    const std::string seed_score = eval_rows[k].substr(0, eval_rows[k].rfind(','));  // drop flags
    EXPECT_EQ(rows[k], "smoke,EXPLORE," + seed_score);
  }
  EXPECT_EQ(rows[4].rfind("smoke,STOP,1,", 0), 0u);
  // the settings beside the CSV
  const auto meta = nlohmann::json::parse(slurp(temp_path("bench_scores.json")));
  EXPECT_EQ(meta["runs"], 3);
  EXPECT_EQ(meta["first_seed"], 1);
  EXPECT_TRUE(meta.contains("version"));
  EXPECT_EQ(meta["fsms"].size(), 2u);
}

TEST(BenchScores, DefaultSuiteHasEightFsms) {
  auto r = run_cli("bench --scores --task smoke --runs 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines_of(r.out);
  ASSERT_EQ(rows.size(), 1u + 8);
  for (const char* id : {"F4", "FIG2", "PEN_RWM", "PEN_ATT"}) EXPECT_NE(r.out.find(std::string(",") + id + ",1,"), std::string::npos) << id;
}

TEST(BenchScores, BadFsmListNamesFileAndLine) {
  const std::string list = temp_path("bench_bad_list.csv");
  write(list, "id,source,fsm\nA,x,--nstates 1 --s0 0 --rwm0 50\nB,x,--nstates 1 --s0 0\n");
  auto r = run_cli("bench --scores --task smoke --runs 1 --fsm-list " + list);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(list + ":3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'B'"), std::string::npos) << r.err;
  write(list, "name,fsm\nA,--nstates 1 --s0 1\n");
  r = run_cli("bench --scores --task smoke --runs 1 --fsm-list " + list);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(list + ":1"), std::string::npos) << r.err;
  // design options belong to the plain benchmark
  r = run_cli("bench --scores --task smoke --fsm '--nstates 1 --s0 1'");
  EXPECT_EQ(r.exit_code, 2);
}

// scores.csv of two FSMs on two tasks from explicit values
std::string scores_csv(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& zeros) {
  std::string s = "task,fsm_id,seed,score\n";
  for (size_t k = 0; k < a.size(); ++k) s += "sca,A," + std::to_string(k + 1) + "," + std::to_string(a[k]) + "\n";
  for (size_t k = 0; k < b.size(); ++k) s += "sca,B," + std::to_string(k + 1) + "," + std::to_string(b[k]) + "\n";
  for (size_t k = 0; k < zeros.size(); ++k) s += "lcn,Z," + std::to_string(k + 1) + "," + std::to_string(zeros[k]) + "\n";
  return s;
}

std::vector<double> ramp(int n, double from, double step) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(from + k * step);
  return v;
}

TEST(BenchCompare, EqualDistributionsPass) {
  const std::string before = temp_path("cmp_before.csv"), after = temp_path("cmp_after.csv");
  // lcn/Z has a median of 0 and a spread of 10: the absolute tolerance is 0.2
  std::vector<double> z(30, 0.0);
  for (int k = 0; k < 10; ++k) z[k] = k + 1;
  write(before, scores_csv(ramp(40, 100, 1), ramp(40, 50, 2), z));
  // the same values in another order: medians equal, p = 1
  auto a = ramp(40, 100, 1), b = ramp(40, 50, 2);
  std::reverse(a.begin(), a.end());
  write(after, scores_csv(a, b, z));
  auto r = run_cli("bench --compare " + before + " " + after);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("3 pairs, 0 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("n/a (|d| <= 0.2)"), std::string::npos) << r.out;
  auto j = run_cli("bench --compare " + before + " " + after + " --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto js = nlohmann::json::parse(j.out);
  EXPECT_TRUE(js["passed"].get<bool>());
  ASSERT_EQ(js["pairs"].size(), 3u);
  EXPECT_DOUBLE_EQ(js["pairs"][0]["p_value"].get<double>(), 1.0);
  EXPECT_TRUE(js["pairs"][2]["relative_difference"].is_null());
}

TEST(BenchCompare, AMovedMedianOrDistributionFails) {
  const std::string before = temp_path("cmp_before2.csv"), after = temp_path("cmp_after2.csv");
  const std::vector<double> z(20, 0.0);
  write(before, scores_csv(ramp(40, 100, 1), ramp(40, 50, 2), z));
  // A: +1.5 % on the median, shift far below significance → passes; B: +10 % → fails on both counts
  write(after, scores_csv(ramp(40, 101.8, 1), ramp(40, 59.9, 2), z));
  auto r = run_cli("bench --compare " + before + " " + after + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["passed"].get<bool>());
  EXPECT_EQ(j["failed"], 1);
  EXPECT_EQ(j["pairs"][0]["verdict"], "ok");
  EXPECT_NEAR(j["pairs"][0]["relative_difference"].get<double>(), 1.8 / 119.5, 1e-9);
  EXPECT_EQ(j["pairs"][1]["verdict"], "median moved");
  // the tolerance and alpha are options
  r = run_cli("bench --compare " + before + " " + after + " --median-tolerance 0.2 --alpha 0.0001");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  // a pair of BEFORE missing from AFTER fails
  write(after, "task,fsm_id,seed,score\nsca,A,1,100\n");
  r = run_cli("bench --compare " + before + " " + after);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("missing in AFTER"), std::string::npos) << r.out;
}

TEST(BenchCompare, BadFileNamesTheLine) {
  const std::string before = temp_path("cmp_bad.csv");
  write(before, "task,fsm_id,seed,score\nsca,A,1,12\nsca,A,2,twelve\n");
  auto r = run_cli("bench --compare " + before + " " + before);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(before + ":3"), std::string::npos) << r.err;
  write(before, "task,fsm,seed,score\n");
  r = run_cli("bench --compare " + before + " " + before);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fsm_id"), std::string::npos) << r.err;
}

TEST(BenchMix, ReportsThroughputPerCoreOnTheStoredSample) {
  auto r = run_cli("bench --mix --task smoke --runs 4 --jobs 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mix"]["pfsms"], 400);
  EXPECT_TRUE(j["mix"]["provenance"].contains("version"));
  EXPECT_EQ(j["mix"]["provenance"]["sampled"]["count"], 200);
  ASSERT_EQ(j["tasks"].size(), 1u);
  const auto& t = j["tasks"][0];
  EXPECT_EQ(t["runs"], 4);
  const double per_second = t["evaluations_per_second"].get<double>();
  EXPECT_GT(per_second, 0);
  EXPECT_DOUBLE_EQ(t["evaluations_per_second_per_core"].get<double>(), per_second / 2);
  // the first runs are the first PFSMs of the sample, all sampled ones
  EXPECT_EQ(t["by_source"]["sampled"]["runs"], 4);
  EXPECT_GT(t["ms_per_evaluation"]["median"].get<double>(), 0);
  // the stored sample: 200 sampled and 200 designed PFSMs, the designed ones distinct
  const auto rows = lines_of(slurp(std::string(AUTOMODE_SOURCE_DIR) + "/resources/bench/mix.csv"));
  ASSERT_EQ(rows.size(), 401u);
  std::set<std::string> designed;
  int sampled = 0;
  for (size_t k = 1; k < rows.size(); ++k) {
    const auto first = rows[k].find(','), second = rows[k].find(',', first + 1);
    const std::string source = rows[k].substr(first + 1, second - first - 1);
    if (source == "sampled") ++sampled;
    else if (source.rfind("designed ", 0) == 0) designed.insert(rows[k].substr(second + 1));
  }
  EXPECT_EQ(sampled, 200);
  EXPECT_EQ(designed.size(), 200u);
  // design options are not for --mix
  EXPECT_EQ(run_cli("bench --mix --task smoke --fsm '--nstates 1 --s0 1'").exit_code, 2);
}

TEST(BenchMix, GeneratorTakesChocolatesFirstSamplesAndItsLateCandidates) {
  const std::string design = temp_path("bench_mix_design"), out = temp_path("bench_mix_out");
  std::filesystem::remove_all(design);
  std::filesystem::remove_all(out);
  auto d = run_cli("design --method chocolate --task smoke --budget 900 --seed 3 --jobs 2 --quiet --out " + design);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  auto g = run_cli("bench --mix-generate " + out + " --mix-seed 3 --mix-sampled 6 --mix-designed 5 --mix-ledger " + design +
                   "/evaluations.csv");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  // candidate k of the design's first iteration is the k-th uniform sample of the same seed
  std::map<long, std::string> first_iteration;
  std::map<std::string, int> last_iteration;
  const auto ledger = lines_of(slurp(design + "/evaluations.csv"));
  for (size_t k = 1; k < ledger.size(); ++k) {
    std::vector<std::string> f;
    // the design is the quoted column before the row's check; the columns before it hold no comma
    const std::string row = ledger[k].substr(0, ledger[k].rfind(','));
    const size_t quote = row.rfind(",\"");
    std::stringstream s(row.substr(0, quote));
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    const std::string fsm = row.substr(quote + 2, row.size() - quote - 3);
    if (f[3] == "1") first_iteration[std::stol(f[7])] = fsm;
    last_iteration[fsm] = std::max(last_iteration[fsm], std::stoi(f[3]));
  }
  const auto rows = lines_of(slurp(out + "/mix.csv"));
  ASSERT_EQ(rows.size(), 1u + 6 + 5);
  int max_iteration = 0;
  for (const auto& [_, it] : last_iteration) max_iteration = std::max(max_iteration, it);
  std::set<std::string> seen;
  for (int k = 1; k <= 11; ++k) {
    const auto first = rows[k].find(','), second = rows[k].find(',', first + 1);
    const std::string id = rows[k].substr(0, first), fsm = rows[k].substr(second + 1);
    if (k <= 6) {
      EXPECT_EQ(id, "S00" + std::to_string(k));
      EXPECT_EQ(fsm, first_iteration.at(k)) << k;
    } else {
      EXPECT_EQ(id, "D00" + std::to_string(k - 6));
      ASSERT_TRUE(last_iteration.count(fsm)) << fsm;
      // the first designed one was raced in the design's last iteration
      if (k == 7) {
        EXPECT_EQ(last_iteration.at(fsm), max_iteration);
      }
      EXPECT_EQ(rows[k].substr(first + 1, second - first - 1), "designed smoke iteration " + std::to_string(last_iteration.at(fsm)));
    }
    EXPECT_TRUE(k <= 6 || seen.insert(fsm).second) << "designed PFSMs are distinct";
  }
  const auto meta = nlohmann::json::parse(slurp(out + "/mix.json"));
  EXPECT_EQ(meta["sampled"]["seed"], 3);
  EXPECT_EQ(meta["designed"][0]["design"]["budget"], 900);
  EXPECT_EQ(meta["designed"][0]["count"], 5);
  // a ledger that is not one fails with its name
  const std::string bad = temp_path("bench_mix_bad.csv");
  write(bad, "run,score\n1,2\n");
  g = run_cli("bench --mix-generate " + out + " --mix-ledger " + bad);
  EXPECT_EQ(g.exit_code, 2);
  EXPECT_NE(g.err.find(bad + ":1"), std::string::npos) << g.err;
}

}  // namespace
}  // namespace automode
