// The study analysis (protocol-and-analysis.md §5) against R 4 (options(digits = 17)).
//
// The within-task check uses this R function (Mack–Skillings with ties, scaled ranks, Conover on
// the per-task mean ranks), pasted before each call below as `ms`:
//   ms <- function(x, task, method) {
//     k <- length(unique(method)); M <- NULL; V <- 0
//     for (t in unique(task)) { i <- task == t; r <- rank(x[i]); c <- sum(i) / k
//       M <- rbind(M, tapply((r + (c - 1) / 2) / c, factor(method[i], unique(method)), mean))
//       V <- V + mean((r - mean(r))^2) * (k - 1) / ((k * c - 1) * c^2) }
//     R <- colSums(M); b <- nrow(M); T <- (k - 1) / (k * V) * sum((R - b * (k + 1) / 2)^2)
//     df <- (b - 1) * (k - 1); CD <- qt(0.975, df) * sqrt(2 * (b * sum(M^2) - sum(R^2)) / df)
//     list(R = R, Rbar = R / b, T = T, p = pchisq(T, k - 1, lower.tail = FALSE), CD = CD, CDbar = CD / b) }
#include "experiments/analysis/study_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace automode {
namespace {

// Two tasks × 4 run indices × 3 methods in two environments. "sca" is maximised (cost = −F),
// "spc" minimised (cost = F) with three major failures; pseudo-reality run 4 of sca lacks C-Human.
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
    "20,spc,pseudo-reality,C-Human,1,2001,0.7,inf,penetration;major_failure,00000000000000c2,1.0.0\n"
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
    "32,sca,simulation,C-Human,1,1001,3,-3,,00000000000000c1,1.0.0\n"
    "33,sca,simulation,Chocolate,2,1002,7,-7,,00000000000000a1,1.0.0\n"
    "34,sca,simulation,Vanilla,2,1002,4,-4,,00000000000000b1,1.0.0\n"
    "35,sca,simulation,C-Human,2,1002,5,-5,,00000000000000c1,1.0.0\n"
    "36,sca,simulation,Chocolate,3,1003,6.5,-6.5,,00000000000000a1,1.0.0\n"
    "37,sca,simulation,Vanilla,3,1003,6,-6,,00000000000000b1,1.0.0\n"
    "38,sca,simulation,C-Human,3,1003,4.5,-4.5,,00000000000000c1,1.0.0\n"
    "39,spc,simulation,Chocolate,0,2000,0.1,0.1,,00000000000000a2,1.0.0\n"
    "40,spc,simulation,Vanilla,0,2000,0.2,0.2,,00000000000000b2,1.0.0\n"
    "41,spc,simulation,C-Human,0,2000,0.3,0.3,,00000000000000c2,1.0.0\n"
    "42,spc,simulation,Chocolate,1,2001,0.2,0.2,,00000000000000a2,1.0.0\n"
    "43,spc,simulation,Vanilla,1,2001,0.1,0.1,,00000000000000b2,1.0.0\n"
    "44,spc,simulation,C-Human,1,2001,0.2,0.2,,00000000000000c2,1.0.0\n"
    "45,spc,simulation,Chocolate,2,2002,0.05,0.05,,00000000000000a2,1.0.0\n"
    "46,spc,simulation,Vanilla,2,2002,0.3,0.3,,00000000000000b2,1.0.0\n"
    "47,spc,simulation,C-Human,2,2002,0.25,0.25,,00000000000000c2,1.0.0\n"
    "48,spc,simulation,Chocolate,3,2003,0.15,0.15,,00000000000000a2,1.0.0\n"
    "49,spc,simulation,Vanilla,3,2003,0.15,0.15,,00000000000000b2,1.0.0\n"
    "50,spc,simulation,C-Human,3,2003,0.15,0.15,,00000000000000c2,1.0.0\n";

// In R, the pseudo-reality costs as blocks (task, run index), the dropped block sca/4 left out, are
//   m <- matrix(c(-5,-3,-4, -4,-4,-2, -6,-1,-6, -3.5,-2.5,-3, 0.2,Inf,0.4, 0.3,Inf,Inf, 0.1,0.5,0.5,
//                 0.6,0.2,0.3), ncol=3, byrow=TRUE)
// and "m <- …" below stands for that assignment.

StudyAnalysis analysed(bool within = false) {
  auto runs = parse_study_runs(kRuns, "runs.csv");
  EXPECT_TRUE(runs.ok()) << (runs.ok() ? "" : runs.error().message);
  AnalysisOptions o;
  o.rank_within_task = within;
  auto a = analyze_study(std::move(*runs), o);
  EXPECT_TRUE(a.ok());
  return std::move(*a);
}

const RankAnalysis& ranking(const StudyAnalysis& a, const std::string& env, bool within = false) {
  for (const RankAnalysis& r : within ? a.within_task : a.rankings)
    if (r.environment == env) return r;
  ADD_FAILURE() << "no ranking for " << env;
  static RankAnalysis none;
  return none;
}

std::string parse_error(const std::string& text) {
  auto r = parse_study_runs(text, "DIR/runs.csv");
  return r.ok() ? std::string("(parsed)") : r.error().message;
}

const std::string kHeader = "order,task,environment,method,run_index,seed,score,cost,flags,design_hash,version\n";

TEST(StudyAnalysis, ReadsTheContractsColumns) {
  auto runs = parse_study_runs(kRuns, "runs.csv");
  ASSERT_TRUE(runs.ok());
  ASSERT_EQ(runs->size(), 50u);
  const RunRecord& r = (*runs)[15];
  EXPECT_EQ(r.order, 16);
  EXPECT_EQ(r.task, "spc");
  EXPECT_EQ(r.environment, "pseudo-reality");
  EXPECT_EQ(r.method, "Vanilla");
  EXPECT_EQ(r.run_index, 0);
  EXPECT_EQ(r.seed, 2000u);
  EXPECT_EQ(r.score, 0.9);
  EXPECT_TRUE(std::isinf(r.cost) && r.cost > 0);
  EXPECT_TRUE(r.major_failure());
  EXPECT_EQ(r.design_hash, "00000000000000b2");
  EXPECT_EQ(r.version, "1.0.0");
  EXPECT_EQ(r.line, 17);
  EXPECT_FALSE((*runs)[0].major_failure());
}

// issue 14 F9: a byte order mark (a spreadsheet's save) made the first column unknown
TEST(StudyAnalysis, AByteOrderMarkBeforeTheHeaderIsIgnored) {
  auto plain = parse_study_runs(kRuns, "runs.csv");
  auto marked = parse_study_runs("\xEF\xBB\xBF" + std::string(kRuns), "runs.csv");
  ASSERT_TRUE(marked.ok()) << marked.error().message;
  ASSERT_EQ(marked->size(), plain->size());
  EXPECT_EQ((*marked)[0].order, (*plain)[0].order);
}

TEST(StudyAnalysis, AnUnfinishedLastLineIsLeftOutWithAWarning) {
  // the runner ends every row with "\n"; a kill during the write leaves a row without one, even
  // one that would parse (its last field may be cut)
  for (const std::string tail : {"2,sca,simu", "2,sca,simulation,M,1,1,2,-2,,h,v"}) {
    std::vector<std::string> warnings;
    auto runs = parse_study_runs(kHeader + "1,sca,simulation,M,0,1,2,-2,,h,v\n" + tail, "DIR/runs.csv", &warnings);
    ASSERT_TRUE(runs.ok()) << runs.error().message;
    EXPECT_EQ(runs->size(), 1u);
    EXPECT_EQ(warnings, (std::vector<std::string>{"DIR/runs.csv:3: unfinished last line left out"}));
  }
  // a header alone without its newline is still a header
  EXPECT_TRUE(parse_study_runs(std::string(kRunsHeader), "x").ok());
}

TEST(StudyAnalysis, ColumnsInAnotherOrderAndQuotedFields) {
  auto runs = parse_study_runs(
      "cost,score,task,environment,method,run_index,seed,order,flags,design_hash,version,extra\r\n"
      "Inf,NA,\"a,b\",simulation,M,2,7,3,\"x;major_failure\",h,v,ignored\r\n",
      "f.csv");
  ASSERT_TRUE(runs.ok()) << runs.error().message;
  ASSERT_EQ(runs->size(), 1u);
  EXPECT_EQ((*runs)[0].task, "a,b");
  EXPECT_TRUE(std::isnan((*runs)[0].score));
  EXPECT_TRUE((*runs)[0].major_failure());
  EXPECT_EQ((*runs)[0].order, 3);
}

TEST(StudyAnalysis, BadInputNamesFileAndLine) {
  EXPECT_EQ(parse_error(""), "DIR/runs.csv: empty file (expected the header " + std::string(kRunsHeader) + ")");
  EXPECT_EQ(parse_error("order,task,environment,method,run_index,seed,score,flags,design_hash,version\n"),
            "DIR/runs.csv:1: header lacks the column \"cost\" (expected " + std::string(kRunsHeader) + ")");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,0,1,2,-2,,h,v\n2,sca,simulation,M,1,1,2,minus two,,h,v\n"),
            "DIR/runs.csv:3: cost: \"minus two\" is neither a number nor inf");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,0,1,2,-2,,h\n"), "DIR/runs.csv:2: 10 fields, the header has 11");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,0,1,2,-2,,h,v\n2,sca,simulation,M,0,1,2,-2,,h,v\n"),
            "DIR/runs.csv:3: a second run of M on sca in simulation with run_index 0 (the first is on line 2)");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,-1,1,2,-2,,h,v\n"),
            "DIR/runs.csv:2: run_index: \"-1\" is not a whole number ≥ 0");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,0,x1,2,-2,,h,v\n"),
            "DIR/runs.csv:2: seed: \"x1\" is not an unsigned 64-bit integer");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,0,1,two,-2,,h,v\n"), "DIR/runs.csv:2: score: \"two\" is not a number");
  EXPECT_EQ(parse_error(kHeader + "1,sca,,M,0,1,2,-2,,h,v\n"), "DIR/runs.csv:2: environment is empty");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,0,1,2,-inf,,h,v\n"),
            "DIR/runs.csv:2: cost: \"-inf\" is neither a number nor inf");
  EXPECT_EQ(parse_error(kHeader + "1,\"sca,simulation,M,0,1,2,-2,,h,v\n"), "DIR/runs.csv:2: unterminated quoted field");
  EXPECT_EQ(parse_error(kHeader + "1,sca,simulation,M,0,1,2,-2,,h,v\n2,sca,simu\n"), "DIR/runs.csv:3: 3 fields, the header has 11");
  EXPECT_EQ(parse_study_runs(kHeader, "x").ok(), true);
  EXPECT_FALSE(analyze_study({}).ok());
  EXPECT_FALSE(read_study_runs("/nonexistent/runs.csv").ok());
  EXPECT_EQ(read_study_runs("/nonexistent/runs.csv").error().message, "/nonexistent/runs.csv: cannot read the file");
}

