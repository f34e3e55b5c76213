#include "core/statistics/two_candidate_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace automode {
namespace {

using V = std::vector<double>;

TEST(TwoCandidate, FirstNeverWorseDropsSecondWithoutTest) {
  double p = 0;
  EXPECT_EQ(two_candidate_test(V{1, 2, 3, 4, 5}, V{1, 3, 3, 9, 5}, 0.05, &p), PairVerdict::DropSecond);
  EXPECT_TRUE(std::isnan(p));
}

TEST(TwoCandidate, SecondNeverWorseDropsFirstWithoutTest) {
  double p = 0;
  EXPECT_EQ(two_candidate_test(V{2, 2, 5, 7, 1}, V{2, 1, 5, 7, 0.5}, 0.05, &p), PairVerdict::DropFirst);
  EXPECT_TRUE(std::isnan(p));
}

TEST(TwoCandidate, AllTiedDropsSecond) {
  EXPECT_EQ(two_candidate_test(V{4, 4, 4, 4, 4}, V{4, 4, 4, 4, 4}), PairVerdict::DropSecond);
}

TEST(TwoCandidate, ExactTestPositiveEstimateDropsFirst) {
  // R: x <- c(1.83,0.50,1.62,2.48,1.68,1.88,1.55,3.06,1.30); y <- c(0.878,0.647,0.598,2.05,1.06,1.29,1.06,3.14,1.29)
  // R: wilcox.test(x, y, paired = TRUE, conf.int = TRUE)
  //  → V = 40, p-value = 0.0390625 (exact), estimate 0.46 > 0: the first costs more
  double p = 0;
  EXPECT_EQ(two_candidate_test(V{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30},
                               V{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29}, 0.05, &p),
            PairVerdict::DropFirst);
  EXPECT_NEAR(p, 0.0390625, 1e-15);
}

TEST(TwoCandidate, ExactTestNegativeEstimateDropsSecond) {
  // R: wilcox.test(x, y, paired = TRUE, conf.int = TRUE) → V = 7, p-value = 0.00927734375, estimate -0.5
  double p = 0;
  EXPECT_EQ(two_candidate_test(V{3.1, 4.2, 2.8, 5.0, 4.4, 3.9, 4.1, 2.7, 3.3, 4.8, 3.6, 4.0},
                               V{3.5, 4.0, 3.4, 5.9, 4.1, 4.6, 4.9, 3.3, 3.2, 5.6, 4.5, 4.3}, 0.05, &p),
            PairVerdict::DropSecond);
  EXPECT_NEAR(p, 0.00927734375, 1e-15);
}

TEST(TwoCandidate, HodgesLehmannSignDecidesNotTheRankSum) {
  // R: d <- c(2.5, 3.1, -0.4, 1.7, 4.2, 0.9, 2.2, 3.8, 1.1, -0.7)
  // R: wilcox.test(d, rep(0, 10), paired = TRUE, conf.int = TRUE) → V = 52, p-value = 0.009765625, estimate 1.8
  const V d = {2.5, 3.1, -0.4, 1.7, 4.2, 0.9, 2.2, 3.8, 1.1, -0.7};
  V zero(d.size(), 0.0), minus_d(d.size());
  for (size_t i = 0; i < d.size(); ++i) minus_d[i] = -d[i];
  double p = 0;
  EXPECT_EQ(two_candidate_test(d, zero, 0.05, &p), PairVerdict::DropFirst);
  EXPECT_NEAR(p, 0.009765625, 1e-15);
  // the same pair in the other order: the same p, the other one dropped
  EXPECT_EQ(two_candidate_test(zero, d, 0.05, &p), PairVerdict::DropSecond);
  EXPECT_NEAR(p, 0.009765625, 1e-15);
  EXPECT_EQ(two_candidate_test(minus_d, zero), PairVerdict::DropSecond);
}

TEST(TwoCandidate, NotSignificantKeepsBoth) {
  // R: wilcox.test(c(0.5,-1.2,2.3,-0.8,1.9,-3.1,0.15,-0.6), rep(0, 8), paired = TRUE) → p-value = 0.84375
  double p = 0;
  EXPECT_EQ(two_candidate_test(V{0.5, -1.2, 2.3, -0.8, 1.9, -3.1, 0.15, -0.6}, V(8, 0.0), 0.05, &p),
            PairVerdict::KeepBoth);
  EXPECT_NEAR(p, 0.84375, 1e-15);
  // the same data pass at a looser level
  EXPECT_EQ(two_candidate_test(V{0.5, -1.2, 2.3, -0.8, 1.9, -3.1, 0.15, -0.6}, V(8, 0.0), 0.9), PairVerdict::DropSecond);
}

TEST(TwoCandidate, ApproximateTestWithZerosAndTies) {
  // R: wilcox.test(c(1,2,3,4,5,6,7,8,9), c(1,3,5,4.5,7,6.2,10,9.9,8), paired = TRUE, conf.int = TRUE)
  //  → V = 3.5, p-value = 0.0493893889120415 (with continuity correction); walsh median -1.225
  double p = 0;
  EXPECT_EQ(two_candidate_test(V{1, 2, 3, 4, 5, 6, 7, 8, 9}, V{1, 3, 5, 4.5, 7, 6.2, 10, 9.9, 8}, 0.05, &p),
            PairVerdict::DropSecond);
  EXPECT_NEAR(p, 0.0493893889120415, 1e-14);
}

}  // namespace
}  // namespace automode
