#include "core/statistics/friedman.h"

#include "core/statistics/distributions.h"
#include "core/statistics/ranks.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace automode {
namespace {

using Rows = std::vector<std::vector<double>>;

// rows given as one flat row-major list, as R's matrix(c(...), nrow = n, byrow = TRUE)
Rows by_row(const std::vector<double>& flat, size_t k) {
  Rows rows;
  for (size_t i = 0; i < flat.size(); i += k) rows.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(i),
                                                                flat.begin() + static_cast<std::ptrdiff_t>(i + k));
  return rows;
}

// design-methods.md §2.5
const Rows worked_example = {{10, 12, 15, 11}, {9, 14, 13, 12}, {11, 13, 16, 10}, {8, 12, 14, 12}, {10, 15, 15, 13}};

TEST(Friedman, WorkedExample) {
  const FriedmanResult f = friedman_test(worked_example);
  ASSERT_TRUE(f.defined);
  // R: m <- matrix(c(10,12,15,11, 9,14,13,12, 11,13,16,10, 8,12,14,12, 10,15,15,13), nrow=5, byrow=TRUE)
  // R: r <- t(apply(m, 1, rank)); colSums(r) → 6 16 18.5 9.5; sum(r^2) → 149
  EXPECT_EQ(f.rank_sums, (std::vector<double>{6, 16, 18.5, 9.5}));
  EXPECT_EQ(f.sum_sq_ranks, 149);
  EXPECT_EQ(f.best, 0);
  // R: friedman.test(m) → Friedman chi-squared = 12.4375, df = 3, p-value = 0.00602531061427116
  EXPECT_DOUBLE_EQ(f.statistic, 12.4375);
  EXPECT_NEAR(f.p_value, 0.00602531061427116, 1e-14);
}

TEST(Friedman, AllTiedRowsAreUndefined) {
  // R: friedman.test(matrix(1, 5, 4)) → statistic NaN, p-value NaN
  const Rows rows(5, std::vector<double>(4, 1.0));
  const FriedmanResult f = friedman_test(rows);
  EXPECT_FALSE(f.defined);
  EXPECT_TRUE(std::isnan(f.statistic));
  EXPECT_EQ(f.p_value, 1.0);
  EXPECT_EQ(f.best, 0);
  EXPECT_EQ(friedman_survivors(rows), std::vector<bool>(4, true));
}

TEST(Friedman, SomeRowsAllTied) {
  // R: friedman.test(matrix(c(1,1,1, 2,2,2, 3,1,2, 5,5,5, 1,2,3), nrow=5, byrow=TRUE))
  //  → Friedman chi-squared = 1, p-value = 0.606530659712633
  const FriedmanResult f = friedman_test(by_row({1, 1, 1, 2, 2, 2, 3, 1, 2, 5, 5, 5, 1, 2, 3}, 3));
  ASSERT_TRUE(f.defined);
  EXPECT_DOUBLE_EQ(f.statistic, 1.0);
  EXPECT_NEAR(f.p_value, 0.606530659712633, 1e-14);
}

TEST(Friedman, RandomTenCandidatesWithTies) {
  // R: set.seed(1); m <- matrix(round(runif(60)*5), 6, 10); dput(as.vector(t(m)))
  const Rows rows = by_row({1, 5, 3, 2, 1, 2, 4, 4, 4, 0, 2, 3, 2, 4, 2, 3, 1, 3, 3, 0, 3, 3, 4, 5, 0, 2, 4, 3, 2, 2,
                            5, 0, 2, 1, 2, 1, 2, 4, 4, 3, 1, 1, 4, 3, 4, 4, 4, 0, 2, 3, 4, 1, 5, 1, 2, 3, 3, 2, 1, 2},
                           10);
  const FriedmanResult f = friedman_test(rows);
  ASSERT_TRUE(f.defined);
  // R: colSums(t(apply(m, 1, rank))) → 34 29 42 34.5 26 33.5 39.5 36 33 22.5; sum(r^2) → 2282
  EXPECT_EQ(f.rank_sums, (std::vector<double>{34, 29, 42, 34.5, 26, 33.5, 39.5, 36, 33, 22.5}));
  EXPECT_EQ(f.sum_sq_ranks, 2282);
  EXPECT_EQ(f.best, 9);
  // R: friedman.test(m) → 5.99357601713062, p-value = 0.740561060528207
  EXPECT_NEAR(f.statistic, 5.99357601713062, 1e-12);
  EXPECT_NEAR(f.p_value, 0.740561060528207, 1e-13);
  // not significant: the race keeps everyone
  EXPECT_EQ(friedman_survivors(rows), std::vector<bool>(10, true));
  // R: qt(0.975, 45) * sqrt(2 * (6 * 2282 - sum(R^2)) / 45) → 21.1922644593659
  EXPECT_NEAR(conover_keep(f, 6).critical_difference, 21.1922644593659, 1e-11);
}