TEST(StudyAnalysis, FriedmanPerEnvironmentWithTiesInfinityAndADroppedBlock) {
  const StudyAnalysis a = analysed();
  EXPECT_EQ(a.environments, (std::vector<std::string>{"pseudo-reality", "simulation"}));
  EXPECT_EQ(a.methods, (std::vector<std::string>{"Chocolate", "Vanilla", "C-Human"}));
  const RankAnalysis& p = ranking(a, "pseudo-reality");
  EXPECT_EQ(p.k, 3);
  EXPECT_EQ(p.b, 8);
  // Rscript -e 'm <- …; r <- t(apply(m, 1, rank)); colSums(r); sum(r^2)' → 11 19.5 17.5; 110
  EXPECT_EQ(p.rank_sums, (std::vector<double>{11, 19.5, 17.5}));
  EXPECT_EQ(p.sum_sq_ranks, 110);
  // ... colSums(r) / nrow(m) → 1.375 2.4375 2.1875
  EXPECT_EQ(p.expected_ranks, (std::vector<double>{1.375, 2.4375, 2.1875}));
  // Rscript -e 'options(digits=17); m <- …; friedman.test(m)'
  //   → Friedman chi-squared = 5.6428571428571432, df = 2, p-value = 0.059520852155650103
  ASSERT_TRUE(p.defined);
  EXPECT_NEAR(p.statistic, 5.6428571428571432, 1e-12);
  EXPECT_EQ(p.df, 2);
  EXPECT_NEAR(p.p_value, 0.059520852155650103, 1e-14);
  // Rscript -e 'options(digits=17); qt(0.975, 14)' → 2.1447866879178039
  EXPECT_EQ(p.t_df, 14);
  EXPECT_NEAR(p.t_quantile, 2.1447866879178039, 1e-12);
  // Rscript -e 'options(digits=17); m <- …; r <- t(apply(m,1,rank)); R <- colSums(r); b <- 8; k <- 3;
  //   df <- (b-1)*(k-1); CD <- qt(0.975, df)*sqrt(2*(b*sum(r^2)-sum(R^2))/df); CD; CD/b'
  //   → 6.9024630221861818; 0.86280787777327272
  EXPECT_NEAR(p.critical_difference, 6.9024630221861818, 1e-11);
  EXPECT_NEAR(p.cd_expected_rank, 0.86280787777327272, 1e-12);
  EXPECT_NEAR(p.ci_low(0), 1.375 - 0.86280787777327272 / 2, 1e-12);
  EXPECT_NEAR(p.ci_high(1), 2.4375 + 0.86280787777327272 / 2, 1e-12);
  EXPECT_EQ(p.by_expected_rank(), (std::vector<size_t>{0, 2, 1}));

  ASSERT_EQ(a.dropped.size(), 1u);
  EXPECT_EQ(a.dropped[0].environment, "pseudo-reality");
  EXPECT_EQ(a.dropped[0].task, "sca");
  EXPECT_EQ(a.dropped[0].run_index, 4);
  EXPECT_EQ(a.dropped[0].missing, (std::vector<std::string>{"C-Human"}));

  const RankAnalysis& s = ranking(a, "simulation");
  EXPECT_EQ(s.b, 8);
  // Rscript -e 'options(digits=17); m <- matrix(c(-6,-5,-4, -5.5,-5.5,-3, -7,-4,-5, -6.5,-6,-4.5, 0.1,0.2,0.3,
  //   0.2,0.1,0.2, 0.05,0.3,0.25, 0.15,0.15,0.15), ncol=3, byrow=TRUE); friedman.test(m)'
  //   → Friedman chi-squared = 7, df = 2, p-value = 0.030197383422318501; colSums(t(apply(m,1,rank))) → 11 16.5 20.5
  EXPECT_NEAR(s.statistic, 7, 1e-12);
  EXPECT_NEAR(s.p_value, 0.030197383422318501, 1e-14);
  EXPECT_EQ(s.rank_sums, (std::vector<double>{11, 16.5, 20.5}));
  EXPECT_EQ(s.sum_sq_ranks, 109);
  // same m; CD <- qt(0.975, 14)*sqrt(2*(8*109-sum(c(11,16.5,20.5)^2))/14); CD; CD/8
  //   → 6.2003045005313053; 0.77503806256641317
  EXPECT_NEAR(s.critical_difference, 6.2003045005313053, 1e-11);
  EXPECT_NEAR(s.cd_expected_rank, 0.77503806256641317, 1e-12);
}

