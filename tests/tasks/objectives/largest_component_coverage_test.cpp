#include "tasks/objectives/largest_component_coverage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace automode {
namespace {

// area of the union of two discs of radius r, centres d apart
double two_disc_union(double r, double d) {
  if (d >= 2 * r) return 2 * std::numbers::pi * r * r;
  const double lens = 2 * r * r * std::acos(d / (2 * r)) - d / 2 * std::sqrt(4 * r * r - d * d);
  return 2 * std::numbers::pi * r * r - lens;
}

TEST(LargestComponentCoverage, SingleRobotAtTheOrigin) {
  LargestComponentCoverage def({});
  const std::vector<Pose> one{{0, 0, 0}};
  const double a = def.evaluate(one);
  EXPECT_NEAR(a, 0.3845, 0.00005);  // tasks.md §4.2 check
  EXPECT_NEAR(a, std::numbers::pi * 0.35 * 0.35, 0.0005);
}

TEST(LargestComponentCoverage, ChainAtPointTwoIsOneComponentAtPointThreeIsNot) {
  LargestComponentCoverage def({});
  std::vector<Pose> chain, loose;
  for (int i = 0; i < 5; ++i) {
    chain.push_back({-0.4 + 0.2 * i, 0, 0});
    loose.push_back({-0.6 + 0.3 * i, 0, 0});
  }
  const std::vector<Vec2> chain_centres{{-0.4, 0}, {-0.2, 0}, {0, 0}, {0.2, 0}, {0.4, 0}};
  EXPECT_DOUBLE_EQ(def.evaluate(chain), def.coverage_area(chain_centres));
  LargestComponentCoverageParams fine_grid;
  fine_grid.grid_h = 0.001;
  EXPECT_NEAR(def.evaluate(chain), LargestComponentCoverage(fine_grid).evaluate(chain), 0.0005);
  EXPECT_GT(def.evaluate(chain), 0.9);
  // five singletons: a single disc, far from the walls
  EXPECT_NEAR(def.evaluate(loose), 0.3845, 0.00005);
  // the connection rule is strict: a pair exactly 0.25 apart is not connected
  const std::vector<Pose> pair{{0, 0, 0}, {0.25, 0, 0}};
  EXPECT_NEAR(def.evaluate(pair), 0.3845, 0.00005);
}

TEST(LargestComponentCoverage, TwoDiscUnionMatchesTheClosedForm) {
  LargestComponentCoverage def({});
  const std::vector<Pose> pair{{-0.1, 0, 0}, {0.1, 0, 0}};
  EXPECT_NEAR(def.evaluate(pair), two_disc_union(0.35, 0.2), 0.0005);
}

TEST(LargestComponentCoverage, TieTakesTheLargestAreaOrTheFirst) {
  // two pairs: the first (lower ids) nearly coincident, the second 0.2 apart
  const std::vector<Pose> poses{{-0.6, 0, 0}, {-0.59, 0, 0}, {0.5, 0, 0}, {0.7, 0, 0}};
  LargestComponentCoverage largest({});
  LargestComponentCoverageParams p;
  p.tie_break = ComponentTieBreak::First;
  LargestComponentCoverage first(p);
  EXPECT_NEAR(largest.evaluate(poses), two_disc_union(0.35, 0.2), 0.0005);
  EXPECT_NEAR(first.evaluate(poses), two_disc_union(0.35, 0.01), 0.0005);
  // the largest component by count wins even when its area is smaller
  const std::vector<Pose> trio{{-0.6, 0, 0}, {-0.59, 0, 0}, {-0.6, 0.01, 0}, {0.5, 0, 0}, {0.7, 0, 0}};
  EXPECT_LT(largest.evaluate(trio), 0.40);
}

TEST(LargestComponentCoverage, ClipsToTheArenaOrToADisc) {
  LargestComponentCoverage arena_clip({});
  LargestComponentCoverageParams p;
  p.clip_disc_radius = 1.2;
  LargestComponentCoverage disc_clip(p);
  // at the east wall (apothem 1.2316) the disc is cut by the side x = a
  const std::vector<Pose> east{{1.2316, 0, 0}};
  const double a = arena_clip.evaluate(east);
  EXPECT_LT(a, 0.3845 / 2 + 0.001);
  EXPECT_GT(a, 0.3845 / 2 - 0.02);
  EXPECT_LT(disc_clip.evaluate(east), a);
}

TEST(LargestComponentCoverage, ReferenceRadiiSwapConnectAndCover) {
  LargestComponentCoverageParams p;
  p.connect_radius = 0.35;
  p.cover_radius = 0.25;
  LargestComponentCoverage ref(p);
  const std::vector<Pose> pair{{0, 0, 0}, {0.3, 0, 0}};
  EXPECT_NEAR(ref.evaluate(pair), two_disc_union(0.25, 0.3), 0.0005);
}

TEST(LargestComponentCoverage, MeasureScoresTheLastTick) {
  LargestComponentCoverage def({});
  auto m = def.start(2, 3);
  m->observe(1, std::vector<Pose>{{-0.1, 0, 0}, {0.1, 0, 0}});
  m->observe(2, std::vector<Pose>{{-0.1, 0, 0}, {0.1, 0, 0}});
  m->observe(3, std::vector<Pose>{{0, 0, 0}, {0.9, 0, 0}});
  const ObjectiveResult r = m->finish();
  EXPECT_NEAR(r.value, 0.3845, 0.00005);
  EXPECT_TRUE(r.flags.empty());
  EXPECT_DOUBLE_EQ(def.start(2, 0)->finish().value, 0);
}

// current(): F of the last observed poses (no robot: area 0), finish() after T
TEST(LargestComponentCoverage, CurrentEvaluatesTheLastPoses) {
  LargestComponentCoverage def({});
  auto m = def.start(2, 2);
  EXPECT_DOUBLE_EQ(m->current().value, 0);
  const std::vector<Pose> apart{{-0.5, 0, 0}, {0.5, 0, 0}}, close{{-0.1, 0, 0}, {0.1, 0, 0}};
  m->observe(1, close);
  EXPECT_DOUBLE_EQ(m->current().value, def.evaluate(close));
  m->observe(2, apart);
  EXPECT_DOUBLE_EQ(m->current().value, def.evaluate(apart));
  EXPECT_LT(m->current().value, def.evaluate(close));  // the mid-run value was a different one
  EXPECT_DOUBLE_EQ(m->current().value, m->finish().value);
}

}  // namespace
}  // namespace automode
