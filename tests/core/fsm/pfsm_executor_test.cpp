#include "core/fsm/pfsm_executor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/fsm/fsm_reader.h"

namespace automode {
namespace {

constexpr double kV = 0.12;
const WheelCommand kStraight{kV, kV};
const WheelCommand kStopped{0, 0};

CompiledPfsm compile_string(const std::string& text) {
  auto r = read_fsm(text);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? CompiledPfsm::compile(r->fsm) : CompiledPfsm{};
}

ReferenceModel12 free_space() {
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.ground = {0.5, 0.5, 0.5};
  rm.update(r);
  return rm;
}

ReferenceModel12 obstacle_on_right() {
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.ground = {0.5, 0.5, 0.5};
  r.proximity[7] = 0.5;  // 343°
  rm.update(r);
  return rm;
}

TEST(PfsmExecutor, StartsInStateZero) {
  const CompiledPfsm c = compile_string("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 0 --rwm1 5");
  PfsmExecutor ex;
  ex.reset(&c);
  EXPECT_EQ(ex.state(), 0);
}

TEST(PfsmExecutor, NoTransitionOnTheEntryStep) {
  // state 0 Stop → state 1 Exploration on FixedProbability β = 1
  const CompiledPfsm c = compile_string("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 0 --rwm1 5");
  const ReferenceModel12 rm = free_space();
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(3, StreamKind::Control, 1), twin(3, StreamKind::Control, 1);
  // step 1: Stop acts, the edge is not tested (no draw)
  EXPECT_EQ(ex.step(rm, control), kStopped);
  EXPECT_EQ(ex.state(), 0);
  RandomStream probe = control;
  EXPECT_EQ(probe.next(), twin.next());
  // step 2: Stop acts again, then the edge fires
  EXPECT_EQ(ex.step(rm, control), kStopped);
  EXPECT_EQ(ex.state(), 1);
  // step 3: the new state's behaviour acts for the first time
  EXPECT_EQ(ex.step(rm, control), kStraight);
  EXPECT_EQ(ex.state(), 1);
}

TEST(PfsmExecutor, NewStateIsAlsoNotTestedOnItsEntryStep) {
  // 0 → 1 → 0 → … each on β = 1: every state is held for exactly 2 steps
  const CompiledPfsm c =
      compile_string("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1");
  const ReferenceModel12 rm = free_space();
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(4, StreamKind::Control, 1);
  const int expected[] = {0, 1, 1, 0, 0, 1, 1, 0, 0, 1};  // state after steps 1..10
  for (int k = 0; k < 10; ++k) {
    ex.step(rm, control);
    EXPECT_EQ(ex.state(), expected[k]) << "after step " << k + 1;
  }
}

TEST(PfsmExecutor, AbsorbingStateStaysWithoutDraws) {
  const CompiledPfsm c = compile_string("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 1");
  const ReferenceModel12 rm = free_space();
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(5, StreamKind::Control, 1), twin(5, StreamKind::Control, 1);
  ex.step(rm, control);
  ex.step(rm, control);  // fires: one condition draw, no shuffle draw (one edge)
  ASSERT_EQ(ex.state(), 1);
  twin.uniform();
  for (int k = 0; k < 200; ++k) {
    EXPECT_EQ(ex.step(rm, control), kStopped);
    EXPECT_EQ(ex.state(), 1);
  }
  EXPECT_EQ(control.next(), twin.next());
}

TEST(PfsmExecutor, ShuffleDrawsOnlyWithTwoOrMoreEdges) {
  const ReferenceModel12 rm = free_space();
  // one edge, β = 0: per step only the condition's draw
  {
    const CompiledPfsm c = compile_string("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0 --s1 1");
    PfsmExecutor ex;
    ex.reset(&c);
    RandomStream control(6, StreamKind::Control, 1), twin(6, StreamKind::Control, 1);
    for (int k = 0; k < 50; ++k) ex.step(rm, control);
    for (int k = 1; k < 50; ++k) twin.uniform();  // steps 2..50: 1 draw each
    EXPECT_EQ(control.next(), twin.next());
  }
  // two edges, β = 0: per step 1 shuffle draw (i = 1) + 2 condition draws
  {
    const CompiledPfsm c = compile_string(
        "--nstates 3 --s0 1 --n0 2 --n0x0 0 --c0x0 5 --p0x0 0 --n0x1 1 --c0x1 5 --p0x1 0 --s1 1 --s2 1");
    PfsmExecutor ex;
    ex.reset(&c);
    RandomStream control(6, StreamKind::Control, 1), twin(6, StreamKind::Control, 1);
    for (int k = 0; k < 50; ++k) ex.step(rm, control);
    for (int k = 1; k < 50; ++k)
      for (int d = 0; d < 3; ++d) twin.uniform();
    EXPECT_EQ(control.next(), twin.next());
  }
  // three edges, β = 0: 2 shuffle draws (i = 2, 1) + 3 condition draws
  {
    const CompiledPfsm c = compile_string(
        "--nstates 4 --s0 1 --n0 3 --n0x0 0 --c0x0 5 --p0x0 0 --n0x1 1 --c0x1 5 --p0x1 0 --n0x2 2 --c0x2 5 "
        "--p0x2 0 --s1 1 --s2 1 --s3 1");
    PfsmExecutor ex;
    ex.reset(&c);
    RandomStream control(6, StreamKind::Control, 1), twin(6, StreamKind::Control, 1);
    for (int k = 0; k < 50; ++k) ex.step(rm, control);
    for (int k = 1; k < 50; ++k)
      for (int d = 0; d < 5; ++d) twin.uniform();
    EXPECT_EQ(control.next(), twin.next());
  }
}

TEST(PfsmExecutor, FirstFiringEdgeWinsLaterOnesNotEvaluated) {
  // state 0 with two β = 1 edges, to state 1 and to state 2
  const CompiledPfsm c = compile_string(
      "--nstates 3 --s0 1 --n0 2 --n0x0 0 --c0x0 5 --p0x0 1 --n0x1 1 --c0x1 5 --p0x1 1 --s1 1 --s2 1");
  const ReferenceModel12 rm = free_space();
  int to1 = 0, to2 = 0;
  for (uint64_t seed = 1; seed <= 400; ++seed) {
    PfsmExecutor ex;
    ex.reset(&c);
    RandomStream control(seed, StreamKind::Control, 1), twin(seed, StreamKind::Control, 1);
    ex.step(rm, control);
    ex.step(rm, control);
    // hand Fisher–Yates of [edge 0, edge 1]: i = 1, j = floor(u·2); j = 0 swaps them
    const int j = static_cast<int>(std::floor(twin.uniform() * 2));
    const int expected = j == 0 ? 2 : 1;
    twin.uniform();  // the first edge's condition, which fires; the second is not evaluated
    EXPECT_EQ(ex.state(), expected) << "seed " << seed;
    EXPECT_EQ(control.next(), twin.next()) << "seed " << seed;
    (ex.state() == 1 ? to1 : to2)++;
  }
  // uniform among the true ones (C19): 200 ± 3σ (σ = 10)
  EXPECT_NEAR(to1, 200, 30);
  EXPECT_NEAR(to2, 200, 30);
}

TEST(PfsmExecutor, FirstEdgeInShuffledOrderThatFiresWins) {
  // edge 0 never fires (β = 0), edge 1 always: whatever the order, the target is state 2, and the
  // number of draws tells whether edge 0 was evaluated before it
  const CompiledPfsm c = compile_string(
      "--nstates 3 --s0 1 --n0 2 --n0x0 0 --c0x0 5 --p0x0 0 --n0x1 1 --c0x1 5 --p0x1 1 --s1 1 --s2 1");
  const ReferenceModel12 rm = free_space();
  for (uint64_t seed = 1; seed <= 100; ++seed) {
    PfsmExecutor ex;
    ex.reset(&c);
    RandomStream control(seed, StreamKind::Control, 1), twin(seed, StreamKind::Control, 1);
    ex.step(rm, control);
    ex.step(rm, control);
    EXPECT_EQ(ex.state(), 2);
    const int j = static_cast<int>(std::floor(twin.uniform() * 2));
    const int condition_draws = j == 0 ? 1 : 2;  // swapped: edge 1 first; else edge 0 then edge 1
    for (int d = 0; d < condition_draws; ++d) twin.uniform();
    EXPECT_EQ(control.next(), twin.next()) << "seed " << seed;
  }
}

// a hand simulation of modules-and-fsm.md §4 for machines of Stop states and FixedProbability edges
struct HandEdge {
  int target;
  double beta;
};

std::vector<int> hand_simulation(const std::vector<std::vector<HandEdge>>& edges, RandomStream& rng, int steps,
                                 bool persistent) {
  std::vector<int> states;
  int s = 0;
  bool entering = true;
  std::vector<int> order;
  for (int t = 0; t < steps; ++t) {
    if (entering) {
      order.clear();
      for (int j = 0; j < static_cast<int>(edges[s].size()); ++j) order.push_back(j);
      entering = false;
    } else {
      if (!persistent)
        for (int j = 0; j < static_cast<int>(order.size()); ++j) order[j] = j;
      // Fisher–Yates from the last element down, j = floor(u·(i+1))
      for (int i = static_cast<int>(order.size()) - 1; i > 0; --i) {
        const int j = static_cast<int>(std::floor(rng.uniform() * (i + 1)));
        std::swap(order[i], order[j]);
      }
      for (int e : order) {
        if (rng.uniform() < edges[s][e].beta) {
          s = edges[s][e].target;
          entering = true;
          break;
        }
      }
    }
    states.push_back(s);
  }
  return states;
}

TEST(PfsmExecutor, ShuffledOrderPersistsAndMatchesHandSimulation) {
  // state 0: three rarely firing edges to 1, 2, 3; each of them returns to 0 at once
  const CompiledPfsm c = compile_string(
      "--nstates 4 --s0 1 --n0 3 --n0x0 0 --c0x0 5 --p0x0 0.1 --n0x1 1 --c0x1 5 --p0x1 0.2 --n0x2 2 --c0x2 5 "
      "--p0x2 0.15 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1 --s2 1 --n2 1 --n2x0 0 --c2x0 5 --p2x0 1 --s3 1 --n3 1 "
      "--n3x0 0 --c3x0 5 --p3x0 1");
  const std::vector<std::vector<HandEdge>> hand = {
      {{1, 0.1}, {2, 0.2}, {3, 0.15}}, {{0, 1.0}}, {{0, 1.0}}, {{0, 1.0}}};
  const int steps = 3000;
  const ReferenceModel12 rm = free_space();
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(77, StreamKind::Control, 9), twin(77, StreamKind::Control, 9),
      fresh_twin(77, StreamKind::Control, 9);
  const std::vector<int> expected = hand_simulation(hand, twin, steps, true);
  // the same machine reshuffled from index order each step behaves differently on this seed,
  // so the comparison below can tell the two apart
  ASSERT_NE(expected, hand_simulation(hand, fresh_twin, steps, false));
  int visits[4] = {};
  for (int t = 0; t < steps; ++t) {
    EXPECT_EQ(ex.step(rm, control), kStopped);
    ASSERT_EQ(ex.state(), expected[t]) << "after step " << t + 1;
    visits[ex.state()]++;
  }
  EXPECT_EQ(control.next(), twin.next());
  for (int s = 1; s <= 3; ++s) EXPECT_GT(visits[s], 0) << s;
}

TEST(PfsmExecutor, ExplorationResetOnReEntry) {
  // state 0 Exploration (rwm 100) ↔ state 1 Stop, both edges β = 1
  const CompiledPfsm c = compile_string(
      "--nstates 2 --s0 0 --rwm0 100 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 1 --n1 1 --n1x0 0 --c1x0 5 --p1x0 1");
  const uint64_t seed = 31;
  RandomStream twin(seed, StreamKind::Control, 1);
  const int k = static_cast<int>(std::floor(twin.uniform() * 100));
  ASSERT_GE(k, 3) << "pick a seed whose turn outlasts the round trip";
  const ReferenceModel12 obstacle = obstacle_on_right(), open = free_space();
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(seed, StreamKind::Control, 1);
  // step 1 (entry of 0): obstacle in front, turn of k steps drawn, still straight
  EXPECT_EQ(ex.step(obstacle, control), kStraight);
  // step 2: first turning step (left: obstacle on the right), then the edge fires
  EXPECT_EQ(ex.step(open, control), (WheelCommand{-kV, kV}));
  ASSERT_EQ(ex.state(), 1);
  // steps 3, 4: Stop (entry, then the edge back)
  EXPECT_EQ(ex.step(open, control), kStopped);
  EXPECT_EQ(ex.step(open, control), kStopped);
  ASSERT_EQ(ex.state(), 0);
  // step 5: Exploration re-entered: mode WALK, k = 0, so no leftover turn
  EXPECT_EQ(ex.step(open, control), kStraight);
}

TEST(PfsmExecutor, StopCommandsZero) {
  const CompiledPfsm c = compile_string("--nstates 1 --s0 1");
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.proximity[0] = 1;  // no obstacle avoidance either
  r.light[2] = 1;
  rm.update(r);
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(1, StreamKind::Control, 1);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(ex.step(rm, control), kStopped);
}

TEST(PfsmExecutor, BehavioursDispatchedById) {
  // light at 90°: phototaxis turns left (0, 0.12), anti-phototaxis right (0.12, 0)
  ReferenceModel12 rm;
  rm.reset(1);
  RawReadings r;
  r.ground = {0.5, 0.5, 0.5};
  r.light[2] = 0.5;
  rm.update(r);
  RandomStream control(1, StreamKind::Control, 1);
  PfsmExecutor ex;
  const CompiledPfsm photo = compile_string("--nstates 1 --s0 2");
  ex.reset(&photo);
  WheelCommand w = ex.step(rm, control);
  EXPECT_NEAR(w.left, 0.0, 1e-9);
  EXPECT_NEAR(w.right, kV, 1e-9);
  const CompiledPfsm anti = compile_string("--nstates 1 --s0 3");
  ex.reset(&anti);
  w = ex.step(rm, control);
  EXPECT_NEAR(w.left, kV, 1e-9);
  EXPECT_NEAR(w.right, 0.0, 1e-9);
}

TEST(PfsmExecutor, ResetReturnsToStateZero) {
  const CompiledPfsm c = compile_string("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1 --s1 0 --rwm1 5");
  const ReferenceModel12 rm = free_space();
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(3, StreamKind::Control, 1);
  ex.step(rm, control);
  ex.step(rm, control);
  ASSERT_EQ(ex.state(), 1);
  ex.reset(&c);
  EXPECT_EQ(ex.state(), 0);
  EXPECT_EQ(ex.step(rm, control), kStopped);  // entry step of state 0 again: no test
  EXPECT_EQ(ex.state(), 0);
}

}  // namespace
}  // namespace automode
