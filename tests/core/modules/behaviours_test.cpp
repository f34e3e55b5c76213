#include "core/modules/behaviours.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace automode {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kV = 0.12;
const WheelCommand kStraight{kV, kV};
const WheelCommand kSpinLeft{-kV, kV};
const WheelCommand kSpinRight{kV, -kV};

struct Sensors {
  std::array<double, 8> prox{};
  std::array<double, 8> light{};
  std::vector<RabPacket> packets;
};

ReferenceModel12 model(const Sensors& s) {
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.proximity = s.prox;
  r.light = s.light;
  r.ground = {0.5, 0.5, 0.5};
  r.packets = s.packets;
  rm.update(r);
  return rm;
}

Sensors prox_at(int sensor, double value) {
  Sensors s;
  s.prox[sensor] = value;
  return s;
}

void expect_command(WheelCommand w, double left, double right, double tol = 1e-9) {
  EXPECT_NEAR(w.left, left, tol);
  EXPECT_NEAR(w.right, right, tol);
}

// ---- Exploration (modules-and-fsm.md §2.1) ------------------------------------------------------

// the number of spin steps that follow the trigger step, and the spin command they used
int turn_length(ExplorationState& st, int r, const ReferenceModel12& free_space, RandomStream& control,
                WheelCommand* spin) {
  int steps = 0;
  for (int i = 0; i < 1000; ++i) {
    const WheelCommand w = exploration_step(st, r, free_space, control);
    if (w == kStraight) break;
    if (spin) *spin = w;
    ++steps;
  }
  return steps;
}

TEST(Exploration, GoesStraightInFreeSpaceWithoutDraws) {
  const ReferenceModel12 rm = model({});
  RandomStream control(11, StreamKind::Control, 1), twin(11, StreamKind::Control, 1);
  ExplorationState st;
  for (int i = 0; i < 500; ++i) EXPECT_EQ(exploration_step(st, 50, rm, control), kStraight);
  EXPECT_EQ(control.next(), twin.next());  // no random turn in free space
}

TEST(Exploration, ObstacleOnTheRightTurnsLeftFromNextStep) {
  const ReferenceModel12 obstacle = model(prox_at(7, 0.5));  // 343° (−17°): on the right
  const ReferenceModel12 free_space = model({});
  RandomStream control(5, StreamKind::Control, 1);
  ExplorationState st;
  // this step still goes straight
  EXPECT_EQ(exploration_step(st, 1, obstacle, control), kStraight);
  // r = 1: k = floor(u·1) = 0, so one spin step, left = (−vmax, +vmax)
  EXPECT_EQ(exploration_step(st, 1, free_space, control), kSpinLeft);
  EXPECT_EQ(exploration_step(st, 1, free_space, control), kStraight);
}

TEST(Exploration, ObstacleOnTheLeftTurnsRight) {
  const ReferenceModel12 obstacle = model(prox_at(0, 0.5));  // 17°: on the left
  const ReferenceModel12 free_space = model({});
  RandomStream control(5, StreamKind::Control, 1);
  ExplorationState st;
  EXPECT_EQ(exploration_step(st, 1, obstacle, control), kStraight);
  EXPECT_EQ(exploration_step(st, 1, free_space, control), kSpinRight);
  EXPECT_EQ(exploration_step(st, 1, free_space, control), kStraight);
}

TEST(Exploration, TurnLengthIsMaxOneKWithKDrawnFromControl) {
  const ReferenceModel12 obstacle = model(prox_at(6, 0.4));  // 310°: right
  const ReferenceModel12 free_space = model({});
  const int r = 50;
  bool saw_long = false;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    RandomStream control(seed, StreamKind::Control, 2), twin(seed, StreamKind::Control, 2);
    // k = floor(u·r), u = the stream's next uniform
    const int k = static_cast<int>(std::floor(twin.uniform() * r));
    saw_long = saw_long || k > 1;
    ExplorationState st;
    ASSERT_EQ(exploration_step(st, r, obstacle, control), kStraight);
    WheelCommand spin{};
    EXPECT_EQ(turn_length(st, r, free_space, control, &spin), std::max(1, k)) << "seed " << seed;
    EXPECT_EQ(spin, kSpinLeft);
    EXPECT_EQ(control.next(), twin.next()) << "exactly one draw per turn";
  }
  EXPECT_TRUE(saw_long);  // the seeds exercise turns longer than one step
}

