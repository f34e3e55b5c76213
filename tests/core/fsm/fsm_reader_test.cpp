#include "core/fsm/fsm_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/fsm/fsm_writer.h"
#include "fsm_reader_test_support.h"

namespace automode {
namespace {

using namespace fsm_testing;

// ---- decoded tables of §6 --------------------------------------------------------------------

TEST(FsmReader, DecodesFig2Canonical) {
  auto r = read_ok(kFig2);
  EXPECT_EQ(r.dialect, FsmDialect::Numeric);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.fsm.states.size(), 2u);
  const auto& s0 = r.fsm.states[0];
  EXPECT_EQ(s0.behaviour, 4);  // Attraction
  EXPECT_EQ(s0.params, params({{"att", 5}}));
  ASSERT_EQ(s0.edges.size(), 1u);
  EXPECT_EQ(s0.edges[0].target, 1);     // t = 0 → state 1
  EXPECT_EQ(s0.edges[0].condition, 0);  // BlackFloor
  EXPECT_EQ(s0.edges[0].params, params({{"p", 1}}));
  const auto& s1 = r.fsm.states[1];
  EXPECT_EQ(s1.behaviour, 1);  // Stop
  EXPECT_TRUE(s1.params.values.empty());
  ASSERT_EQ(s1.edges.size(), 2u);
  EXPECT_EQ(s1.edges[0].target, 0);
  EXPECT_EQ(s1.edges[0].condition, 5);  // FixedProbability
  EXPECT_EQ(s1.edges[0].params, params({{"p", 0.25}}));
  EXPECT_EQ(s1.edges[1].target, 0);
  EXPECT_EQ(s1.edges[1].condition, 1);  // GrayFloor
  EXPECT_EQ(s1.edges[1].params, params({{"p", 1}}));
}

TEST(FsmReader, DecodesThreeStatesOneAbsorbing) {
  auto r = read_ok(kThreeStates);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.fsm.states.size(), 3u);
  const auto& s0 = r.fsm.states[0];
  EXPECT_EQ(s0.behaviour, 0);
  EXPECT_EQ(s0.params, params({{"rwm", 50}}));
  ASSERT_EQ(s0.edges.size(), 2u);
  EXPECT_EQ(s0.edges[0].target, 1);  // others [1, 2], t = 0
  EXPECT_EQ(s0.edges[0].condition, 0);
  EXPECT_EQ(s0.edges[0].params, params({{"p", 0.8}}));
  EXPECT_EQ(s0.edges[1].target, 2);  // t = 1
  EXPECT_EQ(s0.edges[1].condition, 3);
  EXPECT_EQ(s0.edges[1].params, params({{"p", 4}, {"w", 10.5}}));  // ξ = 4, η = 10.5 (C17)
  const auto& s1 = r.fsm.states[1];
  EXPECT_EQ(s1.behaviour, 1);
  ASSERT_EQ(s1.edges.size(), 1u);
  EXPECT_EQ(s1.edges[0].target, 2);  // others [0, 2], t = 1
  EXPECT_EQ(s1.edges[0].condition, 5);
  EXPECT_EQ(s1.edges[0].params, params({{"p", 0.1}}));
  EXPECT_EQ(r.fsm.states[2].behaviour, 2);
  EXPECT_TRUE(r.fsm.states[2].edges.empty());  // absorbing
}

TEST(FsmReader, DecodesOneState) {
  auto r = read_ok(kOneState);
  ASSERT_EQ(r.fsm.states.size(), 1u);
  EXPECT_EQ(r.fsm.states[0].behaviour, 0);
  EXPECT_EQ(r.fsm.states[0].params, params({{"rwm", 20}}));
  EXPECT_TRUE(r.fsm.states[0].edges.empty());
}

TEST(FsmReader, DecodesFourStatesSkipSelfForEverySource) {
  auto r = read_ok(kFourStates);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.fsm.states.size(), 4u);
  const auto& s = r.fsm.states;
  EXPECT_EQ(s[0].behaviour, 5);
  EXPECT_EQ(s[0].params, params({{"rep", 2.7}}));  // the written value, not the truncated ρ = 2
  ASSERT_EQ(s[0].edges.size(), 1u);
  EXPECT_EQ(s[0].edges[0].target, 3);
  EXPECT_EQ(s[0].edges[0].condition, 2);
  EXPECT_EQ(s[0].edges[0].params, params({{"p", 0.35}}));

  EXPECT_EQ(s[1].behaviour, 3);
  ASSERT_EQ(s[1].edges.size(), 2u);
  EXPECT_EQ(s[1].edges[0].target, 0);
  EXPECT_EQ(s[1].edges[0].condition, 4);
  EXPECT_EQ(s[1].edges[0].params, params({{"p", 3}, {"w", 5.25}}));
  EXPECT_EQ(s[1].edges[1].target, 3);
  EXPECT_EQ(s[1].edges[1].condition, 5);
  EXPECT_EQ(s[1].edges[1].params, params({{"p", 0.05}}));

  EXPECT_EQ(s[2].behaviour, 0);
  EXPECT_EQ(s[2].params, params({{"rwm", 7}}));
  ASSERT_EQ(s[2].edges.size(), 1u);
  EXPECT_EQ(s[2].edges[0].target, 3);
  EXPECT_EQ(s[2].edges[0].condition, 0);
  EXPECT_EQ(s[2].edges[0].params, params({{"p", 1}}));

  EXPECT_EQ(s[3].behaviour, 1);
  ASSERT_EQ(s[3].edges.size(), 1u);
  EXPECT_EQ(s[3].edges[0].target, 1);
  EXPECT_EQ(s[3].edges[0].condition, 3);
  EXPECT_EQ(s[3].edges[0].params, params({{"p", 2}, {"w", 20}}));

  // state 2 is unreachable, which is legal
  for (const auto& state : s)
    for (const auto& edge : state.edges) EXPECT_NE(edge.target, 2);
}

