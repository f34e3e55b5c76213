#include "tasks/objectives/region_grid.h"

#include <gtest/gtest.h>

namespace automode {
namespace {

TEST(RegionGrid, BoundsClipToTheArenaSquare) {
  const Dodecagon arena;
  const Bounds c = region_bounds(Circle{{0.5, 0}, 0.3}, arena);
  EXPECT_DOUBLE_EQ(c.min_x, 0.2);
  EXPECT_DOUBLE_EQ(c.max_x, 0.8);
  const Bounds h = region_bounds(HalfPlane{-0.6, true}, arena);
  EXPECT_DOUBLE_EQ(h.max_y, -0.6);
  EXPECT_DOUBLE_EQ(h.min_y, -arena.circumradius());
  const Bounds r = region_bounds(OrientedBox{{0, 0}, {0.4, 0.2}, std::numbers::pi / 2}, arena);
  EXPECT_NEAR(r.max_x, 0.1, 1e-12);
  EXPECT_NEAR(r.max_y, 0.2, 1e-12);
}

TEST(RegionGrid, CellCentresInsideDomainAndArena) {
  const Dodecagon arena;
  EXPECT_EQ(grid_points(arena, nullptr, 0.01).size(), 48736u);
  const Region square = OrientedBox{{-0.6, 0}, {0.6, 0.6}, 0};
  const PointSet s = grid_points(arena, &square, 0.01);
  EXPECT_EQ(s.size(), 3600u);
  EXPECT_NEAR(s.x.front(), -0.895, 1e-12);
  EXPECT_NEAR(s.y.front(), -0.295, 1e-12);
  // a half-plane domain stays inside the arena
  const Region south = HalfPlane{1.0, false};
  const PointSet cap = grid_points(arena, &south, 0.01);
  EXPECT_GT(cap.size(), 0u);
  for (size_t i = 0; i < cap.size(); ++i) ASSERT_TRUE(arena.contains({cap.x[i], cap.y[i]}));
}

TEST(RegionGrid, DescribesRegions) {
  EXPECT_EQ(describe_region(Circle{{0, 0.6}, 0.3}), "circle r 0.3 @ (0, 0.6)");
  EXPECT_EQ(describe_region(OrientedBox{{0, 0}, {0.6, 0.15}, 0}), "rectangle 0.6 x 0.15 @ (0, 0)");
  EXPECT_EQ(describe_region(HalfPlane{-0.6, true}), "half-plane y < -0.6");
  EXPECT_EQ(describe_region(Polygon{{{0, 0}, {1, 0}, {0, 1}}}), "polygon (0, 0) (1, 0) (0, 1)");
}

}  // namespace
}  // namespace automode
