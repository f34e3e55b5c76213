#include "simulation/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "simulation/epuck_geometry.h"
#include "core/fsm/fsm_reader.h"
#include "simulation/evaluation.h"
#include "simulation/pseudo_reality.h"
#include "test_worlds.h"

namespace automode {
namespace {

using testing::make_task;

SimulationOptions noise_free(std::vector<Pose> poses) {
  SimulationOptions o;
  o.sensor_noise = 0;
  o.wheel_noise_sd = 0;
  o.initial_poses = std::move(poses);
  return o;
}

Design constant(WheelCommand c) {
  return Design::from_function([c](int, const ReferenceModel12&, RandomStream&) { return c; });
}

std::unique_ptr<Simulation> start(const World& w, const Design& d, const SimulationOptions& o, uint64_t seed = 1) {
  auto s = Simulation::create(w, d, seed, o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return std::move(*s);
}

// robot-model.md §13: (0.12, 0.12) for 120 s → 0.12 × 119.9 = 14.388 m, no motion in tick 1
TEST(Simulation, StraightRunWithoutNoiseTravels14388mm) {
  const World world(make_task(1, 120, 8.0));  // apothem ≈ 14.9 m: no wall on the way
  const Design d = constant({0.12, 0.12});
  auto s = start(world, d, noise_free({{-7.0, 0, 0}}));
  s->step();
  EXPECT_DOUBLE_EQ(s->poses()[0].x, -7.0);  // tick 1: the command is still zero
  while (s->step()) {}
  EXPECT_EQ(s->tick(), 1200);
  EXPECT_NEAR(s->poses()[0].x - (-7.0), 14.388, 1e-9);
  EXPECT_NEAR(s->poses()[0].y, 0.0, 1e-12);
}

// (−0.12, 0.12) → ω = 0.24 / 0.053 = 4.528 rad/s, 0.4528 rad per tick
TEST(Simulation, SpinWithoutNoiseTurns04528RadPerTick) {
  const World world(make_task(1, 10, 0.66));
  const Design d = constant({-0.12, 0.12});
  auto s = start(world, d, noise_free({{0, 0, 0}}));
  s->step();
  s->step();
  EXPECT_NEAR(s->poses()[0].theta, 0.24 / 0.053 * 0.1, 1e-12);
  EXPECT_NEAR(s->poses()[0].x, 0.0, 1e-12);
}

TEST(Simulation, WheelCommandsAreClampedToRm1Range) {
  const World world(make_task(1, 10, 8.0));
  const Design d = constant({1.0, 1.0});
  auto s = start(world, d, noise_free({{0, 0, 0}}));
  s->step();
  s->step();
  EXPECT_NEAR(s->poses()[0].x, 0.016, 1e-12);  // 0.16 m/s for 0.1 s
}

// robot-model.md §13: two robots 0.30 m apart, unoccluded, loss 0 → range 23 cm, exact bearing
TEST(Simulation, RabPacketHasGapInCentimetresAndSignedBearing) {
  const World world(make_task(2, 10, 0.66, "", 0.0));
  const Design d = constant({0, 0});
  const double heading = 0.3;
  auto s = start(world, d, noise_free({{0, 0, heading}, {0.3 * std::cos(1.0), 0.3 * std::sin(1.0), 2.0}}));
  s->step();
  const auto packets = s->processing(0).current_packets();
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].sender, 2);
  EXPECT_NEAR(packets[0].range_cm, 23.0, 1e-9);
  EXPECT_NEAR(packets[0].bearing, 1.0 - heading, 1e-12);
  EXPECT_EQ(s->processing(0).neighbours(), 1);
  // and robot 2 sees robot 1 behind-left of its own heading: bearing wraps into (−π, π]
  const auto back = s->processing(1).current_packets();
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].bearing, wrap_signed(1.0 + std::numbers::pi - 2.0), 1e-12);
}