TEST(FsmReader, TokensApiAndAnyWhitespace) {
  std::vector<std::string> tokens{"--nstates", "1", "--s0", "0", "--rwm0", "20"};
  auto r = read_fsm_tokens(tokens);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->fsm, read_ok(kOneState).fsm);
  EXPECT_EQ(read_ok("  --nstates\t1\n--s0 0\r\n --rwm0   20 \n").fsm, read_ok(kOneState).fsm);
}

TEST(FsmReader, IntegralFieldsAcceptTrailingZeroFraction) {
  auto r = read_ok("--nstates 2.0 --s0 1.0 --n0 1.0 --n0x0 0.0 --c0x0 5.0 --p0x0 0.5 --s1 1");
  ASSERT_EQ(r.fsm.states.size(), 2u);
  EXPECT_EQ(r.fsm.states[0].behaviour, 1);
  ASSERT_EQ(r.fsm.states[0].edges.size(), 1u);
  EXPECT_EQ(r.fsm.states[0].edges[0].target, 1);
  EXPECT_EQ(r.fsm.states[0].edges[0].condition, 5);
}

TEST(FsmReader, SlicingLooksUpFlagsInAnyOrderInsideTheSlice) {
  // §5.2: --rwmi, --ni found by exact match anywhere in the state slice, --nstates anywhere
  auto r = read_ok("--s0 0 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --rwm0 10 --s1 1 --nstates 2");
  ASSERT_EQ(r.fsm.states.size(), 2u);
  EXPECT_EQ(r.fsm.states[0].params, params({{"rwm", 10}}));
  EXPECT_EQ(r.fsm.states[0].edges[0].target, 1);
}

TEST(FsmReader, StateWithoutEdgesOrWithZeroEdgesIsAbsorbing) {
  auto r = read_ok("--nstates 2 --s0 1 --n0 0 --s1 1");
  EXPECT_TRUE(r.fsm.states[0].edges.empty());
  EXPECT_TRUE(r.fsm.states[1].edges.empty());
}

TEST(FsmReader, ParamsKeepTheOrderOfTheString) {
  auto r = read_ok("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --w0x0 10.5 --p0x0 4 --s1 1");
  EXPECT_EQ(r.fsm.states[0].edges[0].params, params({{"w", 10.5}, {"p", 4}}));
  // the writer prints p before w whatever the stored order
  EXPECT_EQ(write_fsm(r.fsm), "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 10.5 --s1 1");
}

