#include "core/geometry/dodecagon.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace automode {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// tasks.md §1, side 0.66 m
TEST(Dodecagon, ApothemCircumradiusArea) {
  const Dodecagon d;
  EXPECT_EQ(d.side(), 0.66);
  // 0.66 / (2 tan 15°) = 0.66 / 0.535898 = 1.2316
  EXPECT_NEAR(d.apothem(), 1.2316, 5e-5);
  // 0.66 / (2 sin 15°) = 0.66 / 0.517638 = 1.2750
  EXPECT_NEAR(d.circumradius(), 1.2750, 5e-5);
  // 3(2 + √3)·0.66² = 11.196152·0.4356 = 4.877
  EXPECT_NEAR(d.area(), 4.877, 5e-4);
}

TEST(Dodecagon, OtherSide) {
  const Dodecagon d(1.0);
  // 1 / (2 tan 15°) = 1.866025; 1 / (2 sin 15°) = 1.931852; 3(2 + √3) = 11.196152
  EXPECT_NEAR(d.apothem(), 1.866025, 1e-6);
  EXPECT_NEAR(d.circumradius(), 1.931852, 1e-6);
  EXPECT_NEAR(d.area(), 11.196152, 1e-6);
}

TEST(Dodecagon, NormalsFaceAxesEveryThirtyDegrees) {
  const Dodecagon d;
  for (int k = 0; k < 12; ++k) {
    EXPECT_NEAR(d.normal(k).x, std::cos(30 * k * kDeg), 1e-12) << k;
    EXPECT_NEAR(d.normal(k).y, std::sin(30 * k * kDeg), 1e-12) << k;
  }
  // sides face ±x and ±y
  EXPECT_NEAR(d.normal(0).x, 1, 1e-12);
  EXPECT_NEAR(d.normal(3).y, 1, 1e-12);
  EXPECT_NEAR(d.normal(6).x, -1, 1e-12);
  EXPECT_NEAR(d.normal(9).y, -1, 1e-12);
}

TEST(Dodecagon, VerticesAtFifteenPlusThirtyK) {
  const Dodecagon d;
  for (int k = 0; k < 12; ++k) {
    const Vec2 v = d.vertex(k);
    EXPECT_NEAR(length(v), 1.2750, 5e-5) << k;
    EXPECT_NEAR(std::atan2(v.y, v.x), std::remainder((15 + 30 * k) * kDeg, 2 * std::numbers::pi), 1e-12) << k;
    // a vertex lies on its two sides: v·n = a
    EXPECT_NEAR(dot(v, d.normal(k)), d.apothem(), 1e-12) << k;
    EXPECT_NEAR(dot(v, d.normal((k + 1) % 12)), d.apothem(), 1e-12) << k;
  }
  // adjacent vertices are one side apart
  EXPECT_NEAR(length(d.vertex(1) - d.vertex(0)), 0.66, 1e-12);
}

TEST(Dodecagon, ContainsAlongASideNormal) {
  const Dodecagon d;
  EXPECT_TRUE(d.contains({0, 0}));
  EXPECT_TRUE(d.contains({1.2306, 0}));   // 1 mm inside the +x side
  EXPECT_FALSE(d.contains({1.2326, 0}));  // 1 mm outside
  EXPECT_TRUE(d.contains({0, -1.2306}));
  EXPECT_FALSE(d.contains({0, -1.2326}));
  // at 30° a side normal: 1.24 is outside although within the circumradius
  EXPECT_FALSE(d.contains(unit(30 * kDeg) * 1.24));
  EXPECT_TRUE(d.contains(unit(30 * kDeg) * 1.23));
}

TEST(Dodecagon, ContainsTowardsAVertex) {
  const Dodecagon d;
  // towards the vertex at 15° the interior reaches the circumradius 1.2750
  EXPECT_TRUE(d.contains(unit(15 * kDeg) * 1.27));
  EXPECT_FALSE(d.contains(unit(15 * kDeg) * 1.28));
  EXPECT_TRUE(d.contains(unit(-165 * kDeg) * 1.27));
  EXPECT_FALSE(d.contains({1.3, 1.3}));
}

TEST(Dodecagon, ContainsPointOnTheBoundary) {
  // inside iff p·n_k ≤ a for all k: the middle of a side is inside, just beyond it is not
  const Dodecagon d(1.0);
  const Vec2 mid_side{d.apothem(), 0};
  EXPECT_TRUE(d.contains(mid_side));
  EXPECT_FALSE(d.contains(mid_side + Vec2{1e-9, 0}));
}

TEST(Dodecagon, InnerDistanceToTheNearestSide) {
  const Dodecagon d;
  int side = -1;
  // 1.2316 − 1.0 = 0.2316 to side 0 (normal +x)
  EXPECT_NEAR(d.inner_distance({1.0, 0}, &side), 0.2316, 5e-5);
  EXPECT_EQ(side, 0);
  // towards −y: side 9 (normal u(270°))
  EXPECT_NEAR(d.inner_distance({0.1, -1.0}, &side), 0.2316, 5e-5);
  EXPECT_EQ(side, 9);
  // on the 60° normal (side 2), 0.5 m out: 1.2316 − 0.5
  EXPECT_NEAR(d.inner_distance(unit(60 * kDeg) * 0.5, &side), 0.7316, 5e-5);
  EXPECT_EQ(side, 2);
  // at the centre every side is at the apothem
  EXPECT_NEAR(d.inner_distance({0, 0}), d.apothem(), 1e-12);
}

TEST(Dodecagon, InnerDistanceIsNegativeOutside) {
  const Dodecagon d;
  int side = -1;
  // 1.2316 − 1.3 = −0.0684 beyond side 0
  EXPECT_NEAR(d.inner_distance({1.3, 0}, &side), -0.0684, 5e-5);
  EXPECT_EQ(side, 0);
  EXPECT_NEAR(d.inner_distance({0, 1.5}, &side), 1.2316 - 1.5, 5e-5);
  EXPECT_EQ(side, 3);
}

TEST(Dodecagon, InnerDistanceNearAVertex) {
  const Dodecagon d;
  // at 15°, radius 1.0: distance to sides 0 and 1 is a − 1.0·cos 15° = 1.23158 − 0.96593 = 0.26565
  int side = -1;
  EXPECT_NEAR(d.inner_distance(unit(15 * kDeg) * 1.0, &side), 0.26565, 5e-5);
  EXPECT_TRUE(side == 0 || side == 1) << side;
}

}  // namespace
}  // namespace automode
