#include "core/statistics/spearman.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace automode {
namespace {

TEST(Spearman, TextbookExampleWithoutTies) {
  // IQ against hours of television per week, the textbook example of Spearman's ρ (Wikipedia,
  // "Spearman's rank correlation coefficient"): Σd² = 194, ρ = 1 − 6·194/(10·99) = −29/165
  const std::vector<double> iq = {106, 100, 86, 101, 99, 103, 97, 113, 112, 110};
  const std::vector<double> tv = {7, 27, 2, 50, 28, 29, 20, 12, 6, 17};
  EXPECT_NEAR(spearman(iq, tv), -29.0 / 165.0, 1e-15);
  EXPECT_NEAR(spearman(tv, iq), -29.0 / 165.0, 1e-15);
}

TEST(Spearman, TiesTakeTheAverageRank) {
  // ranks 1…5 against 1, 2.5, 2.5, 4, 5: Σ dx·dy = 9.5, Σ dx² = 10, Σ dy² = 9.5, so ρ = √0.95
  // (R: cor(1:5, c(1, 2, 2, 3, 5), method = "spearman") = 0.9746794)
  const std::vector<double> x = {1, 2, 3, 4, 5}, y = {1, 2, 2, 3, 5};
  EXPECT_NEAR(spearman(x, y), std::sqrt(0.95), 1e-15);
}

TEST(Spearman, MonotoneIsOneWhateverTheScale) {
  const std::vector<double> x = {0.5, 3, 10, 200}, up = {1, 2, 3, 1e6}, down = {9, 8, -1, -50};
  EXPECT_DOUBLE_EQ(spearman(x, up), 1.0);
  EXPECT_DOUBLE_EQ(spearman(x, down), -1.0);
}

TEST(Spearman, UndefinedIsNaN) {
  const std::vector<double> one = {1}, two = {1, 2}, flat = {3, 3}, three = {1, 2, 3};
  EXPECT_TRUE(std::isnan(spearman(one, one)));
  EXPECT_TRUE(std::isnan(spearman(two, flat)));
  EXPECT_TRUE(std::isnan(spearman(two, three)));
  const std::vector<double> with_nan = {1, NAN};
  EXPECT_TRUE(std::isnan(spearman(two, with_nan)));
}

}  // namespace
}  // namespace automode
