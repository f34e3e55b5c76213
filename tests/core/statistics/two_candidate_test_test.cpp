#include "core/statistics/two_candidate_test.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>
#include <utility>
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

namespace automode {
namespace {

// costs of two candidates on a coarse grid (ties, equal rows), the second `drift` better on average
std::pair<V, V> pair_costs(int n, uint64_t seed, double drift) {
  std::mt19937_64 rng(seed);
  V a, b;
  for (int i = 0; i < n; ++i) {
    const double base = static_cast<double>(rng() % 50);
    const uint64_t u = rng();
    a.push_back(base);
    b.push_back(u % 5 == 0 ? base : base + static_cast<double>(static_cast<int>(u % 9) - 4) - drift * (u % 2));
  }
  return {a, b};
}

void expect_tracker_matches(const V& a, const V& b, double alpha) {
  TwoCandidateTracker tracker;
  for (size_t t = 0; t < a.size(); ++t) {
    tracker.add(a[t], b[t]);
    ASSERT_EQ(tracker.rows(), t + 1);
    const std::span<const double> first(a.data(), t + 1), second(b.data(), t + 1);
    double p_expected = 0, p_got = 0;
    const PairVerdict expected = two_candidate_test(first, second, alpha, &p_expected);
    ASSERT_EQ(tracker.verdict(alpha, &p_got), expected) << "after " << t + 1;
    ASSERT_EQ(std::isnan(p_got), std::isnan(p_expected)) << "after " << t + 1;
    if (!std::isnan(p_expected)) {
      ASSERT_EQ(std::bit_cast<uint64_t>(p_got), std::bit_cast<uint64_t>(p_expected));
    }
  }
}

TEST(TwoCandidateTracker, SameVerdictsAndPValuesAsFromScratchRowByRow) {
  for (uint64_t seed : {1, 2, 3}) {
    const auto [a, b] = pair_costs(800, seed, 0.0);
    expect_tracker_matches(a, b, 0.05);
    expect_tracker_matches(b, a, 0.05);
  }
  // a real difference: the test turns significant and the Hodges–Lehmann sign picks the loser
  const auto [a, b] = pair_costs(300, 4, 1.5);
  expect_tracker_matches(a, b, 0.05);
  expect_tracker_matches(b, a, 0.05);
  expect_tracker_matches(a, b, 0.9);
}

TEST(TwoCandidateTracker, DominanceAsFromScratch) {
  expect_tracker_matches(V{1, 2, 3, 4, 5, 6}, V{1, 3, 3, 9, 5, 0}, 0.05);  // dominance until the last row
  expect_tracker_matches(V{4, 4, 4}, V{4, 4, 4}, 0.05);                    // all tied: the second goes
}

}  // namespace
}  // namespace automode