TEST(StudyAnalysis, RanksOfEachRunInItsBlock) {
  const StudyAnalysis a = analysed();
  // spc pseudo-reality run 1: 0.3, inf, inf → 1, 2.5, 2.5 (R: rank(c(0.3, Inf, Inf)))
  EXPECT_EQ(a.run_rank[17], 1);
  EXPECT_EQ(a.run_rank[18], 2.5);
  EXPECT_EQ(a.run_rank[19], 2.5);
  // sca run 2: −6, −1, −6 → 1.5, 3, 1.5
  EXPECT_EQ(a.run_rank[6], 1.5);
  EXPECT_EQ(a.run_rank[7], 3);
  // the dropped block has no rank
  EXPECT_TRUE(std::isnan(a.run_rank[12]));
  EXPECT_TRUE(std::isnan(a.run_rank[13]));
  EXPECT_TRUE(a.run_rank_within_task.empty());
}

TEST(StudyAnalysis, RankWithinTaskSensitivityCheck) {
  const StudyAnalysis a = analysed(true);
  const RankAnalysis& w = ranking(a, "pseudo-reality", true);
  EXPECT_TRUE(w.within_task);
  EXPECT_EQ(w.b, 2);
  // Rscript -e 'ms <- …; x <- c(-5,-3,-4, -4,-4,-2, -6,-1,-6, -3.5,-2.5,-3, 0.2,Inf,0.4, 0.3,Inf,Inf,
  //   0.1,0.5,0.5, 0.6,0.2,0.3); ms(x, rep(c("sca","spc"), each=12), rep(c("Ch","Va","CH"), 8))'
  //   → R 2.84375 4.96875 4.18750; Rbar 1.421875 2.484375 2.093750; T 5.8197674418604652;
  //     p 0.054482064624676557; CD 1.2469112479468654; CDbar 0.62345562397343268
  EXPECT_NEAR(w.rank_sums[0], 2.84375, 1e-12);
  EXPECT_NEAR(w.rank_sums[1], 4.96875, 1e-12);
  EXPECT_NEAR(w.rank_sums[2], 4.1875, 1e-12);
  EXPECT_NEAR(w.expected_ranks[0], 1.421875, 1e-12);
  EXPECT_NEAR(w.statistic, 5.8197674418604652, 1e-11);
  EXPECT_NEAR(w.p_value, 0.054482064624676557, 1e-13);
  // Rscript -e 'options(digits=17); qt(0.975, 2)' → 4.3026527297494619
  EXPECT_EQ(w.t_df, 2);
  EXPECT_NEAR(w.t_quantile, 4.3026527297494619, 1e-12);
  EXPECT_NEAR(w.critical_difference, 1.2469112479468654, 1e-10);
  EXPECT_NEAR(w.cd_expected_rank, 0.62345562397343268, 1e-10);
  // sca, Chocolate run 0 (cost −5): rank 3 of the 12 (R: rank(c(-5,-3,-4,-4,-4,-2,-6,-1,-6,-3.5,-2.5,-3))[1]),
  // scaled (3 + 1.5)/4
  EXPECT_DOUBLE_EQ(a.run_rank_within_task[0], 4.5 / 4);
  EXPECT_TRUE(std::isnan(a.run_rank_within_task[12]));
  // the paired analysis is unchanged by the option
  EXPECT_EQ(ranking(a, "pseudo-reality").rank_sums, (std::vector<double>{11, 19.5, 17.5}));
}

