#include "tasks/objectives/mean_distance_to_allowed_robot.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace automode {
namespace {

MeanDistanceToAllowedRobot cfa() {
  MeanDistanceToAllowedRobotParams p;
  p.forbidden = {Circle{{0.5, 0.5}, 0.3}, Circle{{0.5, -0.5}, 0.3}, Circle{{-0.5, 0}, 0.3}};
  return MeanDistanceToAllowedRobot(std::move(p));
}

TEST(MeanDistanceToAllowedRobot, GridHas48736PointsInsideTheArena) {
  const MeanDistanceToAllowedRobot def = cfa();
  EXPECT_EQ(def.points().size(), 48736u);
  // cell centres ((i + ½)h, (j + ½)h)
  EXPECT_NEAR(def.points().x[0] / 0.01 - 0.5, std::round(def.points().x[0] / 0.01 - 0.5), 1e-9);
}

TEST(MeanDistanceToAllowedRobot, SingleAllowedRobotAtTheOrigin) {
  const MeanDistanceToAllowedRobot def = cfa();
  const ObjectiveResult r = def.evaluate(std::vector<Pose>{{0, 0, 0}});
  EXPECT_NEAR(r.value, 0.8305, 0.00005);  // tasks.md §4.3 check
  EXPECT_TRUE(r.flags.empty());
}

TEST(MeanDistanceToAllowedRobot, ForbiddenRobotsAreIgnored) {
  const MeanDistanceToAllowedRobot def = cfa();
  const ObjectiveResult r = def.evaluate(std::vector<Pose>{{0.5, 0.5, 0}, {0, 0, 0}, {-0.5, 0.1, 0}, {0.5, -0.79, 0}});
  const ObjectiveResult ref = def.evaluate(std::vector<Pose>{{0, 0, 0}, {0.5, -0.79, 0}});
  EXPECT_DOUBLE_EQ(r.value, ref.value);
  EXPECT_TRUE(def.allowed({0.5, 0.81}));
  EXPECT_FALSE(def.allowed({0.5, 0.79}));
}

TEST(MeanDistanceToAllowedRobot, NoAllowedRobotFallsBackAndFlags) {
  const MeanDistanceToAllowedRobot def = cfa();
  const ObjectiveResult r = def.evaluate(std::vector<Pose>{{0.5, 0.5, 0}, {-0.5, 0, 0}, {0.6, -0.6, 0}});
  EXPECT_DOUBLE_EQ(r.value, 2.5);
  EXPECT_EQ(r.flags, std::vector<std::string>{"no_allowed_robot"});
  EXPECT_DOUBLE_EQ(def.start(20, 1200)->finish().value, 2.5);
}

TEST(MeanDistanceToAllowedRobot, MoreRobotsCoverBetter) {
  const MeanDistanceToAllowedRobot def = cfa();
  std::vector<Pose> many;
  for (int i = 0; i < 20; ++i) many.push_back({-0.9 + 0.09 * i, (i % 2 ? 0.6 : -0.6), 0});
  const double spread = def.evaluate(many).value;
  EXPECT_LT(spread, 0.8305);
  EXPECT_GT(spread, 0.1);
}

TEST(MeanDistanceToAllowedRobot, RegionDomainAndMeasureInterface) {
  MeanDistanceToAllowedRobotParams p;
  p.domain = OrientedBox{{0, 0}, {0.2, 0.2}, 0};
  const MeanDistanceToAllowedRobot def(std::move(p));
  EXPECT_EQ(def.points().size(), 400u);
  auto m = def.start(1, 2);
  m->observe(1, std::vector<Pose>{{5, 5, 0}});
  m->observe(2, std::vector<Pose>{{0.1, 0, 0}});
  EXPECT_GT(m->finish().value, 0.1);
}

// current(): F and flags of the last observed poses (no robot: the fallback), finish() after T
TEST(MeanDistanceToAllowedRobot, CurrentEvaluatesTheLastPoses) {
  const MeanDistanceToAllowedRobot def = cfa();
  auto m = def.start(1, 2);
  EXPECT_DOUBLE_EQ(m->current().value, 2.5);  // nothing observed: no allowed robot
  EXPECT_EQ(m->current().flags, std::vector<std::string>{"no_allowed_robot"});
  m->observe(1, std::vector<Pose>{{0, 0, 0}});
  EXPECT_NEAR(m->current().value, 0.8305, 0.00005);  // tasks.md §4.3 check
  m->observe(2, std::vector<Pose>{{0.5, 0.5, 0}});     // forbidden: fallback
  const ObjectiveResult now = m->current();
  EXPECT_DOUBLE_EQ(now.value, 2.5);
  EXPECT_EQ(now.flags, std::vector<std::string>{"no_allowed_robot"});
  const ObjectiveResult end = m->finish();
  EXPECT_DOUBLE_EQ(now.value, end.value);
  EXPECT_EQ(now.flags, end.flags);
}

}  // namespace
}  // namespace automode
