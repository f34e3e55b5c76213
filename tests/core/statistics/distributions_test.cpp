#include "core/statistics/distributions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace automode {
namespace {

TEST(StatisticsDistributions, ChiSquaredSurvival) {
  EXPECT_NEAR(chi_squared_survival(10, 3), 0.0185661354630432, 1e-14);  // R: pchisq(10, 3, lower.tail = FALSE)
  EXPECT_NEAR(chi_squared_survival(0.5, 1), 0.479500122186953, 1e-14);  // R: pchisq(0.5, 1, lower.tail = FALSE)
  EXPECT_NEAR(chi_squared_survival(3, 2), 0.223130160148430, 1e-14);    // R: pchisq(3, 2, lower.tail = FALSE)
  // R: pchisq(200, 9, lower.tail = FALSE) → 3.31299239390955e-38
  EXPECT_NEAR(chi_squared_survival(200, 9) / 3.31299239390955e-38, 1.0, 1e-10);
  EXPECT_NEAR(chi_squared_survival(12.4375, 3), 0.00602531061427116, 1e-14);  // R: pchisq(12.4375, 3, lower.tail = FALSE)
}

TEST(StatisticsDistributions, ChiSquaredEdgesDoNotThrow) {
  EXPECT_EQ(chi_squared_survival(0, 3), 1.0);
  EXPECT_EQ(chi_squared_survival(-1, 3), 1.0);
  EXPECT_EQ(chi_squared_survival(std::numeric_limits<double>::infinity(), 3), 0.0);
  EXPECT_TRUE(std::isnan(chi_squared_survival(std::nan(""), 3)));
  EXPECT_TRUE(std::isnan(chi_squared_survival(1, 0)));
}

TEST(StatisticsDistributions, StudentTQuantileTable) {
  // R: qt(0.975, c(4, 5, 12, 98, 147, 4092))
  //  → 2.77644510519779 2.57058183563631 2.17881282966723 1.98446745450848 1.97623330889532 1.96054388706770
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.77644510519779, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 5), 2.57058183563631, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 12), 2.17881282966723, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 98), 1.98446745450848, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 147), 1.97623330889532, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.975, 4092), 1.96054388706770, 1e-12);
}

TEST(StatisticsDistributions, StudentTQuantileOtherLevels) {
  // R: qt(c(0.5, 0.9, 0.025), c(3, 10, 7)) → 0 1.37218364111034 -2.36462425159278
  EXPECT_NEAR(student_t_quantile(0.5, 3), 0.0, 1e-14);
  EXPECT_NEAR(student_t_quantile(0.9, 10), 1.37218364111034, 1e-12);
  EXPECT_NEAR(student_t_quantile(0.025, 7), -2.36462425159278, 1e-12);
  EXPECT_TRUE(std::isnan(student_t_quantile(0.975, 0)));
  EXPECT_TRUE(std::isnan(student_t_quantile(1.5, 3)));
}

TEST(StatisticsDistributions, Normal) {
  // R: pnorm(c(-1.96, 0.3)) → 0.0249978951482204 0.6179114221889527
  EXPECT_NEAR(normal_cdf(-1.96), 0.0249978951482204, 1e-15);
  EXPECT_NEAR(normal_cdf(0.3), 0.6179114221889527, 1e-15);
  // R: pnorm(10, lower.tail = FALSE) → 7.61985302416053e-24
  EXPECT_NEAR(normal_survival(10) / 7.61985302416053e-24, 1.0, 1e-12);
  // R: qnorm(c(0.975, 0.01)) → 1.95996398454005 -2.32634787404084
  EXPECT_NEAR(normal_quantile(0.975), 1.95996398454005, 1e-13);
  EXPECT_NEAR(normal_quantile(0.01), -2.32634787404084, 1e-13);
}

}  // namespace
}  // namespace automode
