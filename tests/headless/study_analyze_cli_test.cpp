// automode study analyze DIR: the report directory from a hand-written runs.csv, its ranks against
// R, and the bad inputs (no runs.csv, a malformed line) with exit 2 and the place named.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace automode::testing {
namespace {

namespace fs = std::filesystem;

// pseudo-reality: 2 tasks × 4 run indices × 3 methods (ties and three major failures, cost inf),
// plus sca run 4 without C-Human, which is dropped; simulation: one task, 2 runs
const char* const kRuns =
    "order,task,environment,method,run_index,seed,score,cost,flags,design_hash,version\n"
    "1,sca,pseudo-reality,Chocolate,0,1000,5,-5,,00000000000000a1,1.0.0\n"
    "2,sca,pseudo-reality,Vanilla,0,1000,3,-3,,00000000000000b1,1.0.0\n"
    "3,sca,pseudo-reality,C-Human,0,1000,4,-4,,00000000000000c1,1.0.0\n"
    "4,sca,pseudo-reality,Chocolate,1,1001,4,-4,,00000000000000a1,1.0.0\n"
    "5,sca,pseudo-reality,Vanilla,1,1001,4,-4,,00000000000000b1,1.0.0\n"
    "6,sca,pseudo-reality,C-Human,1,1001,2,-2,,00000000000000c1,1.0.0\n"
    "7,sca,pseudo-reality,Chocolate,2,1002,6,-6,,00000000000000a1,1.0.0\n"
    "8,sca,pseudo-reality,Vanilla,2,1002,1,-1,,00000000000000b1,1.0.0\n"
    "9,sca,pseudo-reality,C-Human,2,1002,6,-6,,00000000000000c1,1.0.0\n"
    "10,sca,pseudo-reality,Chocolate,3,1003,3.5,-3.5,,00000000000000a1,1.0.0\n"
    "11,sca,pseudo-reality,Vanilla,3,1003,2.5,-2.5,,00000000000000b1,1.0.0\n"
    "12,sca,pseudo-reality,C-Human,3,1003,3,-3,,00000000000000c1,1.0.0\n"
    "13,sca,pseudo-reality,Chocolate,4,1004,7,-7,,00000000000000a1,1.0.0\n"
    "14,sca,pseudo-reality,Vanilla,4,1004,2,-2,,00000000000000b1,1.0.0\n"
    "15,spc,pseudo-reality,Chocolate,0,2000,0.2,0.2,,00000000000000a2,1.0.0\n"
    "16,spc,pseudo-reality,Vanilla,0,2000,0.9,inf,major_failure,00000000000000b2,1.0.0\n"
    "17,spc,pseudo-reality,C-Human,0,2000,0.4,0.4,,00000000000000c2,1.0.0\n"
    "18,spc,pseudo-reality,Chocolate,1,2001,0.3,0.3,,00000000000000a2,1.0.0\n"
    "19,spc,pseudo-reality,Vanilla,1,2001,0.8,inf,major_failure,00000000000000b2,1.0.0\n"
    "20,spc,pseudo-reality,C-Human,1,2001,0.7,inf,major_failure,00000000000000c2,1.0.0\n"
    "21,spc,pseudo-reality,Chocolate,2,2002,0.1,0.1,,00000000000000a2,1.0.0\n"
    "22,spc,pseudo-reality,Vanilla,2,2002,0.5,0.5,,00000000000000b2,1.0.0\n"
    "23,spc,pseudo-reality,C-Human,2,2002,0.5,0.5,,00000000000000c2,1.0.0\n"
    "24,spc,pseudo-reality,Chocolate,3,2003,0.6,0.6,,00000000000000a2,1.0.0\n"
    "25,spc,pseudo-reality,Vanilla,3,2003,0.2,0.2,,00000000000000b2,1.0.0\n"
    "26,spc,pseudo-reality,C-Human,3,2003,0.3,0.3,,00000000000000c2,1.0.0\n"
    "27,sca,simulation,Chocolate,0,1000,6,-6,,00000000000000a1,1.0.0\n"
    "28,sca,simulation,Vanilla,0,1000,5,-5,,00000000000000b1,1.0.0\n"
    "29,sca,simulation,C-Human,0,1000,4,-4,,00000000000000c1,1.0.0\n"
    "30,sca,simulation,Chocolate,1,1001,5.5,-5.5,,00000000000000a1,1.0.0\n"
    "31,sca,simulation,Vanilla,1,1001,5.5,-5.5,,00000000000000b1,1.0.0\n"
    "32,sca,simulation,C-Human,1,1001,3,-3,,00000000000000c1,1.0.0\n";

const char* const kStudy =
    R"({"format":"automode-studio-study/1","name":"fixture-study","seed":2015,"tasks":["sca","spc"],
        "methods":[{"name":"Chocolate","kind":"chocolate"},{"name":"Vanilla","kind":"vanilla"},{"name":"C-Human","kind":"c-human"}]})";