TEST(StudyAnalysis, BoxStatisticsLeaveMajorFailuresOutAndCountThem) {
  const StudyAnalysis a = analysed();
  const BoxSummary* v = a.box("pseudo-reality", "spc", "Vanilla");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->failures, 2);
  EXPECT_EQ(v->runs, 4);
  // Rscript -e 'options(digits=17); boxplot.stats(c(0.5, 0.2))' → stats 0.2 0.2 0.35 0.5 0.5,
  //   conf 0.014831385717576473 0.685168614282423483, n 2
  EXPECT_EQ(v->stats.n, 2);
  EXPECT_NEAR(v->stats.median, 0.35, 1e-15);
  EXPECT_EQ(v->stats.lower_hinge, 0.2);
  EXPECT_EQ(v->stats.upper_hinge, 0.5);
  EXPECT_NEAR(v->stats.notch_low, 0.014831385717576473, 1e-15);
  EXPECT_NEAR(v->mean, 0.35, 1e-15);
  const BoxSummary* h = a.box("pseudo-reality", "spc", "C-Human");
  ASSERT_NE(h, nullptr);
  EXPECT_EQ(h->failures, 1);
  // Rscript -e 'options(digits=17); boxplot.stats(c(0.4, 0.5, 0.3))' → 0.3 0.35 0.4 0.45 0.5; conf 0.30877865746803912 0.49122134253196093
  EXPECT_NEAR(h->stats.lower_hinge, 0.35, 1e-15);
  EXPECT_NEAR(h->stats.median, 0.4, 1e-15);
  EXPECT_NEAR(h->stats.notch_high, 0.49122134253196093, 1e-15);
  // the dropped block's runs still count in the boxes (they are real results):
  // Rscript -e 'options(digits=17); boxplot.stats(c(5,4,6,3.5,7)); mean(c(5,4,6,3.5,7))'
  //   → 3.5 4 5 6 7; conf 3.5868050382201329 6.4131949617798671; 5.1
  const BoxSummary* c = a.box("pseudo-reality", "sca", "Chocolate");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->stats.n, 5);
  EXPECT_EQ(c->stats.median, 5);
  EXPECT_NEAR(c->stats.notch_low, 3.5868050382201329, 1e-14);
  EXPECT_NEAR(c->mean, 5.1, 1e-14);
  EXPECT_EQ(c->failures, 0);
  EXPECT_EQ(a.boxes.size(), 12u);
}

