#include "core/statistics/wilcoxon.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace automode {
namespace {

std::vector<double> minus(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> d(x.size());
  for (size_t i = 0; i < x.size(); ++i) d[i] = x[i] - y[i];
  return d;
}

// R's wilcox.test help page (Hollander & Wolfe, depression scale)
const std::vector<double> depression_x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> depression_y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

TEST(Wilcoxon, SignedRankCdfMatchesPsignrank) {
  // R: psignrank(c(0, 5, 10, 27), 10) → 0.0009765625 0.0097656250 0.0419921875 0.5
  EXPECT_DOUBLE_EQ(signed_rank_cdf(0, 10), 0.0009765625);
  EXPECT_DOUBLE_EQ(signed_rank_cdf(5, 10), 0.0097656250);
  EXPECT_DOUBLE_EQ(signed_rank_cdf(10, 10), 0.0419921875);
  EXPECT_DOUBLE_EQ(signed_rank_cdf(27, 10), 0.5);
  // R: psignrank(c(100, 210), 20) → 0.434743881225586 1
  EXPECT_NEAR(signed_rank_cdf(100, 20), 0.434743881225586, 1e-15);
  EXPECT_EQ(signed_rank_cdf(210, 20), 1.0);
  // R: psignrank(300, 49) → 0.000751764235129571; psignrank(612, 49) → 0.5
  EXPECT_NEAR(signed_rank_cdf(300, 49), 0.000751764235129571, 1e-17);
  EXPECT_DOUBLE_EQ(signed_rank_cdf(612, 49), 0.5);
  EXPECT_EQ(signed_rank_cdf(-1, 10), 0.0);
}

TEST(Wilcoxon, ExactDepressionExample) {
  // R: wilcox.test(x, y, paired = TRUE) → V = 40, p-value = 0.0390625 (exact)
  const WilcoxonResult w = wilcoxon_signed_rank(minus(depression_x, depression_y));
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.n, 9);
  EXPECT_EQ(w.statistic, 40);
  EXPECT_NEAR(w.p_value, 0.0390625, 1e-15);
}

TEST(Wilcoxon, ExactTwelvePairs) {
  const std::vector<double> x = {3.1, 4.2, 2.8, 5.0, 4.4, 3.9, 4.1, 2.7, 3.3, 4.8, 3.6, 4.0};
  const std::vector<double> y = {3.5, 4.0, 3.4, 5.9, 4.1, 4.6, 4.9, 3.3, 3.2, 5.6, 4.5, 4.3};
  // R: wilcox.test(x, y, paired = TRUE) → V = 7, p-value = 0.00927734375 (exact)
  const WilcoxonResult w = wilcoxon_signed_rank(minus(x, y));
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.statistic, 7);
  EXPECT_NEAR(w.p_value, 0.00927734375, 1e-15);
}

TEST(Wilcoxon, ExactNotSignificant) {
  // R: wilcox.test(c(0.5,-1.2,2.3,-0.8,1.9,-3.1,0.15,-0.6), rep(0, 8), paired = TRUE) → V = 16, p-value = 0.84375
  const std::vector<double> d = {0.5, -1.2, 2.3, -0.8, 1.9, -3.1, 0.15, -0.6};
  const WilcoxonResult w = wilcoxon_signed_rank(d);
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.statistic, 16);
  EXPECT_NEAR(w.p_value, 0.84375, 1e-15);
}

TEST(Wilcoxon, TiesUseNormalApproximation) {
  // R: wilcox.test(c(1,2,3,4,5), c(2,1,4,3,7), paired = TRUE) → V = 5, p-value = 0.571607644953332
  //    (with continuity correction)
  const WilcoxonResult w = wilcoxon_signed_rank(minus({1, 2, 3, 4, 5}, {2, 1, 4, 3, 7}));
  EXPECT_FALSE(w.exact);
  EXPECT_EQ(w.statistic, 5);
  EXPECT_NEAR(w.p_value, 0.571607644953332, 1e-14);
}

TEST(Wilcoxon, ZerosAreDroppedAndForceNormalApproximation) {
  // R: wilcox.test(c(1,2,3,4,5,6,7,8), c(1,3,5,4.5,7,6.2,10,9.9), paired = TRUE)
  //  → V = 0, p-value = 0.0222541248230991 (with continuity correction)
  const WilcoxonResult w = wilcoxon_signed_rank(minus({1, 2, 3, 4, 5, 6, 7, 8}, {1, 3, 5, 4.5, 7, 6.2, 10, 9.9}));
  EXPECT_FALSE(w.exact);
  EXPECT_EQ(w.n, 7);
  EXPECT_EQ(w.statistic, 0);
  EXPECT_NEAR(w.p_value, 0.0222541248230991, 1e-14);
}