std::string fixture_dir(const std::string& name, const std::string& runs, bool with_study = true) {
  const fs::path dir = fs::path(temp_path(name + "_" + std::to_string(::getpid())));
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (!runs.empty()) std::ofstream(dir / "runs.csv") << runs;
  if (with_study) std::ofstream(dir / "study.json") << kStudy;
  return dir.string();
}

// CSV rows keyed by their first two fields ("environment,method")
std::map<std::string, std::vector<std::string>> rows_by_key(const std::string& csv) {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    if (f.size() >= 2) out[f[0] + "," + f[1]] = f;
  }
  return out;
}

double num(const std::string& s) { return std::stod(s); }

size_t count(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) ++n;
  return n;
}

TEST(StudyAnalyzeCli, WritesTheReportWithRanksAsR) {
  const std::string dir = fixture_dir("study_analyze_ok", kRuns);
  const std::string report = dir + "/rep";
  const CliResult r = run_cli("study analyze " + dir + " -o " + report);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("pseudo-reality: k = 3, b = 8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dropped blocks: 1"), std::string::npos) << r.out;
  for (const char* f : {"ranks.csv", "friedman.csv", "summary.csv", "runs-ranked.csv"}) EXPECT_TRUE(fs::exists(report + "/" + f)) << f;
  // the engine build (no Qt) writes the tables and says that the rest needs the studio build
  for (const char* f : {"report.html", "expected-ranks-pseudo-reality.svg", "expected-ranks-pseudo-reality.png",
                        "expected-ranks-simulation.svg", "expected-ranks-simulation.png", "boxplots-sca.svg",
                        "boxplots-sca.png", "boxplots-spc.svg", "boxplots-spc.png"})
    EXPECT_EQ(fs::exists(report + "/" + f), AUTOMODE_CLI_DRAWS == 1) << f;
  EXPECT_EQ(r.err.find("built without Qt") != std::string::npos, AUTOMODE_CLI_DRAWS == 0) << r.err;

  const std::string ranks = slurp(report + "/ranks.csv");
  EXPECT_EQ(ranks.substr(0, ranks.find('\n')), "environment,method,rank_sum,expected_rank,cd,ci_low,ci_high");
  auto rows = rows_by_key(ranks);
  // R: m <- matrix(c(-5,-3,-4, -4,-4,-2, -6,-1,-6, -3.5,-2.5,-3, 0.2,Inf,0.4, 0.3,Inf,Inf, 0.1,0.5,0.5, 0.6,0.2,0.3),
  //      ncol=3, byrow=TRUE); r <- t(apply(m, 1, rank)); colSums(r); colSums(r)/8 → 11 19.5 17.5; 1.375 2.4375 2.1875
  // R: CD <- qt(0.975, 14)*sqrt(2*(8*sum(r^2) - sum(colSums(r)^2))/14) → 6.9024630221861818; CD/8/2 → 0.43140393888663636
  const std::vector<std::pair<std::string, double>> expected = {{"Chocolate", 1.375}, {"Vanilla", 2.4375}, {"C-Human", 2.1875}};
  const std::vector<double> sums = {11, 19.5, 17.5};
  for (size_t j = 0; j < expected.size(); ++j) {
    const auto& row = rows["pseudo-reality," + expected[j].first];
    ASSERT_EQ(row.size(), 7u) << expected[j].first;
    EXPECT_DOUBLE_EQ(num(row[2]), sums[j]);
    EXPECT_DOUBLE_EQ(num(row[3]), expected[j].second);
    EXPECT_NEAR(num(row[4]), 6.9024630221861818, 1e-11);
    EXPECT_NEAR(num(row[5]), expected[j].second - 0.43140393888663636, 1e-12);
    EXPECT_NEAR(num(row[6]), expected[j].second + 0.43140393888663636, 1e-12);
  }
  // R: friedman.test(m) → Friedman chi-squared = 5.6428571428571432, df = 2, p-value = 0.059520852155650103; qt(0.975, 14) → 2.1447866879178039
  auto f = rows_by_key(slurp(report + "/friedman.csv"));
  const auto& pr = f["pseudo-reality,3"];
  ASSERT_EQ(pr.size(), 8u);
  EXPECT_EQ(pr[2], "8");
  EXPECT_NEAR(num(pr[3]), 5.6428571428571432, 1e-12);
  EXPECT_EQ(pr[4], "2");
  EXPECT_NEAR(num(pr[5]), 0.059520852155650103, 1e-14);
  EXPECT_NEAR(num(pr[6]), 0.86280787777327272, 1e-12);
  EXPECT_NEAR(num(pr[7]), 2.1447866879178039, 1e-12);
  // simulation, 2 blocks: R: friedman.test(matrix(c(-6,-5,-4, -5.5,-5.5,-3), ncol=3, byrow=TRUE))
  //   → Friedman chi-squared = 3.7142857142857144, p-value = 0.15611804531597107
  const auto& sim = f["simulation,3"];
  ASSERT_EQ(sim.size(), 8u);
  EXPECT_NEAR(num(sim[3]), 3.7142857142857144, 1e-12);
  EXPECT_NEAR(num(sim[5]), 0.15611804531597107, 1e-14);

  // summary: R: boxplot.stats(c(0.5, 0.2)) → median 0.35, hinges 0.2 0.5; two failures left out
  EXPECT_NE(slurp(report + "/summary.csv").find("\npseudo-reality,spc,Vanilla,2,0.35,0.35,0.2,0.5,2\n"), std::string::npos);
  // the dropped block has no rank in runs-ranked.csv
  EXPECT_NE(slurp(report + "/runs-ranked.csv").find("\n14,sca,pseudo-reality,Vanilla,4,1004,2,-2,,00000000000000b1,1.0.0,\n"),
            std::string::npos);

  if (AUTOMODE_CLI_DRAWS == 0) return;
  const std::string html = slurp(report + "/report.html");
  EXPECT_EQ(count(html, "<svg"), 4u);  // two expected-rank plots, two task panels, inline
  EXPECT_EQ(count(html, "<?xml"), 0u);
  EXPECT_NE(html.find("fixture-study"), std::string::npos);
  EXPECT_NE(html.find("<td>2015</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>C-Human</td></tr>"), std::string::npos);  // the dropped block's missing method
}

