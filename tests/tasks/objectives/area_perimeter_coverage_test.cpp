#include "tasks/objectives/area_perimeter_coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace automode {
namespace {

std::vector<Pose> square_grid() {
  std::vector<Pose> p;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) p.push_back({-0.6 + 0.2 * i, 0.2 * j, 0});
  return p;
}

std::vector<Pose> on_circle() {
  std::vector<Pose> p;
  for (int k = 0; k < 9; ++k) {
    const double phi = 2 * std::numbers::pi * k / 9;
    p.push_back({0.6 + 0.3 * std::cos(phi), 0.3 * std::sin(phi), 0});
  }
  return p;
}

TEST(AreaPerimeterCoverage, PointCounts) {
  const AreaPerimeterCoverage def({});
  EXPECT_EQ(def.square_points().size(), 3600u);
  EXPECT_EQ(def.circle_points().size(), 3600u);
}

TEST(AreaPerimeterCoverage, ConstantsFromNineAndNineRobots) {
  const AreaPerimeterCoverage def({});
  std::vector<Pose> all = square_grid();
  const std::vector<Pose> circle = on_circle();
  all.insert(all.end(), circle.begin(), circle.end());
  const AreaPerimeterTerms t = def.terms(all);
  EXPECT_FALSE(t.area_failed);
  EXPECT_FALSE(t.perimeter_failed);
  EXPECT_NEAR(t.mean_area, 0.0764, 0.00005);       // tasks.md §4.4 check
  EXPECT_NEAR(t.mean_perimeter, 0.0522, 0.00005);  // tasks.md §4.4 check
  const ObjectiveResult r = def.evaluate(all);
  EXPECT_NEAR(r.value, 1.826, 0.0005);
  EXPECT_TRUE(r.flags.empty());
}

TEST(AreaPerimeterCoverage, PerimeterTolerance) {
  const AreaPerimeterCoverage def({});
  EXPECT_TRUE(def.on_perimeter({0.6 + 0.339, 0}));
  EXPECT_TRUE(def.on_perimeter({0.6, -0.261}));
  EXPECT_FALSE(def.on_perimeter({0.6 + 0.345, 0}));
  EXPECT_FALSE(def.on_perimeter({0.6, 0.25}));
}

TEST(AreaPerimeterCoverage, MajorFailuresUseTheFallbacks) {
  const AreaPerimeterCoverage def({});
  const ObjectiveResult no_square = def.evaluate(on_circle());
  EXPECT_NEAR(no_square.value, 0.85 / 0.08 + 0.0522 / 0.06, 0.001);
  EXPECT_EQ(no_square.flags, (std::vector<std::string>{"major_failure", "no_robot_in_square"}));
  const ObjectiveResult no_circle = def.evaluate(square_grid());
  EXPECT_NEAR(no_circle.value, 0.0764 / 0.08 + 0.6 / 0.06, 0.001);
  EXPECT_EQ(no_circle.flags, (std::vector<std::string>{"major_failure", "no_robot_on_perimeter"}));
  const ObjectiveResult none = def.evaluate(std::vector<Pose>{{0, 0.9, 0}});
  EXPECT_DOUBLE_EQ(none.value, 20.625);
  EXPECT_EQ(none.flags,
            (std::vector<std::string>{"major_failure", "no_robot_in_square", "no_robot_on_perimeter"}));
  EXPECT_DOUBLE_EQ(def.start(20, 1200)->finish().value, 20.625);
}

TEST(AreaPerimeterCoverage, SquareIsOpen) {
  const AreaPerimeterCoverage def({});
  // a robot on the square's edge is not inside it
  const AreaPerimeterTerms t = def.terms(std::vector<Pose>{{-0.3, 0, 0}});
  EXPECT_TRUE(t.area_failed);
}

TEST(AreaPerimeterCoverage, MeasureScoresTheLastTick) {
  const AreaPerimeterCoverage def({});
  std::vector<Pose> all = square_grid();
  const std::vector<Pose> circle = on_circle();
  all.insert(all.end(), circle.begin(), circle.end());
  auto m = def.start(18, 2);
  m->observe(1, std::vector<Pose>(18, Pose{0, 0.9, 0}));
  m->observe(2, all);
  EXPECT_NEAR(m->finish().value, 1.826, 0.0005);
}

// current(): F and flags of the last observed poses (no robot: the fallbacks), finish() after T
TEST(AreaPerimeterCoverage, CurrentEvaluatesTheLastPoses) {
  const AreaPerimeterCoverage def({});
  auto m = def.start(18, 2);
  EXPECT_DOUBLE_EQ(m->current().value, 20.625);  // nothing observed: both fallbacks, 0.85/0.08 + 0.6/0.06
  const std::vector<Pose> square = square_grid();
  m->observe(1, square);  // no robot on the perimeter: a major failure mid-run
  const ObjectiveResult mid = m->current();
  EXPECT_DOUBLE_EQ(mid.value, def.evaluate(square).value);
  EXPECT_FALSE(mid.flags.empty());
  std::vector<Pose> all = square_grid();
  const std::vector<Pose> circle = on_circle();
  all.insert(all.end(), circle.begin(), circle.end());
  m->observe(2, all);
  const ObjectiveResult now = m->current();
  EXPECT_DOUBLE_EQ(now.value, def.evaluate(all).value);
  EXPECT_LT(now.value, mid.value);
  const ObjectiveResult end = m->finish();
  EXPECT_DOUBLE_EQ(now.value, end.value);
  EXPECT_EQ(now.flags, end.flags);
}

}  // namespace
}  // namespace automode