TEST(StudyAnalysis, StudyOrderIsPreferred) {
  auto runs = parse_study_runs(kRuns, "runs.csv");
  ASSERT_TRUE(runs.ok());
  AnalysisOptions o;
  o.methods = {"C-Human", "Unused", "Vanilla"};
  o.tasks = {"spc"};
  auto a = analyze_study(std::move(*runs), o);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->methods, (std::vector<std::string>{"C-Human", "Vanilla", "Chocolate"}));
  EXPECT_EQ(a->tasks, (std::vector<std::string>{"spc", "sca"}));
  EXPECT_EQ(ranking(*a, "pseudo-reality").rank_sums, (std::vector<double>{17.5, 19.5, 11}));
}

TEST(StudyAnalysis, AMethodMissingFromAnEnvironmentIsNotAColumn) {
  auto runs = parse_study_runs(kHeader + "1,t,simulation,A,0,1,1,-1,,h,v\n2,t,simulation,B,0,1,2,-2,,h,v\n"
                                         "3,t,simulation,A,1,2,1,-1,,h,v\n4,t,simulation,B,1,2,2,-2,,h,v\n"
                                         "5,t,tracking-log,A,0,1,1,-1,,h,v\n",
                               "r");
  ASSERT_TRUE(runs.ok());
  auto a = analyze_study(std::move(*runs));
  ASSERT_TRUE(a.ok());
  const RankAnalysis& t = ranking(*a, "tracking-log");
  EXPECT_EQ(t.k, 1);
  EXPECT_EQ(t.b, 1);
  EXPECT_FALSE(t.defined);
  EXPECT_TRUE(std::isnan(t.statistic));
  EXPECT_TRUE(std::isnan(t.critical_difference));
  const RankAnalysis& s = ranking(*a, "simulation");
  EXPECT_EQ(s.b, 2);
  // Rscript -e 'friedman.test(matrix(c(-1,-2,-1,-2), ncol=2, byrow=TRUE))' → chi-squared = 2, p-value = 0.15729920705028447
  EXPECT_NEAR(s.statistic, 2, 1e-12);
  EXPECT_NEAR(s.p_value, 0.15729920705028447, 1e-14);
  EXPECT_TRUE(a->dropped.empty());
  // the CSV writes what is undefined as NA
  EXPECT_NE(friedman_csv(*a).find("tracking-log,1,1,NA,0,NA,NA,NA\n"), std::string::npos);
}

