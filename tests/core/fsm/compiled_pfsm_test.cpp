#include "core/fsm/compiled_pfsm.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/pfsm_executor.h"

namespace automode {
namespace {

CompiledPfsm compile_string(const std::string& text) {
  auto r = read_fsm(text);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? CompiledPfsm::compile(r->fsm) : CompiledPfsm{};
}

PfsmState state(int behaviour, ModuleParams params = {}) {
  PfsmState s;
  s.behaviour = behaviour;
  s.params = std::move(params);
  return s;
}

PfsmEdge edge(int target, int condition, ModuleParams params) {
  PfsmEdge e;
  e.target = target;
  e.condition = condition;
  e.params = std::move(params);
  return e;
}

TEST(CompiledPfsm, AttractionGainTruncated) {
  // quirk C12: att = 3.97 acts as 3; 5 only for exactly 5
  EXPECT_EQ(compile_string("--nstates 1 --s0 4 --att0 3.97").states[0].gain, 3);
  EXPECT_EQ(compile_string("--nstates 1 --s0 4 --att0 4.99").states[0].gain, 4);
  EXPECT_EQ(compile_string("--nstates 1 --s0 4 --att0 5").states[0].gain, 5);
  EXPECT_EQ(compile_string("--nstates 1 --s0 4 --att0 1").states[0].gain, 1);
}

TEST(CompiledPfsm, RepulsionGainTruncated) {
  // modules-and-fsm.md §6.4: rep = 2.7 → ρ = 2
  EXPECT_EQ(compile_string("--nstates 1 --s0 5 --rep0 2.7").states[0].gain, 2);
  EXPECT_EQ(compile_string("--nstates 1 --s0 5 --rep0 1.99").states[0].gain, 1);
}

TEST(CompiledPfsm, ExplorationRwmTruncated) {
  EXPECT_EQ(compile_string("--nstates 1 --s0 0 --rwm0 20").states[0].gain, 20);
  // a real rwm acts by its integer part (C14)
  Pfsm fsm;
  fsm.states.push_back(state(0, {{{"rwm", 7.9}}}));
  EXPECT_EQ(CompiledPfsm::compile(fsm).states[0].gain, 7);
}

TEST(CompiledPfsm, EdgesLaidOutFlatWithAbsoluteTargets) {
  // §6.4: four states, skip-self targets resolved by the reader
  const CompiledPfsm c = compile_string(
      "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
      "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
      "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20");
  ASSERT_EQ(c.states.size(), 4u);
  ASSERT_EQ(c.edges.size(), 5u);
  EXPECT_EQ(c.max_edges, 2);
  const int behaviours[] = {5, 3, 0, 1}, gains[] = {2, 0, 7, 0}, firsts[] = {0, 1, 3, 4}, counts[] = {1, 2, 1, 1};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(c.states[i].behaviour, behaviours[i]) << i;
    EXPECT_EQ(c.states[i].gain, gains[i]) << i;
    EXPECT_EQ(c.states[i].first_edge, firsts[i]) << i;
    EXPECT_EQ(c.states[i].edge_count, counts[i]) << i;
  }
  // state 0 → 3, WhiteFloor β = 0.35
  EXPECT_EQ(c.edges[0].target, 3);
  EXPECT_EQ(c.edges[0].condition, 2);
  EXPECT_EQ(c.edges[0].params.beta, 0.35);
  // state 1 → 0, InvertedNeighborsCount ξ = 3, η = 5.25
  EXPECT_EQ(c.edges[1].target, 0);
  EXPECT_EQ(c.edges[1].condition, 4);
  EXPECT_EQ(c.edges[1].params.xi, 3);
  EXPECT_EQ(c.edges[1].params.eta, 5.25);
  // state 1 → 3, FixedProbability β = 0.05
  EXPECT_EQ(c.edges[2].target, 3);
  EXPECT_EQ(c.edges[2].condition, 5);
  EXPECT_EQ(c.edges[2].params.beta, 0.05);
  // state 2 → 3, BlackFloor β = 1
  EXPECT_EQ(c.edges[3].target, 3);
  EXPECT_EQ(c.edges[3].params.beta, 1.0);
  // state 3 → 1, NeighborsCount ξ = 2, η = 20
  EXPECT_EQ(c.edges[4].target, 1);
  EXPECT_EQ(c.edges[4].condition, 3);
  EXPECT_EQ(c.edges[4].params.xi, 2);
  EXPECT_EQ(c.edges[4].params.eta, 20.0);
}

TEST(CompiledPfsm, XiTruncatedEtaKept) {
  // C16: ξ in 8 bits (integer part); η real
  Pfsm fsm;
  fsm.states.push_back(state(1));
  fsm.states.push_back(state(1));
  fsm.states[0].edges.push_back(edge(1, 3, {{{"p", 3.8}, {"w", 2.75}}}));
  fsm.states[0].edges.push_back(edge(1, 4, {{{"p", 9.99}, {"w", 0.5}}}));
  const CompiledPfsm c = CompiledPfsm::compile(fsm);
  EXPECT_EQ(c.edges[0].params.xi, 3);
  EXPECT_EQ(c.edges[0].params.eta, 2.75);
  EXPECT_EQ(c.edges[1].params.xi, 9);
  EXPECT_EQ(c.edges[1].params.eta, 0.5);
}

// att/rep truncation as it acts on the robot: one neighbour 30 cm away at 90°, rab(α) = α/31
ReferenceModel12 one_neighbour_at_left() {
  ReferenceModel12 rm;
  rm.reset(1);
  const RabPacket p{2, 30, std::numbers::pi / 2};
  RawReadings r;
  r.ground = {0.5, 0.5, 0.5};
  r.packets = {&p, 1};
  rm.update(r);
  return rm;
}

WheelCommand first_command(const CompiledPfsm& c, const ReferenceModel12& rm) {
  PfsmExecutor ex;
  ex.reset(&c);
  RandomStream control(1, StreamKind::Control, 1);
  return ex.step(rm, control);
}

TEST(CompiledPfsm, AttThreePointNineSevenActsAsThree) {
  const ReferenceModel12 rm = one_neighbour_at_left();
  // α = 3: |v| = 3/31 = 0.097 < 0.1 → straight; 3.97/31 = 0.128 would turn left
  const WheelCommand w = first_command(compile_string("--nstates 1 --s0 4 --att0 3.97"), rm);
  EXPECT_NEAR(w.left, 0.12, 1e-9);
  EXPECT_NEAR(w.right, 0.12, 1e-9);
  // α = 4: 4/31 = 0.129 → 90° left
  const WheelCommand w4 = first_command(compile_string("--nstates 1 --s0 4 --att0 4"), rm);
  EXPECT_NEAR(w4.left, 0.0, 1e-9);
  EXPECT_NEAR(w4.right, 0.12, 1e-9);
}

TEST(CompiledPfsm, RepTwoPointFiveActsAsTwoSquared) {
  const ReferenceModel12 rm = one_neighbour_at_left();
  // ρ = 2: v = −2·(2/31) = −0.129 at 90° → 90° right (0.12, 0)   (C12 and C13)
  const WheelCommand w = first_command(compile_string("--nstates 1 --s0 5 --rep0 2.5"), rm);
  EXPECT_NEAR(w.left, 0.12, 1e-9);
  EXPECT_NEAR(w.right, 0.0, 1e-9);
  // rep = 1.9 → ρ = 1: 1/31 = 0.032 weak → straight
  const WheelCommand w1 = first_command(compile_string("--nstates 1 --s0 5 --rep0 1.9"), rm);
  EXPECT_NEAR(w1.left, 0.12, 1e-9);
  EXPECT_NEAR(w1.right, 0.12, 1e-9);
}

}  // namespace
}  // namespace automode