TEST(Exploration, RwmOneAlwaysGivesOneStepTurns) {
  const ReferenceModel12 obstacle = model(prox_at(1, 0.8));  // 50°
  const ReferenceModel12 free_space = model({});
  RandomStream control(99, StreamKind::Control, 3);
  for (int trial = 0; trial < 100; ++trial) {
    ExplorationState st;
    ASSERT_EQ(exploration_step(st, 1, obstacle, control), kStraight);
    EXPECT_EQ(turn_length(st, 1, free_space, control, nullptr), 1);
  }
}

TEST(Exploration, RwmZeroGivesOneStepTurns) {
  // r = 0 gives k = 0 (modules-and-fsm.md §2.1), so a one-step turn (§5.3: rwm = 0 of the visualisation tool)
  const ReferenceModel12 obstacle = model(prox_at(7, 0.8));
  const ReferenceModel12 free_space = model({});
  RandomStream control(98, StreamKind::Control, 3);
  for (int trial = 0; trial < 20; ++trial) {
    ExplorationState st;
    ASSERT_EQ(exploration_step(st, 0, obstacle, control), kStraight);
    EXPECT_EQ(turn_length(st, 0, free_space, control, nullptr), 1);
  }
}

TEST(Exploration, ObstacleDuringTurnDoesNotRestartIt) {
  const ReferenceModel12 obstacle = model(prox_at(7, 0.5));
  RandomStream control(5, StreamKind::Control, 1), twin(5, StreamKind::Control, 1);
  ExplorationState st;
  ASSERT_EQ(exploration_step(st, 1, obstacle, control), kStraight);
  EXPECT_EQ(exploration_step(st, 1, obstacle, control), kSpinLeft);
  // back to WALK: this step goes straight and triggers a new turn with a new draw
  EXPECT_EQ(exploration_step(st, 1, obstacle, control), kStraight);
  twin.uniform();
  twin.uniform();
  EXPECT_EQ(control.next(), twin.next());
}

TEST(Exploration, ObstacleBehindDoesNotTrigger) {
  RandomStream control(5, StreamKind::Control, 1), twin(5, StreamKind::Control, 1);
  for (int sensor : {3, 4}) {  // 150°, 210°: |angle| > 90°
    const ReferenceModel12 behind = model(prox_at(sensor, 1.0));
    ExplorationState st;
    for (int i = 0; i < 5; ++i) EXPECT_EQ(exploration_step(st, 50, behind, control), kStraight);
  }
  EXPECT_EQ(control.next(), twin.next());
}

TEST(Exploration, SideObstacleAtNinetyDegreesTriggers) {
  // the front half-plane bounds ±90° are included
  const ReferenceModel12 side = model(prox_at(2, 0.5));
  const ReferenceModel12 free_space = model({});
  RandomStream control(5, StreamKind::Control, 1);
  ExplorationState st;
  EXPECT_EQ(exploration_step(st, 1, side, control), kStraight);
  EXPECT_EQ(exploration_step(st, 1, free_space, control), kSpinRight);
}

TEST(Exploration, WeakProximityDoesNotTrigger) {
  const ReferenceModel12 free_space = model({});
  RandomStream control(5, StreamKind::Control, 1);
  {
    ExplorationState st;
    const ReferenceModel12 weak = model(prox_at(0, 0.09));  // |P| = 0.09 < 0.1
    EXPECT_EQ(exploration_step(st, 1, weak, control), kStraight);
    EXPECT_EQ(exploration_step(st, 1, free_space, control), kStraight);
  }
  {
    ExplorationState st;
    const ReferenceModel12 enough = model(prox_at(0, 0.11));  // |P| = 0.11 ≥ 0.1
    EXPECT_EQ(exploration_step(st, 1, enough, control), kStraight);
    EXPECT_EQ(exploration_step(st, 1, free_space, control), kSpinRight);
  }
}