TEST(Simulation, RabRangeIsSevenTenthsOfAMetreAndRobotsOcclude) {
  const World world(make_task(3, 10, 0.66, "", 0.0));
  const Design d = constant({0, 0});
  // robot 3 sits between 1 and 2; robot 2 is 0.69 m from robot 1
  auto s = start(world, d, noise_free({{-0.345, 0, 0}, {0.345, 0, 0}, {0, 0.01, 0}}));
  s->step();
  for (const auto& p : s->processing(0).current_packets()) EXPECT_NE(p.sender, 2) << "robot 3 occludes robot 2";
  EXPECT_EQ(s->processing(0).neighbours(), 1);
  const World apart(make_task(2, 10, 0.66, "", 0.0));
  auto s2 = start(apart, d, noise_free({{-0.36, 0, 0}, {0.36, 0, 0}}));
  s2->step();
  EXPECT_EQ(s2->processing(0).neighbours(), 0);  // 0.72 m > 0.7 m
}

// loss 0.85: about 15 % of in-range packets arrive
TEST(Simulation, RabLossRateIsTheTaskParameter) {
  const World world(make_task(2, 1000, 0.66));
  const Design d = constant({0, 0});
  // not straight ahead: a first packet with bearing exactly 0 is refused (quirk C7)
  auto s = start(world, d, noise_free({{-0.1, 0, 0}, {0.1, 0.05, 0}}), 7);
  int received = 0, ticks = 0;
  while (s->step()) {
    received += s->processing(0).neighbours();
    ++ticks;
  }
  const double rate = static_cast<double>(received) / ticks;
  EXPECT_NEAR(rate, 0.15, 0.015);  // 10 000 Bernoulli draws: sd 0.0036
}

// proximity reading of a neighbour straight at the 90° sensor, d = gap from the ray origin
TEST(Simulation, ProximityReadsTheArgosCurveAtKnownDistances) {
  const World world(make_task(2, 10, 0.66));
  const Design d = constant({0, 0});
  for (double gap : {0.0, 0.01, 0.02, 0.03, 0.05}) {
    const double y = epuck::kProxRingRadius + gap + epuck::kRadius;
    auto s = start(world, d, noise_free({{0, 0, 0}, {0, y, 0}}));
    s->step();
    const double expected = std::clamp(298.701 * gap * gap - 36.8961 * gap + 1.08212, 0.0, 1.0);
    EXPECT_NEAR(s->readings(0).proximity[2], gap < 0.048 ? expected : 0.0, 1e-9) << "gap " << gap;
    EXPECT_DOUBLE_EQ(s->readings(0).proximity[6], 0.0);
  }
}

// A ray that starts inside a body does not see it, as ARGoS's Chipmunk segment queries (a departure
// from robot-model.md §5.2's d = 0; docs/decisions.md): the ring is at 0.036 m, so a neighbour
// 0.5 mm away hides from the ray pointing at it, and one 1.5 mm away saturates it
TEST(Simulation, RayStartingInsideATouchingNeighbourDoesNotSeeIt) {
  const World world(make_task(2, 10, 0.66));
  const Design d = constant({0, 0});
  auto touching = start(world, d, noise_free({{0, 0, 0}, {0, 0.0705, 0}}));
  touching->step();
  EXPECT_DOUBLE_EQ(touching->readings(0).proximity[2], 0.0);
  auto near = start(world, d, noise_free({{0, 0, 0}, {0, 0.0715, 0}}));
  near->step();
  EXPECT_DOUBLE_EQ(near->readings(0).proximity[2], 1.0);
}

TEST(Simulation, RayStartingInsideAWallDoesNotSeeIt) {
  const World world(make_task(1, 10, 0.66));
  const Design d = constant({0, 0});
  const double a = world.geometry.arena().apothem();
  const Vec2 n = world.geometry.arena().normal(3);  // the side straight ahead of a robot facing +y
  const double facing = std::atan2(n.y, n.x) - std::numbers::pi / 2;  // sensor 2 (90°) towards the wall
  for (const auto& [clearance, reading] : {std::pair{0.0005, 0.0}, std::pair{0.0015, 1.0}}) {
    const Vec2 p = n * (a - epuck::kRadius - clearance);
    auto s = start(world, d, noise_free({{p.x, p.y, facing}}));
    s->step();
    EXPECT_DOUBLE_EQ(s->readings(0).proximity[2], reading) << "clearance " << clearance;
  }
}

