#include "core/statistics/ranks.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace automode {
namespace {

TEST(Ranks, LowestIsOneTiesAveraged) {
  // R: rank(c(3,1,4,1,5,9,2,6,5,3,5)) → 4.5 1.5 6 1.5 8 11 3 10 8 4.5 8
  const std::vector<double> costs = {3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5};
  const std::vector<double> expected = {4.5, 1.5, 6, 1.5, 8, 11, 3, 10, 8, 4.5, 8};
  EXPECT_EQ(rank_row(costs), expected);
}

TEST(Ranks, WorkedExampleRows) {
  // design-methods.md §2.5, rows 4 and 5
  EXPECT_EQ(rank_row(std::vector<double>{8, 12, 14, 12}), (std::vector<double>{1, 2.5, 4, 2.5}));
  EXPECT_EQ(rank_row(std::vector<double>{10, 15, 15, 13}), (std::vector<double>{1, 3.5, 3.5, 2}));
}

TEST(Ranks, AllTiedAndEmpty) {
  EXPECT_EQ(rank_row(std::vector<double>{7, 7, 7, 7}), (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
  EXPECT_TRUE(rank_row(std::vector<double>{}).empty());
}

TEST(Ranks, InfiniteCostRanksLast) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rank_row(std::vector<double>{inf, -1, inf, 0}), (std::vector<double>{3.5, 1, 3.5, 2}));
}

TEST(Ranks, TieGroupSum) {
  // groups of sizes 2 (1s), 2 (3s), 3 (5s): 6 + 6 + 24
  EXPECT_EQ(tie_group_sum(std::vector<double>{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5}), 36);
  EXPECT_EQ(tie_group_sum(std::vector<double>{1, 2, 3}), 0);
  EXPECT_EQ(tie_group_sum(std::vector<double>{4, 4, 4, 4}), 60);
}

}  // namespace
}  // namespace automode
