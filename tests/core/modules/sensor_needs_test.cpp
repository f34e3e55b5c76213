#include "core/modules/sensor_needs.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/pfsm_executor.h"

namespace automode {
namespace {

// Each robot's RM1.2 is fed 12 ticks of random readings; `b` differs from `a` only in the inputs
// whose need bit is NOT in `kept`. A module that reads only `kept` must act the same on both.
struct Pair {
  ReferenceModel12 a, b;
};

Pair fed(unsigned kept, uint64_t seed) {
  RandomStream rng(seed, StreamKind::Measure, 1);
  Pair p;
  p.a.reset(1);
  p.b.reset(1);
  for (int tick = 0; tick < 12; ++tick) {
    RawReadings ra, rb;
    std::vector<RabPacket> pa, pb;
    for (int k = 0; k < 8; ++k) {
      ra.proximity[k] = rng.uniform() * rng.uniform();
      ra.light[k] = rng.uniform();
      rb.proximity[k] = kept & kNeedProximity ? ra.proximity[k] : rng.uniform();
      rb.light[k] = kept & kNeedLight ? ra.light[k] : rng.uniform();
    }
    const double black = static_cast<double>(seed % 3) / 2;  // mostly white, mixed, mostly black
    for (int k = 0; k < 3; ++k) {
      ra.ground[k] = rng.bernoulli(black) ? 0.0 : 1.0;
      rb.ground[k] = kept & kNeedGround ? ra.ground[k] : (rng.bernoulli(black) ? 0.0 : 1.0);
    }
    const bool rab_kept = kept & (kNeedRabVector | kNeedNeighbours);
    for (uint8_t s = 2; s <= 9; ++s) {
      if (rng.bernoulli(0.5)) pa.push_back({s, 100 * rng.uniform(), 3 * rng.uniform() - 1.5});
      if (!rab_kept && rng.bernoulli(0.5)) pb.push_back({s, 100 * rng.uniform(), 3 * rng.uniform() - 1.5});
    }
    if (rab_kept) pb = pa;
    ra.packets = pa;
    rb.packets = pb;
    p.a.update(ra);
    p.b.update(rb);
  }
  return p;
}

TEST(SensorNeeds, EveryBehaviourActsTheSameWhenOnlyWhatItDoesNotReadDiffers) {
  for (int b = kExploration; b <= kRepulsion; ++b) {
    const unsigned kept = behaviour_needs(b);
    for (uint64_t seed = 1; seed <= 200; ++seed) {
      Pair p = fed(kept, seed);
      RandomStream ca(seed, StreamKind::Control, 1), cb = ca;
      ExplorationState ea, eb;
      WheelCommand wa, wb;
      switch (b) {
        case kExploration: wa = exploration_step(ea, 20, p.a, ca); wb = exploration_step(eb, 20, p.b, cb); break;
        case kStop: wa = wb = {0, 0}; break;
        case kPhototaxis: wa = phototaxis_step(p.a, 1); wb = phototaxis_step(p.b, 1); break;
        case kAntiPhototaxis: wa = phototaxis_step(p.a, -1); wb = phototaxis_step(p.b, -1); break;
        case kAttraction: wa = attraction_step(p.a, 5); wb = attraction_step(p.b, 5); break;
        case kRepulsion: wa = repulsion_step(p.a, 5); wb = repulsion_step(p.b, 5); break;
      }
      ASSERT_EQ(wa, wb) << "behaviour " << b << " seed " << seed;
      ASSERT_EQ(ca.next(), cb.next()) << "behaviour " << b << " seed " << seed;
    }
  }
}

TEST(SensorNeeds, EveryConditionFiresTheSameWhenOnlyWhatItDoesNotReadDiffers) {
  const ConditionParams params{0.5, 3, 2.0};
  for (int c = kBlackFloor; c <= kFixedProbability; ++c) {
    for (uint64_t seed = 1; seed <= 200; ++seed) {
      Pair p = fed(condition_needs(c), seed);
      RandomStream ca(seed, StreamKind::Control, 1), cb = ca;
      ASSERT_EQ(condition_fires(c, params, p.a, ca), condition_fires(c, params, p.b, cb)) << "condition " << c;
      ASSERT_EQ(ca.next(), cb.next());
    }
  }
}

TEST(SensorNeeds, TheTestsAboveCanTellAReaderFromANonReader) {
  // guard: with nothing kept, attraction and phototaxis do see the difference on some seed
  int attraction_differs = 0, phototaxis_differs = 0, floor_differs = 0;
  const ConditionParams params{1.0, 3, 2.0};
  for (uint64_t seed = 1; seed <= 50; ++seed) {
    Pair p = fed(kNeedProximity, seed);
    attraction_differs += !(attraction_step(p.a, 5) == attraction_step(p.b, 5));
    phototaxis_differs += !(phototaxis_step(p.a, 1) == phototaxis_step(p.b, 1));
    RandomStream ca(seed, StreamKind::Control, 1), cb = ca;
    floor_differs += condition_fires(kBlackFloor, params, p.a, ca) != condition_fires(kBlackFloor, params, p.b, cb);
  }
  EXPECT_GT(attraction_differs, 0);
  EXPECT_GT(phototaxis_differs, 0);
  EXPECT_GT(floor_differs, 0);
}

TEST(SensorNeeds, TheExecutorNeedsItsBehaviourAndItsConditionsExceptOnEntry) {
  // state 0: anti-phototaxis, leaving on black floor; state 1: stop, leaving on neighbour count
  auto r = read_fsm("--nstates 2 --s0 3 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 1 --n1x0 0 --c1x0 3 --p1x0 3 --w1x0 1");
  ASSERT_TRUE(r.ok());
  const CompiledPfsm fsm = CompiledPfsm::compile(r->fsm);
  EXPECT_EQ(fsm.needs, kNeedLight | kNeedProximity | kNeedGround | kNeedNeighbours);
  PfsmExecutor e;
  e.reset(&fsm);
  EXPECT_EQ(e.needs(), kNeedLight | kNeedProximity);  // entry step: no transition is tested
  ReferenceModel12 rm;
  rm.reset(1);
  RandomStream control(1, StreamKind::Control, 1);
  e.step(rm, control);
  EXPECT_EQ(e.needs(), kNeedLight | kNeedProximity | kNeedGround);
}

}  // namespace
}  // namespace automode