TEST(StudyAnalysis, Tables) {
  const StudyAnalysis a = analysed(true);
  std::istringstream ranks(ranks_csv(a));
  std::string line;
  std::getline(ranks, line);
  EXPECT_EQ(line, "environment,method,rank_sum,expected_rank,cd,ci_low,ci_high");
  std::getline(ranks, line);
  EXPECT_EQ(line.rfind("pseudo-reality,Chocolate,11,1.375,6.9024630221", 0), 0u) << line;
  const std::string f = friedman_csv(a);
  EXPECT_EQ(f.substr(0, f.find('\n')), "environment,k,b,statistic,df,p_value,cd_expected_rank,t_quantile");
  EXPECT_NE(f.find("\nsimulation,3,8,7,2,0.03019738342"), std::string::npos) << f;
  const std::string fw = friedman_csv(a, true);
  EXPECT_NE(fw.find("\npseudo-reality,3,2,5.8197674418"), std::string::npos) << fw;
  const std::string s = summary_csv(a);
  EXPECT_EQ(s.substr(0, s.find('\n')), "environment,task,method,n,median,mean,lower_hinge,upper_hinge,failures");
  EXPECT_NE(s.find("\npseudo-reality,spc,Vanilla,2,0.35,0.35,0.2,0.5,2\n"), std::string::npos) << s;
  const std::string r = ranked_runs_csv(a);
  EXPECT_EQ(r.substr(0, r.find('\n')), std::string(kRunsHeader) + ",rank,rank_within_task");
  EXPECT_NE(r.find("\n19,spc,pseudo-reality,Vanilla,1,2001,0.8,inf,major_failure,00000000000000b2,1.0.0,2.5,"),
            std::string::npos);
  EXPECT_NE(r.find("\n14,sca,pseudo-reality,Vanilla,4,1004,2,-2,,00000000000000b1,1.0.0,,\n"), std::string::npos);
  EXPECT_EQ(format_table_number(INFINITY), "inf");
  EXPECT_EQ(format_table_number(NAN), "NA");
}

