#include "simulation/contact_clamp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "simulation/epuck_geometry.h"
#include "simulation/simulation_options.h"
#include "test_worlds.h"

namespace automode {
namespace {

// ARGoS's dynamics2d (docs/decisions.md, "Contacts as ARGoS makes them"): equal force-limited
// drives, Chipmunk friction 0.7 × 0.7 between e-pucks and 0.7 × 0.1 against static boxes, contacts
// that hold at an overlap
constexpr double kDt = 0.1;
constexpr double kRobotMu = 0.49;
constexpr double kStaticMu = 0.07;

ContactModel argos_contacts() {
  const SimulationOptions o;
  EXPECT_DOUBLE_EQ(o.robot_friction, kRobotMu);
  EXPECT_DOUBLE_EQ(o.static_friction, kStaticMu);
  return {epuck::kRadius - o.contact_overlap_m / 2, o.robot_friction, o.static_friction};
}

Vec2 polar(double length, double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  return {length * std::cos(a), length * std::sin(a)};
}

struct Pair {
  TaskDefinition task = testing::make_task(2, 10, 0.66);
  StaticGeometry geometry{task};
  ContactModel model = argos_contacts();
  std::vector<Pose> poses;
  std::vector<Vec2> v;
  std::vector<ContactPair> pairs{{0, 1}};

  // robot 0 at the centre, robot 1 touching it along +x at the contact distance
  Pair(Vec2 v0, Vec2 v1) : poses{{0, 0, 0}, {2 * model.radius, 0, 0}}, v{v0, v1} {
    clamp_velocities(geometry, poses, v, pairs, kDt, 8, model);
  }
};

TEST(ContactClamp, HeadOnRobotsStopEachOther) {
  const Pair p({0.12, 0}, {-0.12, 0});
  EXPECT_NEAR(p.v[0].x, 0, 1e-12);
  EXPECT_NEAR(p.v[1].x, 0, 1e-12);
}

// both drives saturate at the same force and the masses are equal: the pair moves at the mean
TEST(ContactClamp, MovingRobotPushesAStoppedOneAtHalfItsSpeed) {
  const Pair p({0.12, 0}, {0, 0});
  EXPECT_NEAR(p.v[0].x, 0.06, 1e-12);
  EXPECT_NEAR(p.v[1].x, 0.06, 1e-12);
  EXPECT_NEAR(p.v[0].y, 0, 1e-12);
  EXPECT_NEAR(p.v[1].y, 0, 1e-12);
}

// 20° off the normal: tan 20° = 0.36 < μ, so friction holds the pair together
TEST(ContactClamp, PushWithinTheFrictionConeSticks) {
  const Vec2 command = polar(0.12, 20);
  const Pair p(command, {0, 0});
  EXPECT_NEAR(p.v[0].x, command.x / 2, 1e-12);
  EXPECT_NEAR(p.v[0].y, command.y / 2, 1e-12);
  EXPECT_NEAR(p.v[1].x, command.x / 2, 1e-12);
  EXPECT_NEAR(p.v[1].y, command.y / 2, 1e-12);
}

// 60° off the normal: the robot slides past, its relative tangential speed cut by μ × the excess
TEST(ContactClamp, GlancingPushSlidesWithTheCoulombBound) {
  const Vec2 command = polar(0.12, 60);
  const Pair p(command, {0, 0});
  const double excess = command.x, cut = kRobotMu * excess;
  EXPECT_NEAR(p.v[0].x, excess / 2, 1e-12);
  EXPECT_NEAR(p.v[1].x, excess / 2, 1e-12);
  EXPECT_NEAR(p.v[0].y, command.y - cut / 2, 1e-12);
  EXPECT_NEAR(p.v[1].y, cut / 2, 1e-12);
}

TEST(ContactClamp, SeparatingRobotsAreLeftAlone) {
  const Pair p({-0.12, 0.05}, {0.03, 0.01});
  EXPECT_DOUBLE_EQ(p.v[0].x, -0.12);
  EXPECT_DOUBLE_EQ(p.v[0].y, 0.05);
  EXPECT_DOUBLE_EQ(p.v[1].x, 0.03);
  EXPECT_DOUBLE_EQ(p.v[1].y, 0.01);
}

// bodies that just touch may still close by the overlap at which ARGoS's contacts hold
TEST(ContactClamp, TouchingBodiesCloseUpToTheContactOverlap) {
  Pair p({0, 0}, {0, 0});
  p.poses[1].x = 2 * epuck::kRadius;
  p.v = {{0.12, 0}, {0, 0}};
  clamp_velocities(p.geometry, p.poses, p.v, p.pairs, kDt, 8, p.model);
  const double overlap = SimulationOptions{}.contact_overlap_m;
  EXPECT_NEAR(p.v[0].x - p.v[1].x, overlap / kDt, 1e-12);
  EXPECT_NEAR(predicted_overlap(p.geometry, p.poses, p.v, p.pairs, kDt, p.model.radius), 0, 1e-12);
}

// a robot at 45° into a wall keeps its speed along it less 0.07 × its speed into it
TEST(ContactClamp, RobotSlidesAlongAWallWithTheStaticFriction) {
  const TaskDefinition task = testing::make_task(1, 10, 0.66);
  const StaticGeometry g(task);
  const ContactModel model = argos_contacts();
  const double a = g.arena().apothem();
  const Vec2 n = g.arena().normal(0);
  const Vec2 t{-n.y, n.x};
  const Vec2 p = n * (a - model.radius);  // touching wall 0 at the contact radius
  std::vector<Pose> poses{{p.x, p.y, 0}};
  const double into = 0.12 / std::sqrt(2.0), along = 0.12 / std::sqrt(2.0);
  std::vector<Vec2> v{n * into + t * along};
  clamp_velocities(g, poses, v, {}, kDt, 8, model);
  EXPECT_NEAR(dot(v[0], n), 0, 1e-9);
  EXPECT_NEAR(dot(v[0], t), along - kStaticMu * into, 1e-9);
}

}  // namespace
}  // namespace automode