// ---- Stop (§2.2) -------------------------------------------------------------------------------
// Stop has no step function of its own; PfsmExecutor commands (0, 0) (tested in pfsm_executor_test).

// ---- Phototaxis and anti-phototaxis (§2.3) -----------------------------------------------------

TEST(Phototaxis, NoLightNoObstacleGoesStraight) {
  expect_command(phototaxis_step(model({}), +1), kV, kV);
  expect_command(phototaxis_step(model({}), -1), kV, kV);
}

TEST(Phototaxis, LightBelowThresholdIsIgnored) {
  Sensors s;
  s.light[2] = 0.19;
  expect_command(phototaxis_step(model(s), +1), kV, kV);
}

TEST(Phototaxis, TurnsTowardsTheLight) {
  Sensors s;
  s.light[2] = 0.5;  // L = u(90°): W = (cos 90°·vmax, vmax) = (0, 0.12)
  expect_command(phototaxis_step(model(s), +1), 0.0, kV);
  s.light = {};
  s.light[5] = 0.5;  // L = u(−90°): (0.12, 0)
  expect_command(phototaxis_step(model(s), +1), kV, 0.0, 1e-3);
}

TEST(Phototaxis, LightMagnitudeIsBinary) {
  Sensors s;
  s.light[1] = 0.25;  // v = u(50°): left = cos 50° = 0.64279 → 0.07713
  expect_command(phototaxis_step(model(s), +1), 0.07713, kV, 1e-4);
  s.light[1] = 1.0;
  expect_command(phototaxis_step(model(s), +1), 0.07713, kV, 1e-4);
}

TEST(Phototaxis, ObstacleWeightFive) {
  // light at 90° (L = (0, 1)) and an obstacle reading p at 90°: v = (0, 1 − 5p)
  Sensors s;
  s.light[2] = 0.5;
  s.prox[2] = 0.17;  // v = (0, 0.15): left, (0, 0.12)
  expect_command(phototaxis_step(model(s), +1), 0.0, kV);
  s.prox[2] = 0.19;  // v = (0, 0.05): weak → straight
  expect_command(phototaxis_step(model(s), +1), kV, kV);
  s.prox[2] = 0.23;  // v = (0, −0.15): right, (0.12, 0)
  expect_command(phototaxis_step(model(s), +1), kV, 0.0);
  // together these hold only for a weight in (4.78, 5.26)
}

TEST(Phototaxis, ObstacleAndLightHandValue) {
  // L = (0, 1); P = 0.2·u(17°) = (0.19126, 0.05847); v = L − 5P = (−0.95630, 0.70763)
  // θ = 143.5°, left: left = cos θ = −0.95630 / 1.18965 = −0.80385 → −0.09646
  Sensors s;
  s.light[2] = 0.5;
  s.prox[0] = 0.2;
  expect_command(phototaxis_step(model(s), +1), -0.09646, kV, 1e-4);
}

TEST(AntiPhototaxis, TurnsAwayFromTheLight) {
  Sensors s;
  s.light[2] = 0.5;  // v = −u(90°) = (0, −1): (0.12, 0)
  expect_command(phototaxis_step(model(s), -1), kV, 0.0);
  s.light = {};
  s.light[5] = 0.5;  // light at −90°: v = (0, 1), (0, 0.12)
  expect_command(phototaxis_step(model(s), -1), 0.0, kV, 1e-3);
}

TEST(AntiPhototaxis, ObstacleWeightFive) {
  // light at −90°: −L = (0, 1); obstacle at 90°: v = (0, 1 − 5p)
  Sensors s;
  s.light[5] = 0.5;
  s.prox[2] = 0.17;
  expect_command(phototaxis_step(model(s), -1), 0.0, kV, 1e-3);
  s.prox[2] = 0.19;
  expect_command(phototaxis_step(model(s), -1), kV, kV);
  s.prox[2] = 0.23;
  expect_command(phototaxis_step(model(s), -1), kV, 0.0, 1e-3);
}

// ---- Attraction (§2.4) ---------------------------------------------------------------------