TEST(StudyAnalysis, StudyInfo) {
  EXPECT_FALSE(read_study_info("/nonexistent/study.json")->found);
  const std::string path = ::testing::TempDir() + "study_analysis_info.json";
  {
    std::ofstream(path) << R"({"format":"automode-studio-study/1","name":"s","seed":2015,
      "tasks":["sca",{"id":"lcn","text":"…"}],"methods":[{"name":"Chocolate"},{"name":"C-Human"}]})";
  }
  auto info = read_study_info(path);
  ASSERT_TRUE(info.ok());
  EXPECT_TRUE(info->found);
  EXPECT_EQ(info->name, "s");
  EXPECT_EQ(info->seed, "2015");
  EXPECT_EQ(info->tasks, (std::vector<std::string>{"sca", "lcn"}));
  EXPECT_EQ(info->methods, (std::vector<std::string>{"Chocolate", "C-Human"}));
  // the runner's study.json: the study file under "study", task files known by their stem
  {
    std::ofstream(path) << R"({"format":"automode-studio-study-run/1","version":"9.9","study":{"name":"b","seed":7,
      "tasks":["SCA","tasks/my-task.json"],"methods":[{"name":"Vanilla"}]},"tasks":{"sca":{}}})";
  }
  info = read_study_info(path);
  ASSERT_TRUE(info.ok()) << info.error().message;
  EXPECT_EQ(info->name, "b");
  EXPECT_EQ(info->seed, "7");
  EXPECT_EQ(info->version, "9.9");
  EXPECT_EQ(info->tasks, (std::vector<std::string>{"sca", "my-task"}));
  EXPECT_EQ(info->methods, (std::vector<std::string>{"Vanilla"}));
  { std::ofstream(path) << R"({"format":"automode-studio-study-run/1"})"; }
  EXPECT_EQ(read_study_info(path).error().message, path + ": a study run without its \"study\"");
  { std::ofstream(path) << R"({"format":3,"name":"n"})"; }
  EXPECT_EQ(read_study_info(path)->name, "n");
  { std::ofstream(path) << "[1, 2"; }
  EXPECT_EQ(read_study_info(path).error().message, path + ": not a JSON object");
}

}  // namespace
}  // namespace automode