// ARGoS's e-pucks push each other: equal force-limited drives, so a robot driving into a stopped
// one moves it at half its speed (docs/decisions.md, "Contacts as ARGoS makes them")
TEST(Simulation, RobotDrivingIntoAStoppedOnePushesItAtHalfSpeed) {
  const World world(make_task(2, 10, 0.66));
  const Design d = Design::from_function([](int robot, const ReferenceModel12&, RandomStream&) {
    return robot == 0 ? WheelCommand{0.12, 0.12} : WheelCommand{0, 0};
  });
  auto s = start(world, d, noise_free({{-0.2, 0, 0}, {-0.2 + 0.0705, 0, 0}}));
  for (int t = 0; t < 5; ++t) s->step();
  const double x0 = s->poses()[1].x;
  for (int t = 0; t < 20; ++t) s->step();
  EXPECT_NEAR((s->poses()[1].x - x0) / 2.0, 0.06, 0.003);  // m/s over 20 ticks
  EXPECT_LT(s->poses()[1].x - s->poses()[0].x, 0.07);     // still in contact
  EXPECT_NEAR(s->poses()[1].y, 0, 1e-9);
}

TEST(Simulation, GroundSensorsReadPatchesAheadOfTheCentre) {
  const std::string patch = R"("patches": [{"shape": "rectangle", "center": [0.03, 0.5], "size": [0.01, 1.0], "yaw_deg": 0, "color": "black"}])";
  const World world(make_task(1, 10, 0.66, patch));
  const Design d = constant({0, 0});
  auto s = start(world, d, noise_free({{0, 0.5, 0}}));  // sensors at x = 0.03: on the strip
  s->step();
  for (double g : s->readings(0).ground) EXPECT_DOUBLE_EQ(g, 0.0);
  auto s2 = start(world, d, noise_free({{0, 0.5, std::numbers::pi}}));  // facing away: gray
  s2->step();
  for (double g : s2->readings(0).ground) EXPECT_NEAR(g, kLuminanceGray, 1e-12);
}

TEST(Simulation, LightIsShadedByAnotherRobot) {
  // a low light inside the arena, straight ahead of robot 1: sensor 0 (17°) reads
  // f·(1 − 2·17/180) with f = exp(−2·0.304/2) ≈ 0.738, ≈ 0.60
  const std::string light = R"("lights": [{"position": [0, 1.1, 0.05], "intensity": 2}])";
  const World world(make_task(2, 10, 0.66, light));
  const Design d = constant({0, 0});
  auto lit = start(world, d, noise_free({{0, 0.8, std::numbers::pi / 2}, {0.5, 0, 0}}));
  lit->step();
  const double f = std::exp(-std::sqrt(0.3 * 0.3 + 0.05 * 0.05));
  EXPECT_NEAR(lit->readings(0).light[0], f * (1 - 2 * kSensorAngles[0] / std::numbers::pi), 1e-9);
  auto shaded = start(world, d, noise_free({{0, 0.8, std::numbers::pi / 2}, {0, 0.9, 0}}));
  shaded->step();
  for (double l : shaded->readings(0).light) EXPECT_DOUBLE_EQ(l, 0.0);
  SimulationOptions through = noise_free({{0, 0.8, std::numbers::pi / 2}, {0, 0.9, 0}});
  through.light_occluded_by_robots = false;
  auto seen = start(world, d, through);
  seen->step();
  EXPECT_GT(seen->readings(0).light[0], 0.5);
}

