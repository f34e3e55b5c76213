#include "core/fsm/fsm_writer.h"

#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"

namespace automode {
namespace {

PfsmEdge edge(int target, int condition, std::vector<std::pair<std::string, double>> values) {
  return PfsmEdge{target, condition, ModuleParams{std::move(values)}};
}

PfsmState state(int behaviour, std::vector<std::pair<std::string, double>> values, std::vector<PfsmEdge> edges = {}) {
  return PfsmState{behaviour, ModuleParams{std::move(values)}, std::move(edges)};
}

// the machine of the paper's Fig. 2 / §6.1, built from its decoded table
Pfsm fig2() {
  return Pfsm{{state(4, {{"att", 5}}, {edge(1, 0, {{"p", 1}})}),
               state(1, {}, {edge(0, 5, {{"p", 0.25}}), edge(0, 1, {{"p", 1}})})}};
}

// §6.4 from its decoded table: targets are absolute in the model
Pfsm four_states() {
  return Pfsm{{state(5, {{"rep", 2.7}}, {edge(3, 2, {{"p", 0.35}})}),
               state(3, {}, {edge(0, 4, {{"p", 3}, {"w", 5.25}}), edge(3, 5, {{"p", 0.05}})}),
               state(0, {{"rwm", 7}}, {edge(3, 0, {{"p", 1}})}),
               state(1, {}, {edge(1, 3, {{"p", 2}, {"w", 20}})})}};
}

TEST(FsmWriter, WritesFig2Canonically) {
  EXPECT_EQ(write_fsm(fig2()),
            "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
            "--n1x1 0 --c1x1 1 --p1x1 1");
}

TEST(FsmWriter, WritesSkipSelfTargetsForEverySource) {
  EXPECT_EQ(write_fsm(four_states()),
            "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 "
            "--p1x0 3 --w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 "
            "--s3 1 --n3 1 --n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20");
}

TEST(FsmWriter, StateWithoutEdgesHasNoEdgeCount) {
  EXPECT_EQ(write_fsm(Pfsm{{state(0, {{"rwm", 20}})}}), "--nstates 1 --s0 0 --rwm0 20");
  Pfsm three{{state(1, {}, {edge(2, 5, {{"p", 0.1}})}), state(1, {}), state(2, {})}};
  EXPECT_EQ(write_fsm(three), "--nstates 3 --s0 1 --n0 1 --n0x0 1 --c0x0 5 --p0x0 0.1 --s1 1 --s2 2");
}

TEST(FsmWriter, ParamsInFixedOrderWhateverTheStoredOrder) {
  Pfsm m{{state(1, {{"rep", 2}, {"att", 3}, {"rwm", 4}}, {edge(1, 3, {{"w", 10.5}, {"p", 4}})}), state(1, {})}};
  EXPECT_EQ(write_fsm(m), "--nstates 2 --s0 1 --rwm0 4 --att0 3 --rep0 2 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 10.5 --s1 1");
}

TEST(FsmWriter, RealsUseTheShortestRoundTripForm) {
  const double awkward = 0.1 + 0.2;  // 0.30000000000000004
  Pfsm m{{state(4, {{"att", 1.5}}, {edge(1, 5, {{"p", awkward}})}), state(1, {}, {edge(0, 5, {{"p", 1e-7}})})}};
  const std::string text = write_fsm(m);
  EXPECT_EQ(text,
            "--nstates 2 --s0 4 --att0 1.5 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.30000000000000004 --s1 1 --n1 1 --n1x0 0 "
            "--c1x0 5 --p1x0 1e-07");
  auto back = read_fsm(text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->fsm, m);
}

TEST(FsmWriter, WriteThenReadGivesAnEqualMachine) {
  for (const Pfsm& m : {fig2(), four_states(), Pfsm{{state(0, {{"rwm", 20}})}}}) {
    auto back = read_fsm(write_fsm(m));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->fsm, m);
    EXPECT_TRUE(back->warnings.empty());
  }
}

TEST(FsmWriter, IrrelevantParamsAreWrittenAndReadBack) {
  Pfsm m{{state(1, {{"rwm", 5}}, {edge(1, 0, {{"p", 0.5}, {"w", 3}})}), state(1, {})}};
  const std::string text = write_fsm(m);
  EXPECT_EQ(text, "--nstates 2 --s0 1 --rwm0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 0.5 --w0x0 3 --s1 1");
  auto back = read_fsm(text);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->fsm, m);
  EXPECT_EQ(back->warnings.size(), 2u);
}

TEST(FsmWriter, InexpressibleTargetsComeOutAsIndicesTheReaderRefuses) {
  for (int target : {1, 3, -1}) {  // self-loop of state 1, out of range above and below
    Pfsm m{{state(1, {}), state(1, {}, {edge(target, 5, {{"p", 0.5}})}), state(1, {})}};
    auto back = read_fsm(write_fsm(m));
    ASSERT_FALSE(back.ok()) << write_fsm(m);
    EXPECT_NE(back.error().message.find("token 9 '--n1x0'"), std::string::npos) << back.error().message;
  }
}

TEST(FsmWriterNamed, WritesThePaperDialectWithAbsoluteTargets) {
  EXPECT_EQ(write_fsm_named(fig2()),
            "--nstates 2 --s0 attraction --alpha0 5 --n0 1 --n0x0 1 --c0x0 black-floor --beta0x0 1 --s1 stop --n1 2 "
            "--n1x0 0 --c1x0 fixed-probability --beta1x0 0.25 --n1x1 0 --c1x1 gray-floor --beta1x1 1");
}

TEST(FsmWriterNamed, UsesGreekNamesOfEachModule) {
  EXPECT_EQ(write_fsm_named(four_states()),
            "--nstates 4 --s0 repulsion --alpha0 2.7 --n0 1 --n0x0 3 --c0x0 white-floor --beta0x0 0.35 "
            "--s1 anti-phototaxis --n1 2 --n1x0 0 --c1x0 inverted-neighbor-count --xi1x0 3 --eta1x0 5.25 --n1x1 3 "
            "--c1x1 fixed-probability --beta1x1 0.05 --s2 exploration --tau2 7 --n2 1 --n2x0 3 --c2x0 black-floor "
            "--beta2x0 1 --s3 stop --n3 1 --n3x0 1 --c3x0 neighbor-count --xi3x0 2 --eta3x0 20");
}

TEST(FsmWriterNamed, NamedOutputReadsBack) {
  for (const Pfsm& m : {fig2(), four_states()}) {
    auto back = read_fsm(write_fsm_named(m));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->dialect, FsmDialect::Named);
    EXPECT_EQ(back->fsm, m);
  }
}

}  // namespace
}  // namespace automode
