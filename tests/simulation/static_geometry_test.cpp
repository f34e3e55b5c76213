#include "simulation/static_geometry.h"

#include <gtest/gtest.h>

#include "core/random/random_stream.h"
#include "test_worlds.h"

namespace automode {
namespace {

using testing::builtin;
using testing::make_task;

TEST(StaticGeometry, WallsHaveTheirInnerFaceOnTheDodecagon) {
  const TaskDefinition task = builtin("lcn");
  const StaticGeometry g(task);
  ASSERT_EQ(g.boxes().size(), 12u);
  const double a = g.arena().apothem();
  EXPECT_NEAR(a, 1.2316, 5e-5);
  // from the centre straight at +x: the wall face is at the apothem
  EXPECT_NEAR(g.ray_static({0, 0}, {1, 0}, 2.0), a, 1e-9);
  EXPECT_NEAR(g.static_distance({1.0, 0}), a - 1.0, 1e-9);
  // corners are closed: a ray towards a vertex hits before the circumradius + thickness
  const Vec2 to_vertex = unit(15 * std::numbers::pi / 180);
  EXPECT_LE(g.ray_static({0, 0}, to_vertex, 2.0), g.arena().circumradius() + 1e-9);
}

TEST(StaticGeometry, LightIsOccludedOnlyByObstaclesTallerThanTheRay) {
  // an obstacle in front of the light side; robot behind it, close
  const std::string low = R"("lights": [{"position": [0, 1.25, 0.75], "intensity": 2}],
    "obstacles": [{"center": [0, 0.1], "size": [0.4, 0.05], "height": 0.05, "yaw_deg": 0}])";
  const std::string tall = R"("lights": [{"position": [0, 1.25, 0.75], "intensity": 2}],
    "obstacles": [{"center": [0, 0.1], "size": [0.4, 0.05], "height": 0.2, "yaw_deg": 0}])";
  const TaskDefinition t_low = make_task(1, 10, 0.66, low), t_tall = make_task(1, 10, 0.66, tall);
  const StaticGeometry g_low(t_low), g_tall(t_tall);
  const Vec2 robot{0, 0.05}, light{0, 1.25};
  // the ray enters the obstacle at y = 0.075: t = 0.025/1.2 → z = 0.0156, below both tops
  EXPECT_TRUE(g_low.blocks_light(robot, light, 0.75));
  EXPECT_TRUE(g_tall.blocks_light(robot, light, 0.75));
  // farther back the ray passes above the 0.05 m obstacle but not above the 0.2 m one:
  // robot at y = −0.6: entry t = 0.675/1.85 → z = 0.274
  const Vec2 far{0, -0.6};
  EXPECT_FALSE(g_low.blocks_light(far, light, 0.75));
  EXPECT_FALSE(g_tall.blocks_light(far, light, 0.75));
  const Vec2 mid{0, -0.2};  // entry t = 0.275/1.45 → z = 0.142: above 0.05, below 0.2
  EXPECT_FALSE(g_low.blocks_light(mid, light, 0.75));
  EXPECT_TRUE(g_tall.blocks_light(mid, light, 0.75));
  // the south wall never shades an interior robot from a light 0.75 m high
  EXPECT_FALSE(g_low.blocks_light({0.3, 1.15}, light, 0.75));
}

TEST(StaticGeometry, RabLineOfSightIgnoresObstaclesBelowTheEmitters) {
  const std::string obstacles = R"("obstacles": [{"center": [0, 0], "size": [0.05, 0.4], "height": 0.05, "yaw_deg": 0},
    {"center": [0, 0.6], "size": [0.05, 0.4], "height": 0.08, "yaw_deg": 0}])";
  const TaskDefinition t = make_task(1, 10, 0.66, obstacles);
  const StaticGeometry g(t);
  EXPECT_FALSE(g.blocks_horizontal({-0.2, 0}, {0.2, 0}, 0.052));   // 0.05 m high: below the RAB
  EXPECT_TRUE(g.blocks_horizontal({-0.2, 0.6}, {0.2, 0.6}, 0.052));  // 0.08 m high: blocks
}

TEST(StaticGeometry, FloorIsTheLastListedPatchContainingThePoint) {
  const std::string patches = R"("patches": [
    {"shape": "circle", "center": [0, 0], "radius": 0.3, "color": "black"},
    {"shape": "rectangle", "center": [0.2, 0], "size": [0.2, 0.2], "yaw_deg": 0, "color": "white"}])";
  const TaskDefinition t = make_task(1, 10, 0.66, patches);
  const StaticGeometry g(t);
  EXPECT_DOUBLE_EQ(g.floor_luminance({-0.1, 0}), kLuminanceBlack);
  EXPECT_DOUBLE_EQ(g.floor_luminance({0.2, 0}), kLuminanceWhite);  // inside both: the later wins
  EXPECT_DOUBLE_EQ(g.floor_luminance({0.6, 0.6}), kLuminanceGray);
  EXPECT_DOUBLE_EQ(g.floor_luminance({2.0, 0}), kLuminanceGray);  // outside the arena: base colour
  EXPECT_NEAR(kLuminanceGray, 0.498, 5e-4);
}

TEST(StaticGeometry, FloorLookupAgreesWithTheShapesEverywhere) {
  // the lookup skips patches by bounding boxes: it must answer exactly as the shapes do, on
  // rotated rectangles, circles, a half-plane and points on their edges
  const std::string patches = R"("patches": [
    {"shape": "halfplane", "y": -0.9, "side": "below", "color": "white"},
    {"shape": "circle", "center": [0.4, -0.3], "radius": 0.25, "color": "black"},
    {"shape": "rectangle", "center": [-0.3, 0.2], "size": [0.5, 0.2], "yaw_deg": 37, "color": "white"},
    {"shape": "rectangle", "center": [0.3, 0.5], "size": [0.3, 0.3], "yaw_deg": 0, "color": "black"}])";
  const TaskDefinition t = make_task(1, 10, 0.66, patches);
  ASSERT_EQ(t.patches.size(), 4u);
  const StaticGeometry g(t);
  auto expected = [&](Vec2 p) {
    if (!g.arena().contains(p)) return t.floor_base;
    for (auto it = t.patches.rbegin(); it != t.patches.rend(); ++it)
      if (region_contains(it->shape, p)) return it->luminance();
    return t.floor_base;
  };
  RandomStream rng(3, StreamKind::Measure, 0);
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p{rng.uniform(-1.4, 1.4), rng.uniform(-1.4, 1.4)};
    ASSERT_EQ(g.floor_luminance(p), expected(p)) << p.x << ", " << p.y;
  }
  for (const Vec2 p : {Vec2{0.65, -0.3}, Vec2{0.4, -0.05}, Vec2{0.15, 0.5}, Vec2{0.3, 0.65}, Vec2{0, -0.9}})
    EXPECT_EQ(g.floor_luminance(p), expected(p)) << p.x << ", " << p.y;
}

TEST(StaticGeometry, RayFromInsideABoxHitsAtZero) {
  const TaskDefinition t = make_task(1, 10, 0.66, R"("obstacles": [{"center": [0, 0], "size": [0.2, 0.05], "height": 0.05, "yaw_deg": 30}])");
  const StaticGeometry g(t);
  EXPECT_DOUBLE_EQ(g.ray_static({0, 0}, {1, 0}, 0.05), 0.0);
}

}  // namespace
}  // namespace automode