TEST(Simulation, NoiseIsUniformAndClippedOnEmptyReadings) {
  const World world(make_task(1, 100, 0.66));
  const Design d = constant({0, 0});
  SimulationOptions o;
  o.initial_poses = {{0, 0, 0}};
  auto s = start(world, d, o);
  int zeros = 0, total = 0;
  double max_reading = 0;
  while (s->step())
    for (double p : s->readings(0).proximity) {
      zeros += p == 0.0;
      max_reading = std::max(max_reading, p);
      ++total;
    }
  EXPECT_NEAR(static_cast<double>(zeros) / total, 0.5, 0.03);  // max(0, U(−0.05, 0.05))
  EXPECT_LE(max_reading, 0.05);
}

TEST(Simulation, RobotsNeverPassThroughWallsOrEachOther) {
  const World world(make_task(2, 60, 0.66));
  const Design d = constant({0.12, 0.12});
  // both drive head-on into each other, then slide until the wall
  auto s = start(world, d, noise_free({{-0.3, 0, 0}, {0.3, 0, std::numbers::pi}}));
  while (s->step()) {}
  const PenetrationStats p = s->penetration();
  EXPECT_LE(p.max_robot_robot, kRobotRobotBound);
  EXPECT_LE(p.max_robot_static, kRobotStaticBound);
  for (const Pose& q : s->poses()) EXPECT_TRUE(world.geometry.arena().contains({q.x, q.y}));
}

TEST(Simulation, PlacementFailsWithAClearMessageWhenTheArenaIsFull) {
  // a dodecagon of side 0.1 m (0.11 m²) cannot hold 30 e-pucks (0.0038 m² each, far from dense packing)
  const World world(make_task(30, 10, 0.1));
  auto s = Simulation::create(world, constant({0, 0}), 1);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("placement failed: robot "), std::string::npos) << s.error().message;
}

TEST(Simulation, PlacementKeepsRobotsApartAndInside) {
  const World world(testing::builtin("sca"));
  auto s = Simulation::create(world, constant({0, 0}), 42);
  ASSERT_TRUE(s.ok());
  const auto poses = (*s)->poses();
  for (size_t i = 0; i < poses.size(); ++i) {
    const Vec2 p{poses[i].x, poses[i].y};
    EXPECT_LE(length(p), 1.2 + 1e-12);
    EXPECT_GE(world.geometry.static_distance(p), epuck::kRadius);
    for (size_t j = i + 1; j < poses.size(); ++j)
      EXPECT_GE(length(p - Vec2{poses[j].x, poses[j].y}), 2 * epuck::kRadius);
  }
}

// objective_now(): the live F (count in the central disc at the last tick), finish's value after T
TEST(Simulation, ObjectiveNowFollowsTheRunAndEndsAtTheFinalScore) {
  const World world(make_task(1, 3, 0.66));  // 30 ticks, F = robots in the disc r 0.3 at the end
  const Design d = constant({0.12, 0.12});
  auto s = start(world, d, noise_free({{0.2, 0, 0}}));  // drives out of the disc along +x
  EXPECT_DOUBLE_EQ(s->objective_now().value, 0);        // nothing observed yet
  s->step();
  s->step();
  EXPECT_DOUBLE_EQ(s->objective_now().value, 1);  // x = 0.212: still inside
  while (s->step()) {}
  EXPECT_GT(s->poses()[0].x, 0.3);
  const double now = s->objective_now().value;
  EXPECT_DOUBLE_EQ(now, 0);
  EXPECT_DOUBLE_EQ(now, s->finish_objective().value);
}

// Sensors the controller does not read are skipped (docs/decisions.md, "Sensors nobody reads"):
// the run must be the one a full sensing gives, pose for pose and state for state.
uint64_t hash_of(const World& w, const std::string& fsm, uint64_t seed, SimulationOptions o) {
  auto r = read_fsm(fsm);
  EXPECT_TRUE(r.ok()) << fsm;
  const Design d = Design::from_fsm(r->fsm);
  auto e = evaluate_run(w, d, seed, o);
  EXPECT_TRUE(e.ok());
  return e.ok() ? e->state_hash : 0;
}