TEST(Friedman, BestIsFirstOnTiedRankSums) {
  const FriedmanResult f = friedman_test(Rows{{2, 1, 1, 3}, {1, 2, 2, 3}});
  EXPECT_EQ(f.rank_sums, (std::vector<double>{4, 4, 4, 8}));
  EXPECT_EQ(f.best, 0);
}

TEST(Conover, WorkedExample) {
  const FriedmanResult f = friedman_test(worked_example);
  const ConoverResult c = conover_keep(f, 5);
  // R: qt(0.975, 12) → 2.17881282966723
  EXPECT_NEAR(student_t_quantile(0.975, 12), 2.17881282966723, 1e-12);
  // R: qt(0.975, 12) * sqrt(2 * (5 * 149 - sum(c(6, 16, 18.5, 9.5)^2)) / 12) → 4.02736720467627
  EXPECT_NEAR(c.critical_difference, 4.02736720467627, 1e-12);
  // c1 best; c4 survives (9.5 − 6 = 3.5 ≤ CD), c2 and c3 are eliminated
  EXPECT_EQ(c.keep, (std::vector<bool>{true, false, false, true}));
  EXPECT_EQ(friedman_survivors(worked_example), (std::vector<bool>{true, false, false, true}));
}

TEST(Conover, TenRowsFourCandidates) {
  // R: set.seed(7); m <- matrix(round(rnorm(40, mean=rep(c(0,0.3,0.6,2),10)),1), 10, 4, byrow=TRUE)
  const Rows rows = by_row({2.3, -0.9, -0.1, 1.6, -1,  -0.6, 1.3, 1.9, 0.2, 2.5, 1,   4.7, 2.3, 0.6,
                            2.5, 2.5, -0.9, 0,    0.6,  3,   0.8, 1,   1.9, 0.6, 1.3, 0.5, 1.4, 2.6,
                            -1,  0,   -0.3, 2.7,  0.1,  0.2, 0.2, 1.4, 1,   -0.8, 0.5, 2.3},
                           4);
  const FriedmanResult f = friedman_test(rows);
  // R: friedman.test(m) → 11.8469387755102, p-value = 0.00792630520694356
  EXPECT_NEAR(f.statistic, 11.8469387755102, 1e-12);
  EXPECT_NEAR(f.p_value, 0.00792630520694356, 1e-14);
  // R: colSums(r) → 18 19.5 27 35.5; sum(r^2) → 299
  EXPECT_EQ(f.rank_sums, (std::vector<double>{18, 19.5, 27, 35.5}));
  EXPECT_EQ(f.sum_sq_ranks, 299);
  // R: qt(0.975, 27) * sqrt(2 * (10 * 299 - sum(R^2)) / 27) → 9.61583382054545; R - min(R) <= cd → T T T F
  const ConoverResult c = conover_keep(f, 10);
  EXPECT_NEAR(c.critical_difference, 9.61583382054545, 1e-12);
  EXPECT_EQ(c.keep, (std::vector<bool>{true, true, true, false}));
  EXPECT_EQ(friedman_survivors(rows), c.keep);
}

