#include "core/fsm/fsm_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/fsm/fsm_writer.h"

namespace automode {
namespace {

// strings of modules-and-fsm.md §6
constexpr const char* kFig2Named =
    "--nstates 2 --s0 attraction --alpha0 5 --n0 1 --n0x0 1 --c0x0 black-floor --beta0x0 1 --s1 stop --n1 2 --n1x0 0 "
    "--c1x0 fixed-probability --beta1x0 0.25 --n1x1 0 --c1x1 gray-floor --beta1x1 1";
constexpr const char* kFig2 =
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1";
constexpr const char* kThreeStates =
    "--nstates 3 --s0 0 --rwm0 50 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.8 --n0x1 1 --c0x1 3 --p0x1 4 --w0x1 10.5 --s1 1 "
    "--n1 1 --n1x0 1 --c1x0 5 --p1x0 0.1 --s2 2";
constexpr const char* kOneState = "--nstates 1 --s0 0 --rwm0 20";
constexpr const char* kFourStates =
    "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
    "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
    "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20";
// §8's candidate example
constexpr const char* kIraceCandidate =
    "--nstates 2 --s0 4 --att0 3.52 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 10.5 --s1 1 --n1 1 --n1x0 0 --c1x0 0 "
    "--p1x0 0.37";

FsmReadResult read_ok(std::string_view text, const FsmReadOptions& options = {}) {
  auto result = read_fsm(text, options);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message) << "\n  in: " << text;
  return result.ok() ? *result : FsmReadResult{};
}

std::string read_error(std::string_view text, const FsmReadOptions& options = {}) {
  auto result = read_fsm(text, options);
  EXPECT_FALSE(result.ok()) << "accepted: " << text;
  return result.ok() ? std::string() : result.error().message;
}

ModuleParams params(std::vector<std::pair<std::string, double>> values) { return ModuleParams{std::move(values)}; }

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

TEST(FsmReaderErrors, EmptyString) { EXPECT_NE(read_error("  \n ").find("empty"), std::string::npos); }

TEST(FsmReaderErrors, MissingNstates) {
  auto message = read_error("--s0 1");
  EXPECT_NE(message.find("missing '--nstates"), std::string::npos) << message;
}

TEST(FsmReaderErrors, RepeatedNstates) {
  auto message = read_error("--nstates 1 --s0 1 --nstates 1");
  EXPECT_NE(message.find("token 5 '--nstates'"), std::string::npos) << message;
  EXPECT_NE(message.find("token 1"), std::string::npos) << message;
}

TEST(FsmReaderErrors, TooManyStates) {
  auto message = read_error("--nstates 5 --s0 1 --s1 1 --s2 1 --s3 1 --s4 1");
  EXPECT_EQ(message, "token 1 '--nstates': expected the number of states 1..4, got '5'");
}

TEST(FsmReaderErrors, ZeroStates) {
  auto message = read_error("--nstates 0");
  EXPECT_EQ(message, "token 1 '--nstates': expected the number of states 1..4, got '0'");
}

TEST(FsmReaderErrors, MaxStatesOptionWidensTheRange) {
  FsmReadOptions wide;
  wide.max_states = 6;
  EXPECT_TRUE(read_fsm("--nstates 5 --s0 1 --s1 1 --s2 1 --s3 1 --s4 1", wide).ok());
}

TEST(FsmReaderErrors, NonIntegralStateCount) {
  auto message = read_error("--nstates 2.5 --s0 1 --s1 1");
  EXPECT_NE(message.find("token 1 '--nstates'"), std::string::npos) << message;
  EXPECT_NE(message.find("'2.5'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, MissingState) {
  auto message = read_error("--nstates 3 --s0 1 --s1 1");
  EXPECT_NE(message.find("token 1 '--nstates'"), std::string::npos) << message;
  EXPECT_NE(message.find("'--s2' is missing"), std::string::npos) << message;
}

TEST(FsmReaderErrors, StateIndexBeyondK) {
  auto message = read_error("--nstates 2 --s0 1 --s1 1 --s2 1");
  EXPECT_NE(message.find("token 7 '--s2'"), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
}

TEST(FsmReaderErrors, StatesOutOfOrder) {
  auto message = read_error("--nstates 2 --s1 1 --s0 1");
  EXPECT_NE(message.find("token 3 '--s1'"), std::string::npos) << message;
  EXPECT_NE(message.find("out of order"), std::string::npos) << message;
}

TEST(FsmReaderErrors, RepeatedState) {
  auto message = read_error("--nstates 2 --s0 1 --s1 1 --s1 2");
  EXPECT_NE(message.find("token 7 '--s1'"), std::string::npos) << message;
  EXPECT_NE(message.find("repeated"), std::string::npos) << message;
}

TEST(FsmReaderErrors, BehaviourSix) {
  EXPECT_EQ(read_error("--nstates 1 --s0 6"), "token 3 '--s0': expected a behaviour id 0..5, got '6'");
}

TEST(FsmReaderErrors, ConditionSix) {
  // the visualisation tool's "Light" condition
  EXPECT_EQ(read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 6 --p0x0 1 --s1 1"),
            "token 9 '--c0x0': expected a condition id 0..5, got '6'");
}

TEST(FsmReaderErrors, NonIntegralBehaviour) {
  auto message = read_error("--nstates 1 --s0 2.5");
  EXPECT_NE(message.find("token 3 '--s0'"), std::string::npos) << message;
  EXPECT_NE(message.find("'2.5'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, NonIntegralTarget) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 2.5 --c0x0 5 --p0x0 1 --s1 1");
  EXPECT_NE(message.find("token 7 '--n0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("got '2.5'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, ExampleArgosDefaultTargetIsOutOfRangeWithLegacyHint) {
  // C23: §6.1 with --n0x0 1 is index 1 of the one-element list [1]
  auto message = read_error(
      "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 1 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
      "--n1x1 0 --c1x1 1 --p1x1 1");
  EXPECT_NE(message.find("token 9 '--n0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("0..0"), std::string::npos) << message;
  EXPECT_NE(message.find("got '1'"), std::string::npos) << message;
  EXPECT_NE(message.find("absolute target index? see named dialect / legacy mode"), std::string::npos) << message;
}

TEST(FsmReaderErrors, AnyEdgeOfAOneStateMachineIsOutOfRange) {
  auto message = read_error("--nstates 1 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5");
  EXPECT_NE(message.find("token 7 '--n0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("absolute target index?"), std::string::npos) << message;
}

TEST(FsmReaderErrors, NegativeTarget) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 -1 --c0x0 5 --p0x0 0.5 --s1 1");
  EXPECT_NE(message.find("token 7 '--n0x0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, MissingRwmForExploration) {
  auto message = read_error("--nstates 1 --s0 0");
  EXPECT_NE(message.find("token 3 '--s0'"), std::string::npos) << message;
  EXPECT_NE(message.find("'--rwm0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, MissingAttForAttraction) {
  auto message = read_error("--nstates 1 --s0 4");
  EXPECT_NE(message.find("'--att0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, MissingPForAnyCondition) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --s1 1");
  EXPECT_NE(message.find("token 9 '--c0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("'--p0x0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, MissingWForNeighborsCount) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --s1 1");
  EXPECT_NE(message.find("token 9 '--c0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("'--w0x0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, RwmZeroAndHundredOneAreOutsideTheDesignSpace) {
  for (const char* value : {"0", "101", "50.5"}) {
    auto message = read_error(std::string("--nstates 1 --s0 0 --rwm0 ") + value);
    EXPECT_NE(message.find("token 5 '--rwm0'"), std::string::npos) << message;
    EXPECT_NE(message.find("integer 1..100"), std::string::npos) << message;
    EXPECT_NE(message.find(std::string("got '") + value + "'"), std::string::npos) << message;
  }
}

TEST(FsmReaderErrors, DesignSpaceBoundsAreInclusive) {
  EXPECT_TRUE(read_fsm("--nstates 1 --s0 0 --rwm0 1").ok());
  EXPECT_TRUE(read_fsm("--nstates 1 --s0 0 --rwm0 100").ok());
  EXPECT_TRUE(read_fsm("--nstates 1 --s0 4 --att0 1").ok());
  EXPECT_TRUE(read_fsm("--nstates 1 --s0 5 --rep0 5").ok());
  EXPECT_TRUE(read_fsm("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 10 --w0x0 0 --s1 1").ok());
  EXPECT_TRUE(read_fsm("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 4 --p0x0 1 --w0x0 20 --s1 1").ok());
  EXPECT_TRUE(read_fsm("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 0 --p0x0 0 --s1 1").ok());
}

TEST(FsmReaderErrors, AttFivePointFive) {
  auto message = read_error("--nstates 1 --s0 4 --att0 5.5");
  EXPECT_NE(message.find("token 5 '--att0'"), std::string::npos) << message;
  EXPECT_NE(message.find("real [1, 5]"), std::string::npos) << message;
  EXPECT_NE(message.find("got '5.5'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, ProbabilityAboveOne) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 1.2 --s1 1");
  EXPECT_NE(message.find("token 11 '--p0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("real [0, 1]"), std::string::npos) << message;
}

TEST(FsmReaderErrors, XiEleven) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 11 --w0x0 1 --s1 1");
  EXPECT_NE(message.find("token 11 '--p0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("integer 1..10"), std::string::npos) << message;
}

TEST(FsmReaderErrors, EtaNegative) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 4 --p0x0 3 --w0x0 -1 --s1 1");
  EXPECT_NE(message.find("token 13 '--w0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("real [0, 20]"), std::string::npos) << message;
}

TEST(FsmReaderErrors, EightBitOverflowIsAnErrorEvenWhenLenient) {
  FsmReadOptions lenient;
  lenient.lenient = true;
  auto message = read_error("--nstates 1 --s0 0 --rwm0 300", lenient);
  EXPECT_NE(message.find("token 5 '--rwm0'"), std::string::npos) << message;
  EXPECT_NE(message.find("8-bit"), std::string::npos) << message;
  message = read_error("--nstates 1 --s0 4 --att0 -2", lenient);
  EXPECT_NE(message.find("token 5 '--att0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, DuplicateTokenInASlice) {
  auto message = read_error("--nstates 1 --s0 0 --rwm0 5 --rwm0 6");
  EXPECT_NE(message.find("token 7 '--rwm0'"), std::string::npos) << message;
  EXPECT_NE(message.find("duplicate"), std::string::npos) << message;
  EXPECT_NE(message.find("token 5"), std::string::npos) << message;
}

TEST(FsmReaderErrors, DuplicateConditionInAnEdgeSlice) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --c0x0 5 --s1 1");
  EXPECT_NE(message.find("token 13 '--c0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("duplicate"), std::string::npos) << message;
}

TEST(FsmReaderErrors, UnknownFlag) {
  // Gianduja's --brd0
  auto message = read_error("--nstates 1 --s0 1 --brd0 3");
  EXPECT_NE(message.find("token 5 '--brd0'"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown flag"), std::string::npos) << message;
}

TEST(FsmReaderErrors, StrayValue) {
  auto message = read_error("--nstates 1 --s0 1 7");
  EXPECT_NE(message.find("token 5 '7'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, TooManyEdges) {
  auto message = read_error("--nstates 2 --s0 1 --n0 5 --s1 1");
  EXPECT_EQ(message, "token 5 '--n0': expected a number of edges 0..4, got '5'");
}

TEST(FsmReaderErrors, AnnouncedEdgeMissing) {
  auto message = read_error("--nstates 2 --s0 1 --n0 2 --n0x0 0 --c0x0 5 --p0x0 0.5 --s1 1");
  EXPECT_NE(message.find("token 5 '--n0'"), std::string::npos) << message;
  EXPECT_NE(message.find("'--n0x1' is missing"), std::string::npos) << message;
}

TEST(FsmReaderErrors, EdgeBeyondTheAnnouncedCount) {
  auto message =
      read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 5 --p0x0 0.5 --n0x1 0 --c0x1 5 --p0x1 0.5 --s1 1");
  EXPECT_NE(message.find("token 13 '--n0x1'"), std::string::npos) << message;
  EXPECT_NE(message.find("edge index 1 out of range"), std::string::npos) << message;
}

TEST(FsmReaderErrors, EdgeFlagOutsideItsSlice) {
  // --p0x0 before --n0x0 is in no edge slice, so no lookup consumes it
  auto message = read_error("--nstates 2 --s0 1 --p0x0 0.5 --n0 1 --n0x0 0 --c0x0 5 --s1 1");
  EXPECT_NE(message.find("token 11 '--c0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("'--p0x0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, BehaviourParamInAnotherStateSlice) {
  auto message = read_error("--nstates 2 --s0 1 --s1 0 --rwm1 5 --rwm0 5");
  EXPECT_NE(message.find("token 9 '--rwm0'"), std::string::npos) << message;
  EXPECT_NE(message.find("slice of state 1"), std::string::npos) << message;
}

TEST(FsmReaderErrors, GarbageValue) {
  auto message = read_error("--nstates 1 --s0 0 --rwm0 abc");
  EXPECT_NE(message.find("token 5 '--rwm0'"), std::string::npos) << message;
  EXPECT_NE(message.find("got 'abc'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, MissingValueAtTheEnd) {
  auto message = read_error("--nstates 1 --s0 0 --rwm0");
  EXPECT_NE(message.find("token 5 '--rwm0'"), std::string::npos) << message;
  EXPECT_NE(message.find("end of input"), std::string::npos) << message;
}

TEST(FsmReaderErrors, MissingBehaviourValue) {
  auto message = read_error("--nstates 1 --s0 --rwm0 5");
  EXPECT_NE(message.find("token 3 '--s0'"), std::string::npos) << message;
  EXPECT_NE(message.find("got '--rwm0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, NamesInANumericStringPointToTheNamedDialect) {
  auto message = read_error("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 black-floor --p0x0 1 --s1 1");
  EXPECT_NE(message.find("token 9 '--c0x0'"), std::string::npos) << message;
  EXPECT_NE(message.find("named dialect"), std::string::npos) << message;
  FsmReadOptions numeric;
  numeric.dialect = FsmDialect::Numeric;
  message = read_error(kFig2Named, numeric);
  EXPECT_NE(message.find("token 3 '--s0'"), std::string::npos) << message;
}

TEST(FsmReaderErrors, PaperFlagInANumericString) {
  auto message = read_error("--nstates 1 --s0 4 --att0 2 --alpha0 2");
  EXPECT_NE(message.find("token 7 '--alpha0'"), std::string::npos) << message;
  EXPECT_NE(message.find("paper-dialect"), std::string::npos) << message;
}

// ---- lenient mode ------------------------------------------------------------------------------

FsmReadOptions lenient_options() {
  FsmReadOptions options;
  options.lenient = true;
  return options;
}

TEST(FsmReaderLenient, UnknownFlagBecomesAWarningAndIsIgnored) {
  auto r = read_ok("--nstates 1 --s0 1 --brd0 3", lenient_options());
  EXPECT_EQ(r.fsm, read_ok("--nstates 1 --s0 1").fsm);
  ASSERT_EQ(r.warnings.size(), 1u);  // the flag and its value give one warning
  EXPECT_NE(r.warnings[0].find("token 5 '--brd0'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("ignored"), std::string::npos) << r.warnings[0];
}

TEST(FsmReaderLenient, OutOfSpaceValueBecomesAWarningAndIsKept) {
  // rwm = 0 from the visualisation tool: one-step turns in AutoMoDe
  auto r = read_ok("--nstates 1 --s0 0 --rwm0 0", lenient_options());
  EXPECT_EQ(r.fsm.states[0].params, params({{"rwm", 0}}));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("token 5 '--rwm0'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("design space"), std::string::npos) << r.warnings[0];

  auto eta = read_ok("--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4.5 --w0x0 -1 --s1 1", lenient_options());
  EXPECT_EQ(eta.fsm.states[0].edges[0].params, params({{"p", 4.5}, {"w", -1}}));
  EXPECT_EQ(eta.warnings.size(), 2u);
}

TEST(FsmReaderLenient, StructuralErrorsStayErrors) {
  EXPECT_FALSE(read_fsm("--nstates 5 --s0 1", lenient_options()).ok());
  EXPECT_FALSE(read_fsm("--nstates 1 --s0 0 --rwm0 5 --rwm0 6", lenient_options()).ok());
  EXPECT_FALSE(read_fsm("--nstates 1 --s0 0", lenient_options()).ok());
  EXPECT_FALSE(read_fsm("--nstates 1 --s0 0 --rwm0 abc", lenient_options()).ok());
  EXPECT_FALSE(read_fsm("--nstates 2 --s0 1 --n0 1 --n0x0 1 --c0x0 5 --p0x0 0.5 --s1 1", lenient_options()).ok());
}

}  // namespace
}  // namespace automode
