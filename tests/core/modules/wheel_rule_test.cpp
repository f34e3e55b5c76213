#include "core/modules/wheel_rule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace automode {
namespace {

constexpr double kVmax = 0.12;
constexpr double kTol = 1e-4;  // the spec prints 0.0849

void expect_wheels(Vec2 v, double left, double right) {
  const WheelCommand w = wheels_towards(v, kVmax);
  EXPECT_NEAR(w.left, left, kTol) << "v = (" << v.x << ", " << v.y << ")";
  EXPECT_NEAR(w.right, right, kTol) << "v = (" << v.x << ", " << v.y << ")";
}

// modules-and-fsm.md §1.1 examples
TEST(WheelRule, Ahead) {
  // θ = 0 is not in (0, π): left = 1, right = cos 0 = 1
  expect_wheels({1, 0}, 0.12, 0.12);
}

TEST(WheelRule, FortyFiveDegreesLeft) {
  // right = 1, left = cos 45° = 0.70711 → 0.12·0.70711 = 0.08485
  expect_wheels({1, 1}, 0.0849, 0.12);
}

TEST(WheelRule, NinetyDegreesLeft) {
  // right = 1, left = cos 90° = 0
  expect_wheels({0, 1}, 0.0, 0.12);
}

TEST(WheelRule, HundredThirtyFiveDegreesLeft) {
  // right = 1, left = cos 135° = −0.70711 → −0.08485
  expect_wheels({-1, 1}, -0.0849, 0.12);
}

TEST(WheelRule, StraightBehind) {
  // θ = π is not in the open (0, π): left = 1, right = cos π = −1
  expect_wheels({-1, 0}, 0.12, -0.12);
}

TEST(WheelRule, NinetyDegreesRight) {
  // θ = 270°: left = 1, right = cos 270° = 0
  expect_wheels({0, -1}, 0.12, 0.0);
}

TEST(WheelRule, HundredThirtyFiveDegreesRight) {
  // θ = 225°: left = 1, right = cos 225° = −0.70711
  expect_wheels({-1, -1}, 0.12, -0.0849);
}

TEST(WheelRule, ThirtyDegreesRight) {
  // θ = 330°: left = 1, right = cos 330° = 0.86603 → 0.10392
  expect_wheels({std::cos(-std::numbers::pi / 6), std::sin(-std::numbers::pi / 6)}, 0.12, 0.10392);
}

TEST(WheelRule, DependsOnDirectionOnly) {
  // 45° left again, at lengths 0.2 and 30
  expect_wheels({0.2 / std::sqrt(2.0), 0.2 / std::sqrt(2.0)}, 0.0849, 0.12);
  expect_wheels({30, 30}, 0.0849, 0.12);
}

TEST(WheelRule, FasterWheelAtVmax) {
  const WheelCommand w = wheels_towards({0.3, 0.8}, 0.13);
  EXPECT_NEAR(std::fmax(std::fabs(w.left), std::fabs(w.right)), 0.13, 1e-12);
}

// §1.2: any vector shorter than 0.1 becomes (1, 0)
TEST(WheelRule, WeakVectorBecomesStraightAhead) {
  EXPECT_EQ(apply_weak_vector_rule({0, 0}), (Vec2{1, 0}));
  EXPECT_EQ(apply_weak_vector_rule({-0.05, 0.05}), (Vec2{1, 0}));  // |v| = 0.0707
  EXPECT_EQ(apply_weak_vector_rule({0, -0.0999}), (Vec2{1, 0}));
  expect_wheels(apply_weak_vector_rule({-0.09, 0}), 0.12, 0.12);  // would be "behind" without the rule
}

TEST(WheelRule, VectorOfLengthPointOneOrMoreIsKept) {
  EXPECT_EQ(apply_weak_vector_rule({0, 0.1}), (Vec2{0, 0.1}));  // not < 0.1
  EXPECT_EQ(apply_weak_vector_rule({-0.2, 0.3}), (Vec2{-0.2, 0.3}));
}

}  // namespace
}  // namespace automode
