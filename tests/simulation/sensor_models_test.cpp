#include "simulation/sensor_models.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rm1/rm1_io.h"

namespace automode {
namespace {

// robot-model.md §5.3 table of noise-free values
TEST(SensorModels, ProximityCurveMatchesTheSpecTable) {
  EXPECT_DOUBLE_EQ(proximity_response(0.0), 1.0);
  EXPECT_NEAR(proximity_response(0.005), 0.9051, 5e-5);
  EXPECT_NEAR(proximity_response(0.010), 0.7430, 5e-5);
  EXPECT_NEAR(proximity_response(0.015), 0.5959, 5e-5);
  EXPECT_NEAR(proximity_response(0.020), 0.4637, 5e-5);
  EXPECT_NEAR(proximity_response(0.030), 0.2441, 5e-5);
  EXPECT_NEAR(proximity_response(0.040), 0.0842, 5e-5);
  EXPECT_NEAR(proximity_response(0.045), 0.0267, 5e-5);
  EXPECT_DOUBLE_EQ(proximity_response(0.048), 0.0);
  EXPECT_DOUBLE_EQ(proximity_response(0.05), 0.0);
  EXPECT_DOUBLE_EQ(proximity_response(0.06), 0.0);  // beyond the ray
}

// robot-model.md §6: D from the Chocolate light (0, 1.25, 0.75), I = 2
TEST(SensorModels, LightFactorMatchesTheSpecTable) {
  auto f_at = [](double x, double y) {
    const double d = std::sqrt(x * x + (1.25 - y) * (1.25 - y) + 0.75 * 0.75);
    return light_factor(d, 2.0);
  };
  EXPECT_NEAR(f_at(0, 0), 0.2328, 5e-5);
  EXPECT_NEAR(f_at(0, 0.6), 0.3707, 5e-5);
  EXPECT_NEAR(f_at(0, 1.1), 0.4654, 5e-5);
  EXPECT_NEAR(f_at(0.8, -0.1), 0.1757, 5e-5);
  EXPECT_NEAR(f_at(0, -1.2), 0.0771, 5e-5);
  EXPECT_DOUBLE_EQ(light_factor(5.1, 2.0), 0.0);  // L = 2.55 > 2.5
  EXPECT_DOUBLE_EQ(light_factor(1.0, 0.0), 0.0);
}

TEST(SensorModels, LightContributionIsACosineLikeRamp) {
  std::array<double, 8> r{};
  add_light_contribution(r, kSensorAngles[2], 0.5);  // light exactly at the 90° sensor
  EXPECT_DOUBLE_EQ(r[2], 0.5);
  // the 50° sensor sees δ = 40°: 0.5·(1 − 2·40/180)
  EXPECT_NEAR(r[1], 0.5 * (1 - 2.0 * 40 / 180), 1e-3);
  // sensors 90° or more away receive nothing
  EXPECT_DOUBLE_EQ(r[5], 0.0);
  EXPECT_DOUBLE_EQ(r[4], 0.0);
}

}  // namespace
}  // namespace automode