// R: i <- 1:55; d <- i * ifelse(i %% 4 == 0, -1, 1) + 0.001 * i^1.5
std::vector<double> fifty_five() {
  std::vector<double> d;
  for (int i = 1; i <= 55; ++i) d.push_back(i * (i % 4 == 0 ? -1.0 : 1.0) + 0.001 * std::pow(i, 1.5));
  return d;
}

TEST(Wilcoxon, FiftyOrMoreUseNormalApproximation) {
  // R: wilcox.test(d, rep(0, 55), paired = TRUE) → V = 1176, p-value = 0.000680042645161887
  const WilcoxonResult w = wilcoxon_signed_rank(fifty_five());
  EXPECT_FALSE(w.exact);
  EXPECT_EQ(w.statistic, 1176);
  EXPECT_NEAR(w.p_value, 0.000680042645161887, 1e-16);
  EXPECT_NEAR(wilcoxon_signed_rank_p(fifty_five()), 0.000680042645161887, 1e-16);
}

TEST(Wilcoxon, AllZeroIsNotSignificant) {
  // R gives NaN here ("cannot compute exact p-value with zeroes"); the race never asks
  const WilcoxonResult w = wilcoxon_signed_rank(std::vector<double>{0, 0, 0});
  EXPECT_EQ(w.n, 0);
  EXPECT_EQ(w.p_value, 1.0);
}

// R: walsh <- function(d) { d <- d[d != 0]; s <- outer(d, d, "+"); median(s[!lower.tri(s)] / 2) }
TEST(Wilcoxon, HodgesLehmannMatchesR) {
  // R: wilcox.test(x, y, paired = TRUE, conf.int = TRUE)$estimate → 0.46 (= walsh(x - y))
  EXPECT_NEAR(hodges_lehmann(minus(depression_x, depression_y)), 0.46, 1e-15);
  // R: walsh(c(0.5,-1.2,2.3,-0.8,1.9,-3.1,0.15,-0.6)) → -0.1875
  EXPECT_NEAR(hodges_lehmann(std::vector<double>{0.5, -1.2, 2.3, -0.8, 1.9, -3.1, 0.15, -0.6}), -0.1875, 1e-15);
  // R: walsh(c(1,2,3,4,5,6,7,8) - c(1,3,5,4.5,7,6.2,10,9.9)) → -1.5 (zero dropped)
  EXPECT_NEAR(hodges_lehmann(minus({1, 2, 3, 4, 5, 6, 7, 8}, {1, 3, 5, 4.5, 7, 6.2, 10, 9.9})), -1.5, 1e-15);
  // R: walsh(d) for the 55 differences above → 17.1082045748621
  EXPECT_NEAR(hodges_lehmann(fifty_five()), 17.1082045748621, 1e-12);
  EXPECT_EQ(hodges_lehmann(std::vector<double>{0, 0}), 0.0);
  EXPECT_EQ(hodges_lehmann(std::vector<double>{-2.5}), -2.5);
}

// the median of all Walsh averages, formed and sorted
double brute_force_hodges_lehmann(std::vector<double> d) {
  std::erase(d, 0.0);
  std::vector<double> walsh;
  for (size_t a = 0; a < d.size(); ++a)
    for (size_t b = a; b < d.size(); ++b) walsh.push_back((d[a] + d[b]) / 2);
  std::sort(walsh.begin(), walsh.end());
  const size_t m = walsh.size();
  return m % 2 ? walsh[m / 2] : (walsh[m / 2 - 1] + walsh[m / 2]) / 2;
}

TEST(Wilcoxon, HodgesLehmannSelectionAgreesWithSorting) {
  uint64_t state = 12345;
  auto next = [&state] {  // small LCG: deterministic test data with many ties and zeros
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(static_cast<int64_t>(state >> 33) % 41 - 17) / 4;
  };
  for (int n : {1, 2, 3, 7, 30, 101, 300, 1200}) {
    std::vector<double> d(static_cast<size_t>(n));
    for (double& v : d) v = next();
    EXPECT_EQ(hodges_lehmann(d), brute_force_hodges_lehmann(d)) << "n = " << n;
  }
  // distinct values as well
  std::vector<double> d;
  for (int i = 0; i < 2000; ++i) d.push_back(std::sin(i * 1.7) * 10 + 0.3);
  EXPECT_EQ(hodges_lehmann(d), brute_force_hodges_lehmann(d));
}

}  // namespace
}  // namespace automode