const std::vector<std::string> kNeedsFsms = {
    // F4: every sensor, each read by some states only
    "--nstates 4 --s0 0 --rwm0 20 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 3 --p0x1 3 --w0x1 2.5 --s1 1 "
    "--n1 1 --n1x0 0 --c1x0 5 --p1x0 0.02 --s2 4 --att2 3 --n2 1 --n2x0 2 --c2x0 4 --p2x0 2 --w2x0 5 --s3 3 --n3 2 "
    "--n3x0 1 --c3x0 0 --p3x0 1 --n3x1 0 --c3x1 2 --p3x1 0.5",
    // neighbour count without any RAB vector: packets for the robots testing it only
    "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 2 --w0x0 3 --s1 0 --rwm1 5 --n1 1 --n1x0 0 --c1x0 4 --p1x0 2 --w1x0 3",
    // phototaxis and stop by chance: light for some robots, no RAB, no ground
    "--nstates 2 --s0 2 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.05 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 0.1",
    // repulsion and a gray-floor exit: RAB vector and ground on every tick
    "--nstates 2 --s0 5 --rep0 3 --n0 1 --n0x0 0 --c0x0 1 --p0x0 0.3 --s1 3 --n1 1 --n1x0 0 --c1x0 2 --p1x0 0.2",
    // stop forever: no sensor at all
    "--nstates 1 --s0 1",
};

TEST(Simulation, SkippingUnreadSensorsLeavesEveryRunAsFullSensingHasIt) {
  for (const char* task : {"aac", "sca", "foraging"}) {
    const World w(testing::builtin(task));
    for (const std::string& fsm : kNeedsFsms) {
      SimulationOptions lazy, full;
      full.sense_unread = true;
      EXPECT_EQ(hash_of(w, fsm, 3, lazy), hash_of(w, fsm, 3, full)) << task << ": " << fsm;
    }
  }
}

TEST(Simulation, SkippingUnreadSensorsHoldsWithRabNoiseAndAPreRun) {
  const World w(testing::builtin("aac"));
  auto pseudo = pseudo_reality_options(default_pseudo_reality(), w.task);
  ASSERT_TRUE(pseudo.ok());
  ASSERT_GT(pseudo->perturbation.warmup_ticks, 0);  // the pre-run reads other sensors than the design
  SimulationOptions noisy;
  noisy.rab_range_noise_cm = 2;
  noisy.rab_bearing_noise_rad = 0.1;
  for (SimulationOptions lazy : {*pseudo, noisy}) {
    SimulationOptions full = lazy;
    full.sense_unread = true;
    for (const std::string& fsm : kNeedsFsms)
      EXPECT_EQ(hash_of(w, fsm, 5, lazy), hash_of(w, fsm, 5, full)) << fsm;
  }
}

TEST(Simulation, SensingEverythingShowsReadingsTheControllerDoesNotRead) {
  const World w(make_task(1, 2, 0.66, R"("lights": [{"position": [0, 0.5, 0.3], "intensity": 2}])"));
  auto r = read_fsm("--nstates 1 --s0 1");  // stop reads nothing
  ASSERT_TRUE(r.ok());
  const Design stop = Design::from_fsm(r->fsm);
  SimulationOptions o = noise_free({{0, 0, std::numbers::pi / 2}});
  auto lazy = start(w, stop, o);
  o.sense_unread = true;
  auto full = start(w, stop, o);
  lazy->step();
  full->step();
  double lazy_sum = 0, full_sum = 0;
  for (int k = 0; k < 8; ++k) {
    lazy_sum += lazy->readings(0).light[k];
    full_sum += full->readings(0).light[k];
  }
  EXPECT_EQ(lazy_sum, 0);
  EXPECT_GT(full_sum, 0);
}

}  // namespace
}  // namespace automode