TEST(StudyAnalyzeCli, DefaultReportDirectoryAndWithinTaskCheck) {
  const std::string dir = fixture_dir("study_analyze_default", kRuns, false);
  const CliResult r = run_cli("study analyze " + dir + " --rank-within-task");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::exists(dir + "/report/report.html"), AUTOMODE_CLI_DRAWS == 1);
  EXPECT_EQ(fs::exists(dir + "/report/expected-ranks-pseudo-reality-within-task.svg"), AUTOMODE_CLI_DRAWS == 1);
  // R (the ms function of tests/experiments/analysis/study_analysis_test.cpp on the pseudo-reality costs)
  //   → T 5.8197674418604652, p 0.054482064624676557
  auto f = rows_by_key(slurp(dir + "/report/friedman-within-task.csv"));
  const auto& pr = f["pseudo-reality,3"];
  ASSERT_EQ(pr.size(), 8u);
  EXPECT_EQ(pr[2], "2");
  EXPECT_NEAR(num(pr[3]), 5.8197674418604652, 1e-11);
  EXPECT_NEAR(num(pr[5]), 0.054482064624676557, 1e-13);
  EXPECT_NE(r.out.find("(ranked within task)"), std::string::npos);
}

TEST(StudyAnalyzeCli, AnUnfinishedLastLineIsLeftOutAndReported) {
  // a study killed while writing a row: the analysis runs on the finished rows
  const std::string dir = fixture_dir("study_analyze_torn", std::string(kRuns) + "33,sca,simulation,Choc");
  const CliResult r = run_cli("study analyze " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + dir + "/runs.csv:34: unfinished last line left out"), std::string::npos) << r.err;
  if (AUTOMODE_CLI_DRAWS == 1) {
    EXPECT_NE(slurp(dir + "/report/report.html").find("runs.csv:34: unfinished last line left out"), std::string::npos);
  }
}

TEST(StudyAnalyzeCli, BadInputExitsTwoNamingThePlace) {
  const std::string empty = fixture_dir("study_analyze_empty", "");
  CliResult r = run_cli("study analyze " + empty);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(empty + ": no runs.csv"), std::string::npos) << r.err;

  r = run_cli("study analyze " + empty + "/nonexistent");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nonexistent: not a study directory"), std::string::npos) << r.err;

  const std::string bad = fixture_dir("study_analyze_bad",
                                      "order,task,environment,method,run_index,seed,score,cost,flags,design_hash,version\n"
                                      "1,sca,pseudo-reality,Chocolate,0,1000,5,-5,,00000000000000a1,1.0.0\n"
                                      "2,sca,pseudo-reality,C-Human,0,1000,4,four,,00000000000000c1,1.0.0\n");
  r = run_cli("study analyze " + bad);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad + "/runs.csv:3: cost: \"four\" is neither a number nor inf"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(bad + "/report/report.html"));

  const std::string bad_study = fixture_dir("study_analyze_bad_study", kRuns, false);
  std::ofstream(bad_study + "/study.json") << "{not json";
  r = run_cli("study analyze " + bad_study);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(bad_study + "/study.json: not a JSON object"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace automode::testing