TEST(FsmReader, IrrelevantParametersWarnAndAreKept) {
  auto r = read_ok("--nstates 2 --s0 0 --rwm0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 0.5 --w0x0 3 --s1 1 --rwm1 5");
  EXPECT_EQ(r.fsm.states[1].params, params({{"rwm", 5}}));  // Stop labelled rwm=5 (§5.2)
  EXPECT_EQ(r.fsm.states[0].edges[0].params, params({{"p", 0.5}, {"w", 3}}));
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("token 15 '--w0x0'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[1].find("token 19 '--rwm1'"), std::string::npos) << r.warnings[1];
  EXPECT_NE(r.warnings[1].find("Stop"), std::string::npos) << r.warnings[1];
}

TEST(FsmReader, LegacyAbsoluteTargetsReadTheExampleArgosString) {
  // C23: the example .argos default with --n0x0 1 is the absolute (pre-2017) form of §6.1
  const char* legacy =
      "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 1 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
      "--n1x1 0 --c1x1 1 --p1x1 1";
  FsmReadOptions legacy_mode;
  legacy_mode.legacy_absolute_targets = true;
  auto r = read_ok(legacy, legacy_mode);
  EXPECT_EQ(r.fsm, read_ok(kFig2).fsm);
  EXPECT_EQ(write_fsm(r.fsm), kFig2);
}

TEST(FsmReader, LegacyAbsoluteTargetsRefuseSelfLoops) {
  FsmReadOptions legacy_mode;
  legacy_mode.legacy_absolute_targets = true;
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 1", legacy_mode);
  EXPECT_NE(message.find("token 7 '--n0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("self-loop"), std::string::npos) << message;
}

// ---- round trips -----------------------------------------------------------------------------

TEST(FsmReader, ReadWriteRoundTripsCanonicalStringsByteForByte) {
  for (const char* s : {kFig2, kThreeStates, kOneState, kFourStates, kIraceCandidate}) {
    auto r = read_ok(s);
    EXPECT_EQ(write_fsm(r.fsm), s);
    // and the written string reads back to the same machine
    EXPECT_EQ(read_ok(write_fsm(r.fsm)).fsm, r.fsm);
  }
}

TEST(FsmReader, NamedWriteReadsBackToTheSameMachine) {
  for (const char* s : {kFig2, kThreeStates, kOneState, kFourStates, kIraceCandidate}) {
    auto r = read_ok(s);
    auto back = read_ok(write_fsm_named(r.fsm));
    EXPECT_EQ(back.dialect, FsmDialect::Named) << write_fsm_named(r.fsm);
    EXPECT_EQ(back.fsm, r.fsm) << write_fsm_named(r.fsm);
  }
}

// ---- named dialect (§5.4) -------------------------------------------------------------------

TEST(FsmReaderNamed, Fig2BecomesTheCanonicalStringExactly) {
  auto r = read_ok(kFig2Named);
  EXPECT_EQ(r.dialect, FsmDialect::Named);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(write_fsm(r.fsm), kFig2);
  EXPECT_EQ(r.fsm, read_ok(kFig2).fsm);
}

TEST(FsmReaderNamed, WriterReproducesFig2) { EXPECT_EQ(write_fsm_named(read_ok(kFig2).fsm), kFig2Named); }

TEST(FsmReaderNamed, GreekFlagsMapToNumericKeys) {
  auto r = read_ok(
      "--nstates 2 --s0 exploration --tau0 50 --n0 1 --n0x0 1 --c0x0 neighbor-count --xi0x0 4 --eta0x0 10.5 "
      "--s1 repulsion --alpha1 2.5 --n1 1 --n1x0 0 --c1x0 inverted-neighbor-count --xi1x0 3 --eta1x0 5");
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.fsm.states[0].params, params({{"rwm", 50}}));
  EXPECT_EQ(r.fsm.states[0].edges[0].params, params({{"p", 4}, {"w", 10.5}}));
  EXPECT_EQ(r.fsm.states[1].params, params({{"rep", 2.5}}));  // α on repulsion is rep
  EXPECT_EQ(write_fsm(r.fsm),
            "--nstates 2 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 10.5 --s1 5 --rep1 2.5 --n1 1 "
            "--n1x0 0 --c1x0 4 --p1x0 3 --w1x0 5");
}

TEST(FsmReaderNamed, TargetsAreAbsoluteInEveryState) {
  auto r = read_ok(
      "--nstates 3 --s0 stop --n0 1 --n0x0 2 --c0x0 fixed-probability --beta0x0 0.5 --s1 stop --n1 1 --n1x0 0 "
      "--c1x0 black-floor --beta1x0 1 --s2 stop --n2 1 --n2x0 1 --c2x0 white-floor --beta2x0 1");
  EXPECT_EQ(r.fsm.states[0].edges[0].target, 2);
  EXPECT_EQ(r.fsm.states[1].edges[0].target, 0);
  EXPECT_EQ(r.fsm.states[2].edges[0].target, 1);
}

TEST(FsmReaderNamed, AutoDetectsNumericWhenNoStateValueIsAName) {
  EXPECT_EQ(read_ok(kFig2).dialect, FsmDialect::Numeric);
  // forcing the named dialect reads the same digits as absolute targets
  FsmReadOptions named;
  named.dialect = FsmDialect::Named;
  auto r = read_ok("--nstates 2 --s0 1 --n0 1 --n0x0 1 --c0x0 5 --p0x0 0.5 --s1 1", named);
  EXPECT_EQ(r.dialect, FsmDialect::Named);
  EXPECT_EQ(r.fsm.states[0].edges[0].target, 1);
}

TEST(FsmReaderNamed, SelfLoopIsRefused) {
  auto message = read_error("--nstates 2 --s0 stop --n0 1 --n0x0 0 --c0x0 fixed-probability --beta0x0 0.5 --s1 stop");
  EXPECT_NE(message.find("token 7 '--n0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("self-loop"), std::string::npos) << message;
}

TEST(FsmReaderNamed, UnknownNameIsAnError) {
  auto message = read_error("--nstates 2 --s0 stop --n0 1 --n0x0 1 --c0x0 light --beta0x0 0.5 --s1 stop");
  EXPECT_NE(message.find("token 9 '--c0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("'light'"), std::string::npos) << message;
}

TEST(FsmReaderNamed, BetaAndXiBothSettingPIsADuplicate) {
  auto message = read_error(
      "--nstates 2 --s0 stop --n0 1 --n0x0 1 --c0x0 neighbor-count --xi0x0 4 --beta0x0 0.5 --eta0x0 1 --s1 stop");
  EXPECT_NE(message.find("token 13 '--beta0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("duplicate"), std::string::npos) << message;
}

// ---- malformed strings (§5.3): one error naming the token and its position ----------------------

}  // namespace
}  // namespace automode
