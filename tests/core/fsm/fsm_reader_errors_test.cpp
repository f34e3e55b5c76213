// The malformed strings of modules-and-fsm.md §5.3: each error names the token and its place.
#include "core/fsm/fsm_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "core/fsm/fsm_writer.h"
#include "fsm_reader_test_support.h"

namespace automode {
namespace {

using namespace fsm_testing;

TEST(FsmReaderErrors, EmptyString) { EXPECT_NE(read_error("  \n ").find("empty"), std::string::npos); }

// issue 14 F9: control characters, binary bytes and huge tokens were echoed whole
TEST(FsmReaderErrors, TokensInMessagesArePrintableAndShort) {
  const std::string m = read_error("--nstates 1 --s0 \x01\xff");
  EXPECT_NE(m.find("'\\x01\\xff'"), std::string::npos) << m;
  const std::string big = read_error("--nstates 1 --s0 " + std::string(200000, '9'));
  EXPECT_LT(big.size(), 300u);
  EXPECT_NE(big.find("… (200000 bytes)"), std::string::npos) << big;
}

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