TEST(Conover, SameOrderInEveryRowLeavesOnlyTheBest) {
  // every row ranks 3 < 1 < 2: nA − ΣR² = 0, so CD = 0
  const Rows rows(5, std::vector<double>{2, 3, 1});
  const FriedmanResult f = friedman_test(rows);
  // R: friedman.test(matrix(rep(c(1,2,3),5), nrow=5, byrow=TRUE)) → 10, p-value = 0.00673794699908547
  EXPECT_DOUBLE_EQ(f.statistic, 10.0);
  EXPECT_NEAR(f.p_value, 0.00673794699908547, 1e-14);
  EXPECT_EQ(f.best, 2);
  const ConoverResult c = conover_keep(f, 5);
  EXPECT_EQ(c.critical_difference, 0.0);
  EXPECT_EQ(c.keep, (std::vector<bool>{false, false, true}));
}

TEST(Conover, OneRowKeepsEveryone) {
  const FriedmanResult f = friedman_test(Rows{{1, 2, 3}});
  EXPECT_EQ(conover_keep(f, 1).keep, std::vector<bool>(3, true));
}

}  // namespace
}  // namespace automode

namespace automode {
namespace {

TEST(FriedmanAccumulator, EveryPrefixAsFromScratchToTheBit) {
  for (size_t k : {2u, 3u, 5u, 12u}) {
    std::mt19937_64 rng(k);
    Rows rows;
    FriedmanAccumulator accumulator(k);
    double sum_sq = 0, ties = 0;
    std::vector<double> sums(k, 0.0);
    for (int t = 1; t <= 300; ++t) {
      std::vector<double> row(k);
      for (double& c : row) c = static_cast<double>(rng() % 6);  // many ties, some all-tied rows at k = 2
      rows.push_back(row);
      accumulator.add_row(row);
      // the definition (design-methods.md §2.1–2.2), summed row by row
      const std::vector<double> ranks = rank_row(row);
      for (size_t j = 0; j < k; ++j) {
        sums[j] += ranks[j];
        sum_sq += ranks[j] * ranks[j];
      }
      ties += tie_group_sum(row);
      const FriedmanResult expected = friedman_test(rows);
      const FriedmanResult got = accumulator.result();
      ASSERT_EQ(accumulator.rows(), rows.size());
      ASSERT_EQ(got.rank_sums, sums);
      ASSERT_EQ(got.rank_sums, expected.rank_sums);
      ASSERT_EQ(std::bit_cast<uint64_t>(got.sum_sq_ranks), std::bit_cast<uint64_t>(sum_sq));
      ASSERT_EQ(got.defined, expected.defined);
      ASSERT_EQ(got.best, expected.best);
      ASSERT_EQ(std::isnan(got.statistic), std::isnan(expected.statistic));
      if (!std::isnan(expected.statistic)) {
        ASSERT_EQ(std::bit_cast<uint64_t>(got.statistic), std::bit_cast<uint64_t>(expected.statistic)) << k << " " << t;
      }
      ASSERT_EQ(std::bit_cast<uint64_t>(got.p_value), std::bit_cast<uint64_t>(expected.p_value)) << k << " " << t;
      // T from its definition, with the tie term summed row by row
      const double n = static_cast<double>(t), kd = static_cast<double>(k);
      double spread = 0;
      for (double r : sums) spread += (r - n * (kd + 1) / 2) * (r - n * (kd + 1) / 2);
      const double denominator = n * kd * (kd + 1) - ties / (kd - 1);
      if (denominator > 0) {
        ASSERT_EQ(got.statistic, 12 * spread / denominator);
      }
    }
  }
}

TEST(FriedmanAccumulator, EmptyAsFromScratch) {
  const FriedmanResult none = FriedmanAccumulator(3).result();
  EXPECT_TRUE(none.rank_sums.empty());
  EXPECT_FALSE(none.defined);
  EXPECT_EQ(none.p_value, 1);
}

}  // namespace
}  // namespace automode
