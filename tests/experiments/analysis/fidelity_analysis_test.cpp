#include "experiments/analysis/fidelity_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

namespace automode {
namespace {

FidelityPairInput pair(const std::string& task, const std::string& id, std::vector<double> ref, std::vector<double> here) {
  return {task, id, "--nstates 1 --s0 0 --rwm0 5", std::move(ref), std::move(here)};
}

TEST(FidelityAnalysis, EqualSamplesAgreeFully) {
  const auto a = analyze_fidelity({pair("AAC", "A", {1, 5, 3}, {3, 1, 5}), pair("AAC", "B", {10, 20, 30}, {30, 10, 20})}, 0.15);
  ASSERT_EQ(a.pairs.size(), 2u);
  EXPECT_EQ(a.pairs[0].here_median, 3);
  EXPECT_EQ(a.pairs[0].reference_median, 3);
  EXPECT_EQ(a.pairs[0].relative_difference, 0);
  EXPECT_EQ(a.pairs[0].p_value, 1);  // W = nx·ny/2: z = 0 with the continuity correction
  EXPECT_TRUE(a.pairs[0].within);
  ASSERT_EQ(a.tasks.size(), 1u);
  EXPECT_EQ(a.tasks[0].pairs, 2);
  EXPECT_DOUBLE_EQ(a.tasks[0].spearman, 1.0);
  EXPECT_EQ(a.tasks[0].share_higher, 0);
  EXPECT_EQ(a.tasks[0].share_lower, 0);
  EXPECT_EQ(a.tasks[0].share_within, 1);
}

TEST(FidelityAnalysis, RelativeDifferenceOfTheMediansAndTheShares) {
  // medians here 8, 30, 0 and there 10, 20, 0 (the even count averages the middle two)
  const auto a = analyze_fidelity({pair("SCA", "A", {9, 10, 11}, {7, 8, 9}),
                                   pair("SCA", "B", {10, 20, 30}, {25, 30, 35}),
                                   pair("LCN", "C", {0, 0, 0, 0}, {0, 0, 1, 0}),
                                   pair("SCA", "D", {0, 0, 1}, {1, 1, 1})},
                                  0.25);
  EXPECT_DOUBLE_EQ(a.pairs[0].relative_difference, -0.2);
  EXPECT_TRUE(a.pairs[0].within);
  EXPECT_DOUBLE_EQ(a.pairs[1].relative_difference, 0.5);
  EXPECT_FALSE(a.pairs[1].within);
  EXPECT_TRUE(std::isnan(a.pairs[2].relative_difference));
  EXPECT_TRUE(a.pairs[2].within);  // both medians 0
  EXPECT_TRUE(std::isnan(a.pairs[3].relative_difference));
  EXPECT_FALSE(a.pairs[3].within);
  ASSERT_EQ(a.tasks.size(), 2u);
  EXPECT_EQ(a.tasks[0].task, "SCA");
  EXPECT_EQ(a.tasks[0].pairs, 3);
  EXPECT_DOUBLE_EQ(a.tasks[0].share_higher, 2.0 / 3);
  EXPECT_DOUBLE_EQ(a.tasks[0].share_lower, 1.0 / 3);
  EXPECT_DOUBLE_EQ(a.tasks[0].share_within, 1.0 / 3);
  EXPECT_DOUBLE_EQ(a.tasks[0].spearman, 1.0);  // medians (8, 30, 1) against (10, 20, 0)
  EXPECT_TRUE(std::isnan(a.tasks[1].spearman));  // one pair
}

TEST(FidelityAnalysis, ShiftedSamplesAreSignificant) {
  std::vector<double> ref, here;
  for (int i = 0; i < 30; ++i) ref.push_back(i), here.push_back(i + 100);
  const auto a = analyze_fidelity({pair("AAC", "A", ref, here)}, 0.15);
  EXPECT_LT(a.pairs[0].p_value, 1e-6);
}

}  // namespace
}  // namespace automode
