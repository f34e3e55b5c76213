#include "tasks/objectives/foraging_deliveries.h"

#include <gtest/gtest.h>

#include <vector>

namespace automode {
namespace {

ForagingDeliveries vanilla() {
  return ForagingDeliveries({{Circle{{-0.75, 0}, 0.15}, Circle{{0.75, 0}, 0.15}}, HalfPlane{-0.6, true}});
}

TEST(ForagingDeliveries, CountsEachRoundTripOnce) {
  const ForagingDeliveries def = vanilla();
  auto m = def.start(2, 8);
  // robot 0 shuttles; robot 1 visits the nest without an item
  const std::vector<std::vector<Pose>> ticks = {
      {{0, 0, 0}, {0, -0.9, 0}},      // 1: nothing carried yet
      {{-0.75, 0.1, 0}, {0, 0, 0}},   // 2: robot 0 picks at the left source
      {{-0.3, -0.3, 0}, {0, 0, 0}},   // 3: still carrying, not in the nest
      {{0, -0.7, 0}, {0, -0.7, 0}},   // 4: robot 0 delivers (F = 1)
      {{0, -0.7, 0}, {0, -0.7, 0}},   // 5: empty-handed: no delivery
      {{0.85, 0, 0}, {0, 0, 0}},      // 6: robot 0 picks at the right source
      {{0.75, 0, 0}, {0, 0, 0}},      // 7: still at the source
      {{0, -0.6, 0}, {0, 0, 0}},      // 8: the nest boundary y = -0.6 delivers (F = 2)
  };
  for (size_t t = 0; t < ticks.size(); ++t) m->observe(static_cast<int>(t + 1), ticks[t]);
  EXPECT_DOUBLE_EQ(m->finish().value, 2);
}

TEST(ForagingDeliveries, FlagsArePerRobotAndStartFalse) {
  const ForagingDeliveries def = vanilla();
  auto m = def.start(3, 3);
  m->observe(1, std::vector<Pose>{{-0.75, 0, 0}, {0.75, 0, 0}, {0, -1, 0}});
  m->observe(2, std::vector<Pose>{{0, -1, 0}, {0, 0, 0}, {0, -1, 0}});
  m->observe(3, std::vector<Pose>{{0, -1, 0}, {0, -1, 0}, {0, -1, 0}});
  EXPECT_DOUBLE_EQ(m->finish().value, 2);
  EXPECT_TRUE(def.in_nest({0, -0.6}));
  EXPECT_FALSE(def.in_nest({0, -0.5999}));
}

// current(): the deliveries so far, finish() after T
TEST(ForagingDeliveries, CurrentCountsDeliveriesSoFar) {
  const ForagingDeliveries def = vanilla();
  auto m = def.start(1, 5);
  EXPECT_DOUBLE_EQ(m->current().value, 0);
  m->observe(1, std::vector<Pose>{{-0.75, 0, 0}});  // picks
  EXPECT_DOUBLE_EQ(m->current().value, 0);
  m->observe(2, std::vector<Pose>{{0, -0.9, 0}});   // delivers
  EXPECT_DOUBLE_EQ(m->current().value, 1);
  m->observe(3, std::vector<Pose>{{0.75, 0, 0}});   // picks again
  m->observe(4, std::vector<Pose>{{0, -0.9, 0}});   // delivers again
  EXPECT_DOUBLE_EQ(m->current().value, 2);
  m->observe(5, std::vector<Pose>{{0, 0, 0}});
  EXPECT_DOUBLE_EQ(m->current().value, 2);
  EXPECT_DOUBLE_EQ(m->current().value, m->finish().value);
}

}  // namespace
}  // namespace automode
