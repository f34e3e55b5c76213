#include "core/statistics/signed_rank_tracker.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace automode {
namespace {

uint64_t bits(double x) { return std::bit_cast<uint64_t>(x); }

// after every added difference the tracker must give what the test from all of them gives, to the bit
void expect_matches_from_scratch(const std::vector<double>& differences) {
  SignedRankTracker tracker;
  std::vector<double> prefix;
  for (double d : differences) {
    tracker.add(d);
    prefix.push_back(d);
    const WilcoxonResult expected = wilcoxon_signed_rank(prefix);
    const WilcoxonResult got = tracker.result();
    ASSERT_EQ(got.n, expected.n) << "after " << prefix.size();
    ASSERT_EQ(tracker.non_zero(), expected.n);
    ASSERT_EQ(got.exact, expected.exact) << "after " << prefix.size();
    ASSERT_EQ(bits(got.statistic), bits(expected.statistic)) << "after " << prefix.size();
    ASSERT_EQ(bits(got.p_value), bits(expected.p_value)) << "after " << prefix.size() << ": " << got.p_value
                                                         << " vs " << expected.p_value;
  }
}

// differences from `draw`, fed by a fixed-seed engine (raw outputs only: portable)
std::vector<double> differences(int n, uint64_t seed, const std::function<double(std::mt19937_64&)>& draw) {
  std::mt19937_64 rng(seed);
  std::vector<double> d;
  for (int i = 0; i < n; ++i) d.push_back(draw(rng));
  return d;
}

TEST(SignedRankTracker, EmptyAndAllZeroAsFromScratch) {
  SignedRankTracker tracker;
  EXPECT_EQ(tracker.result().n, 0);
  EXPECT_EQ(tracker.result().p_value, 1.0);
  expect_matches_from_scratch({0, 0, -0.0, 0});
}

TEST(SignedRankTracker, DepressionExampleGivesRsExactResult) {
  // R: wilcox.test(x, y, paired = TRUE) → V = 40, p-value = 0.0390625 (exact)
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  SignedRankTracker tracker;
  for (size_t i = 0; i < x.size(); ++i) tracker.add(x[i] - y[i]);
  const WilcoxonResult w = tracker.result();
  EXPECT_TRUE(w.exact);
  EXPECT_EQ(w.statistic, 40);
  EXPECT_NEAR(w.p_value, 0.0390625, 1e-15);
}

TEST(SignedRankTracker, ContinuousDifferencesExactThenNormal) {
  // no ties or zeros: the exact distribution up to 49, the normal approximation from 50 on
  expect_matches_from_scratch(differences(400, 11, [](std::mt19937_64& r) {
    return static_cast<double>(r() >> 11) * 0x1p-53 - 0.45;  // a slight drift
  }));
}

TEST(SignedRankTracker, ManyTiesAndZerosOverManySteps) {
  // costs on a coarse grid, as integer scores give: |δ| ties everywhere, one difference in 7 is 0
  expect_matches_from_scratch(differences(2000, 12, [](std::mt19937_64& r) {
    const uint64_t u = r();
    if (u % 7 == 0) return 0.0;
    return static_cast<double>(static_cast<int>((u >> 8) % 41) - 19) * 0.25;
  }));
}

TEST(SignedRankTracker, TiesWithoutZerosAndASingleValue) {
  expect_matches_from_scratch(differences(300, 13, [](std::mt19937_64& r) { return r() % 2 ? 1.5 : -1.5; }));
  expect_matches_from_scratch(std::vector<double>(120, -2.0));
}

TEST(SignedRankTracker, SortedInputsStayExact) {
  // ascending and descending magnitudes: the worst order for an unbalanced tree
  std::vector<double> up, down;
  for (int i = 1; i <= 1500; ++i) {
    up.push_back(i % 3 ? i * 0.5 : -i * 0.5);
    down.push_back(i % 4 ? (1600 - i) * 1.0 : -(1600 - i) * 1.0);
  }
  expect_matches_from_scratch(up);
  expect_matches_from_scratch(down);
}

}  // namespace
}  // namespace automode
