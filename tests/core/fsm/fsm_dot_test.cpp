#include "core/fsm/fsm_dot.h"

#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"

namespace automode {
namespace {

Pfsm read(std::string_view text) {
  auto r = read_fsm(text);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? r->fsm : Pfsm{};
}

TEST(FsmDot, Fig2MatchesTheReferenceByteForByte) {
  // modules-and-fsm.md §7
  const std::string expected =
      R"(digraph finite_state_machine{rankdir=LR;node [shape = doublecircle]; S0 [label="Attraction\natt=5"; color=blue];node [shape = circle];S1 [label="Stop"; color=blue];node [shape = diamond];C0x0 [label="BlackFloor\np=1"; color=green];C1x0 [label="FixedProbability\np=0.25"; color=green];C1x1 [label="GrayFloor\np=1"; color=green];S0 -> C0x0;C0x0 -> S1;S1 -> C1x0;C1x0 -> S0;S1 -> C1x1;C1x1 -> S0;})";
  EXPECT_EQ(fsm_to_dot(read(
                "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 "
                "--p1x0 0.25 --n1x1 0 --c1x1 1 --p1x1 1")),
            expected);
}

TEST(FsmDot, OneStateHasNoSemicolonAfterTheCircleBlock) {
  EXPECT_EQ(fsm_to_dot(read("--nstates 1 --s0 0 --rwm0 20")),
            R"(digraph finite_state_machine{rankdir=LR;node [shape = doublecircle]; S0 [label="Exploration\nrwm=20"; color=blue];node [shape = circle];node [shape = diamond];})");
}

TEST(FsmDot, NonInitialStatesAreConcatenatedWithOneFinalSemicolon) {
  const std::string dot = fsm_to_dot(read(
      "--nstates 3 --s0 0 --rwm0 50 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.8 --n0x1 1 --c0x1 3 --p0x1 4 --w0x1 10.5 --s1 1 "
      "--n1 1 --n1x0 1 --c1x0 5 --p1x0 0.1 --s2 2"));
  EXPECT_NE(dot.find(R"(node [shape = circle];S1 [label="Stop"; color=blue]S2 [label="Phototaxis"; color=blue];node [shape = diamond];)"),
            std::string::npos)
      << dot;
  // ξ in p, η in w (C17), keys alphabetical, stream-default numbers
  EXPECT_NE(dot.find(R"(C0x1 [label="NeighborsCount\np=4\nw=10.5"; color=green];)"), std::string::npos) << dot;
  EXPECT_NE(dot.find("S0 -> C0x1;C0x1 -> S2;S1 -> C1x0;C1x0 -> S2;}"), std::string::npos) << dot;
}

TEST(FsmDot, LabelsShowTheWrittenValueInStreamDefaultFormat) {
  // C12: att 3.97 acts as 3 but the label shows 3.97; 6 significant digits like a default ostream
  const std::string dot =
      fsm_to_dot(read("--nstates 2 --s0 4 --att0 3.97 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.123456789 --s1 1"));
  EXPECT_NE(dot.find(R"(S0 [label="Attraction\natt=3.97"; color=blue];)"), std::string::npos) << dot;
  EXPECT_NE(dot.find(R"(C0x0 [label="FixedProbability\np=0.123457"; color=green];)"), std::string::npos) << dot;
}

TEST(FsmDot, ParamKeysAreAlphabeticalAndIrrelevantOnesShown) {
  Pfsm m{{PfsmState{1, ModuleParams{{{"rwm", 5}, {"att", 2}}}, {PfsmEdge{1, 3, ModuleParams{{{"w", 1}, {"p", 2}}}}}},
          PfsmState{1, {}, {}}}};
  const std::string dot = fsm_to_dot(m);
  EXPECT_NE(dot.find(R"(S0 [label="Stop\natt=2\nrwm=5"; color=blue];)"), std::string::npos) << dot;
  EXPECT_NE(dot.find(R"(C0x0 [label="NeighborsCount\np=2\nw=1"; color=green];)"), std::string::npos) << dot;
}

TEST(FsmDot, EveryModuleLabel) {
  const char* labels[] = {"Exploration", "Stop", "Phototaxis", "Anti-Phototaxis", "Attraction", "Repulsion"};
  for (int id = 0; id < 6; ++id) {
    Pfsm m{{PfsmState{id, {}, {}}}};
    EXPECT_NE(fsm_to_dot(m).find(std::string("S0 [label=\"") + labels[id] + "\""), std::string::npos);
  }
  const char* conditions[] = {"BlackFloor", "GrayFloor", "WhiteFloor", "NeighborsCount", "InvertedNeighborsCount",
                              "FixedProbability"};
  for (int id = 0; id < 6; ++id) {
    Pfsm m{{PfsmState{1, {}, {PfsmEdge{1, id, {}}}}, PfsmState{1, {}, {}}}};
    EXPECT_NE(fsm_to_dot(m).find(std::string("C0x0 [label=\"") + conditions[id] + "\""), std::string::npos);
  }
}

}  // namespace
}  // namespace automode