TEST(Attraction, NoNeighbourNoObstacleGoesStraight) { expect_command(attraction_step(model({}), 3), kV, kV); }

TEST(Attraction, TowardsNeighbour) {
  Sensors s;
  s.packets = {{2, 0, kPi / 2}};  // rab(1) = 1/(1+0)·u(90°): (0, 0.12)
  expect_command(attraction_step(model(s), 1), 0.0, kV);
  s.packets = {{2, 0, -kPi / 4}};  // 45° right: (0.12, cos 45°·0.12 = 0.08485)
  expect_command(attraction_step(model(s), 1), kV, 0.08485, 1e-5);
}

TEST(Attraction, GainScalesRabOnce) {
  // one neighbour 30 cm away at 90°: rab(α) = α/31
  Sensors s;
  s.packets = {{2, 30, kPi / 2}};
  expect_command(attraction_step(model(s), 3), kV, kV);   // 3/31 = 0.0968 < 0.1: straight
  expect_command(attraction_step(model(s), 4), 0.0, kV);  // 4/31 = 0.129: towards it
}

TEST(Attraction, ObstacleWeightSix) {
  // neighbour at 90° with range 0 and α = 1: A = (0, 1); obstacle p at 90°: v = (0, 1 − 6p)
  Sensors s;
  s.packets = {{2, 0, kPi / 2}};
  s.prox[2] = 0.14;  // (0, 0.16): left
  expect_command(attraction_step(model(s), 1), 0.0, kV);
  s.prox[2] = 0.16;  // (0, 0.04): weak → straight (weight 5 would give 0.2: left)
  expect_command(attraction_step(model(s), 1), kV, kV);
  s.prox[2] = 0.19;  // (0, −0.14): right (weight 5 would give 0.05: straight)
  expect_command(attraction_step(model(s), 1), kV, 0.0);
  // together these hold only for a weight in (5.79, 6.43)
}

// ---- Repulsion (§2.5) ----------------------------------------------------------------------

TEST(Repulsion, NoNeighbourNoObstacleGoesStraight) { expect_command(repulsion_step(model({}), 2), kV, kV); }

TEST(Repulsion, AwayFromNeighbour) {
  Sensors s;
  s.packets = {{2, 0, kPi / 2}};  // v = −1·rab(1) = (0, −1): (0.12, 0)
  expect_command(repulsion_step(model(s), 1), kV, 0.0);
}

TEST(Repulsion, NeighbourTermGrowsWithRhoSquared) {
  // one neighbour 30 cm away at 90°: v = −ρ·(ρ/31)·u(90°) = −ρ²/31·u(90°)  (quirk C13)
  Sensors s;
  s.packets = {{2, 30, kPi / 2}};
  expect_command(repulsion_step(model(s), 1), kV, kV);   // 1/31 = 0.032: weak, straight
  expect_command(repulsion_step(model(s), 2), kV, 0.0);  // 4/31 = 0.129: away (ρ/31 = 0.065 would be weak)
  // 4 cm gap: ρ = 1 gives 1/5 = 0.2 (away), checks the sign of the single-factor case
  s.packets = {{2, 4, kPi / 2}};
  expect_command(repulsion_step(model(s), 1), kV, 0.0);
}

TEST(Repulsion, RhoSquaredAgainstObstacleWeightFive) {
  // neighbour at −90° with range 9 (1/10 per unit of ρ) → −ρ·rab(ρ) = (0, ρ²/10);
  // obstacle at 90° with p = 0.11: −5P = (0, −0.55); v = (0, ρ²/10 − 0.55)
  Sensors s;
  s.packets = {{2, 9, -kPi / 2}};
  s.prox[2] = 0.11;
  expect_command(repulsion_step(model(s), 1), kV, 0.0, 1e-3);  // −0.45: right
  expect_command(repulsion_step(model(s), 2), kV, 0.0, 1e-3);  // −0.15: right
  expect_command(repulsion_step(model(s), 3), 0.0, kV, 1e-3);  // +0.35: left
  // with a single factor ρ = 3 would give 0.3 − 0.55 = −0.25 (right)
}

}  // namespace
}  // namespace automode
