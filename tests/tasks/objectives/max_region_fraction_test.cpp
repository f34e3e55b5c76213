#include "tasks/objectives/max_region_fraction.h"

#include <gtest/gtest.h>

#include <vector>

namespace automode {
namespace {

TEST(MaxRegionFraction, AggregationTakesTheFullerDiscAtTheEnd) {
  MaxRegionFraction def({{Circle{{-0.55, 0}, 0.3}, Circle{{0.55, 0}, 0.3}}});
  auto m = def.start(20, 2400);
  std::vector<Pose> poses(20, Pose{0, 0.9, 0});
  // early: everybody on the left disc; it must not count
  for (auto& p : poses) p = {-0.55, 0.1, 0};
  m->observe(1, poses);
  for (int i = 0; i < 20; ++i) poses[i] = {0, 0.9, 0};
  for (int i = 0; i < 5; ++i) poses[i] = {-0.55 + 0.05 * i, 0, 0};
  for (int i = 5; i < 12; ++i) poses[i] = {0.55, -0.25 + 0.07 * (i - 5), 0};
  m->observe(2400, poses);
  EXPECT_DOUBLE_EQ(m->finish().value, 7.0 / 20.0);
}

TEST(MaxRegionFraction, DividesBySwarmSize) {
  MaxRegionFraction def({{Circle{{0, 0}, 0.3}}});
  auto m = def.start(4, 1);
  m->observe(1, std::vector<Pose>{{0, 0, 0}, {0.1, 0.1, 0}, {0.29, 0, 0}, {0.31, 0, 0}});
  EXPECT_DOUBLE_EQ(m->finish().value, 0.75);
}

// current(): the fraction at the last observed tick, finish() after T
TEST(MaxRegionFraction, CurrentIsTheLastTickAndEqualsFinish) {
  MaxRegionFraction def({{Circle{{0, 0}, 0.3}}});
  auto m = def.start(4, 2);
  EXPECT_DOUBLE_EQ(m->current().value, 0);
  m->observe(1, std::vector<Pose>{{0, 0, 0}, {0.1, 0, 0}, {1, 0, 0}, {1, 0, 0}});
  EXPECT_DOUBLE_EQ(m->current().value, 0.5);
  m->observe(2, std::vector<Pose>{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}});
  EXPECT_DOUBLE_EQ(m->current().value, 0.25);
  EXPECT_DOUBLE_EQ(m->current().value, m->finish().value);
}

}  // namespace
}  // namespace automode
