#include "core/statistics/mann_whitney.h"

#include <gtest/gtest.h>

#include <vector>

namespace automode {
namespace {

// Every expected value below was computed with R 4.2 (Debian 12):
//   t <- wilcox.test(x, y, exact = FALSE, correct = TRUE); t$statistic; sprintf("%.17g", t$p.value)

std::vector<double> modular(int count, int factor, int modulus, int offset) {
  // R: (1:count * factor) %% modulus + offset
  std::vector<double> v;
  for (int i = 1; i <= count; ++i) v.push_back((i * factor) % modulus + offset);
  return v;
}

TEST(MannWhitney, DepressionExampleWithOneTie) {
  // R's wilcox.test help page data, read as two independent samples (W > nx·ny/2: z > 0)
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const auto r = mann_whitney(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 58);
  EXPECT_GT(r.z, 0);
  EXPECT_NEAR(r.p_value, 0.13291945818531886, 1e-14);
}

TEST(MannWhitney, ScoresWithManyZeros) {
  // score-like samples of unequal size, half of them 0: the ties correction matters
  const std::vector<double> x = {0, 0, 0, 452, 819, 0, 5736, 311, 0, 0};
  const std::vector<double> y = {0, 22, 175, 0, 0, 2933, 0, 4039, 3553, 0, 0, 1119};
  const auto r = mann_whitney(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 54);
  EXPECT_NEAR(r.p_value, 0.69207163597887944, 1e-14);
}

TEST(MannWhitney, LargerSamplesWithTies) {
  const auto x = modular(60, 37, 101, 0);
  const auto y = modular(50, 53, 97, 10);
  const auto r = mann_whitney(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 1363.5);
  EXPECT_NEAR(r.p_value, 0.41423613175163221, 1e-14);
}

TEST(MannWhitney, SeparatedSamplesGiveAFarTailP) {
  std::vector<double> x, y;
  for (int i = 1; i <= 30; ++i) x.push_back(i);
  for (int i = 31; i <= 60; ++i) y.push_back(i);
  const auto r = mann_whitney(x, y);
  EXPECT_DOUBLE_EQ(r.statistic, 0);
  EXPECT_LT(r.z, 0);
  EXPECT_NEAR(r.p_value / 3.0198593591621506e-11, 1.0, 1e-10);
  // the test is symmetric: swapping the samples changes W to nx·ny − W and keeps p
  const auto swapped = mann_whitney(y, x);
  EXPECT_DOUBLE_EQ(swapped.statistic, 900);
  EXPECT_DOUBLE_EQ(swapped.p_value, r.p_value);
}

TEST(MannWhitney, SmallSamplesWithTiesAcrossSamples) {
  const auto r = mann_whitney(std::vector<double>{1, 2, 2, 3, 3, 3}, std::vector<double>{3, 4, 4, 5});
  EXPECT_DOUBLE_EQ(r.statistic, 1.5);
  EXPECT_NEAR(r.p_value, 0.026826219079541528, 1e-14);
  const auto one = mann_whitney(std::vector<double>{5}, std::vector<double>{1, 2, 3});
  EXPECT_DOUBLE_EQ(one.statistic, 3);
  EXPECT_NEAR(one.p_value, 0.37109336952269756, 1e-14);
}

TEST(MannWhitney, AllValuesEqualIsNoEvidence) {
  // R gives W = 6 and p = NaN (σ = 0); a constant score on both sides has not moved: p = 1
  const auto r = mann_whitney(std::vector<double>{2, 2, 2}, std::vector<double>{2, 2, 2, 2});
  EXPECT_DOUBLE_EQ(r.statistic, 6);
  EXPECT_EQ(r.p_value, 1.0);
  EXPECT_EQ(r.z, 0.0);
}

}  // namespace
}  // namespace automode
