#include "core/fsm/fsm_validator.h"

#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"

namespace automode {
namespace {

Pfsm read(std::string_view text, bool lenient = false) {
  FsmReadOptions options;
  options.lenient = lenient;
  auto r = read_fsm(text, options);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? r->fsm : Pfsm{};
}

int count(const std::vector<FsmIssue>& issues, bool error) {
  int n = 0;
  for (const auto& issue : issues) n += issue.error == error;
  return n;
}

// the single error of issues, or a failure
std::string only_error(const std::vector<FsmIssue>& issues) {
  EXPECT_EQ(count(issues, true), 1);
  for (const auto& issue : issues)
    if (issue.error) return issue.message;
  return {};
}

PfsmState stop_to(int target, int condition, ModuleParams params) {
  return PfsmState{1, {}, {PfsmEdge{target, condition, std::move(params)}}};
}

TEST(FsmValidator, ExamplesOfTheSpecAreValid) {
  for (const char* s :
       {"--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
        "--n1x1 0 --c1x1 1 --p1x1 1",
        "--nstates 3 --s0 0 --rwm0 50 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.8 --n0x1 1 --c0x1 3 --p0x1 4 --w0x1 10.5 "
        "--s1 1 --n1 1 --n1x0 1 --c1x0 5 --p1x0 0.1 --s2 2",
        "--nstates 1 --s0 0 --rwm0 20",
        "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
        "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
        "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20"})
    EXPECT_TRUE(validate_fsm(read(s)).empty()) << s;
}

TEST(FsmValidator, StateCountMustBeOneToMax) {
  EXPECT_NE(only_error(validate_fsm(Pfsm{})).find("0 states"), std::string::npos);
  Pfsm five{std::vector<PfsmState>(5, PfsmState{1, {}, {}})};
  EXPECT_NE(only_error(validate_fsm(five)).find("expected 1..4"), std::string::npos);
  EXPECT_TRUE(validate_fsm(five, 5).empty());
  Pfsm three{std::vector<PfsmState>(3, PfsmState{1, {}, {}})};
  EXPECT_EQ(count(validate_fsm(three, 2), true), 1);
}

TEST(FsmValidator, EdgeCountMustBeZeroToMax) {
  PfsmState many{1, {}, std::vector<PfsmEdge>(5, PfsmEdge{1, 5, ModuleParams{{{"p", 0.5}}}})};
  Pfsm m{{many, PfsmState{1, {}, {}}}};
  auto message = only_error(validate_fsm(m));
  EXPECT_NE(message.find("state 0"), std::string::npos) << message;
  EXPECT_NE(message.find("5 outgoing edges"), std::string::npos) << message;
  EXPECT_TRUE(validate_fsm(m, 4, 5).empty());
}

TEST(FsmValidator, TargetsInRangeAndNoSelfLoops) {
  Pfsm out{{stop_to(2, 5, ModuleParams{{{"p", 0.5}}}), PfsmState{1, {}, {}}}};
  auto message = only_error(validate_fsm(out));
  EXPECT_NE(message.find("edge 0x0"), std::string::npos) << message;
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;

  Pfsm loop{{stop_to(0, 5, ModuleParams{{{"p", 0.5}}}), PfsmState{1, {}, {}}}};
  message = only_error(validate_fsm(loop));
  EXPECT_NE(message.find("edge 0x0"), std::string::npos) << message;
  EXPECT_NE(message.find("self-loop"), std::string::npos) << message;
}

TEST(FsmValidator, ModuleIdsMustBeAutoMoDeIds) {
  Pfsm beh{{PfsmState{6, {}, {}}}};
  EXPECT_NE(only_error(validate_fsm(beh)).find("behaviour id 6"), std::string::npos);
  Pfsm cond{{stop_to(1, 6, {}), PfsmState{1, {}, {}}}};
  EXPECT_NE(only_error(validate_fsm(cond)).find("condition id 6"), std::string::npos);
}

TEST(FsmValidator, RequiredParamsMustBePresent) {
  auto message = only_error(validate_fsm(Pfsm{{PfsmState{0, {}, {}}}}));
  EXPECT_NE(message.find("state 0 (Exploration)"), std::string::npos) << message;
  EXPECT_NE(message.find("rwm"), std::string::npos) << message;

  Pfsm no_w{{stop_to(1, 3, ModuleParams{{{"p", 4}}}), PfsmState{1, {}, {}}}};
  message = only_error(validate_fsm(no_w));
  EXPECT_NE(message.find("edge 0x0 (NeighborsCount)"), std::string::npos) << message;
  EXPECT_NE(message.find("parameter w"), std::string::npos) << message;
}

TEST(FsmValidator, ParamsMustLieInTheDesignSpace) {
  struct Case {
    int behaviour;
    const char* key;
    double value;
    bool ok;
  };
  const Case behaviour_cases[] = {{0, "rwm", 0, false}, {0, "rwm", 1, true},     {0, "rwm", 100, true},
                                  {0, "rwm", 101, false}, {0, "rwm", 50.5, false}, {4, "att", 5, true},
                                  {4, "att", 5.5, false}, {5, "rep", 0.99, false}, {5, "rep", 2.7, true}};
  for (const auto& c : behaviour_cases) {
    Pfsm m{{PfsmState{c.behaviour, ModuleParams{{{c.key, c.value}}}, {}}}};
    auto issues = validate_fsm(m);
    EXPECT_EQ(count(issues, true), c.ok ? 0 : 1) << c.key << " = " << c.value;
    if (!c.ok) {
      EXPECT_NE(issues[0].message.find(c.key), std::string::npos) << issues[0].message;
    }
  }
  const std::pair<ModuleParams, int> edge_cases[] = {
      {ModuleParams{{{"p", 1.2}}}, 5},           {ModuleParams{{{"p", -0.1}}}, 0},
      {ModuleParams{{{"p", 11}, {"w", 1}}}, 3},  {ModuleParams{{{"p", 4.5}, {"w", 1}}}, 4},
      {ModuleParams{{{"p", 4}, {"w", -1}}}, 3},  {ModuleParams{{{"p", 4}, {"w", 20.5}}}, 4}};
  for (const auto& [params, condition] : edge_cases) {
    Pfsm m{{stop_to(1, condition, params), PfsmState{1, {}, {}}}};
    auto message = only_error(validate_fsm(m));
    EXPECT_NE(message.find("edge 0x0"), std::string::npos) << message;
    EXPECT_NE(message.find("design space"), std::string::npos) << message;
  }
}

TEST(FsmValidator, IrrelevantParamIsOnlyAWarning) {
  auto issues = validate_fsm(read("--nstates 2 --s0 1 --rwm0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --w0x0 3 --s1 1"));
  EXPECT_EQ(count(issues, true), 0);
  ASSERT_EQ(count(issues, false), 2);
  EXPECT_NE(issues[0].message.find("state 0 (Stop)"), std::string::npos) << issues[0].message;
  EXPECT_NE(issues[0].message.find("rwm"), std::string::npos) << issues[0].message;
  EXPECT_NE(issues[1].message.find("edge 0x0 (BlackFloor)"), std::string::npos) << issues[1].message;
}

TEST(FsmValidator, UnwritableOrRepeatedKeysAreErrors) {
  Pfsm foo{{PfsmState{1, ModuleParams{{{"foo", 1}}}, {}}}};
  EXPECT_NE(only_error(validate_fsm(foo)).find("'foo'"), std::string::npos);
  Pfsm twice{{PfsmState{0, ModuleParams{{{"rwm", 5}, {"rwm", 6}}}, {}}}};
  EXPECT_NE(only_error(validate_fsm(twice)).find("twice"), std::string::npos);
}

TEST(FsmValidator, LenientReadOutsideTheSpaceFailsValidation) {
  auto issues = validate_fsm(read("--nstates 1 --s0 0 --rwm0 0", true));
  EXPECT_NE(only_error(issues).find("integer 1..100"), std::string::npos);
}

TEST(FsmValidator, DomainText) {
  EXPECT_EQ(describe_domain(*find_behaviour(0)->param("rwm")), "integer 1..100");
  EXPECT_EQ(describe_domain(*find_condition(0)->param("p")), "real [0, 1]");
  EXPECT_EQ(describe_domain(*find_condition(3)->param("w")), "real [0, 20]");
  EXPECT_FALSE(in_design_space(*find_condition(3)->param("p"), 2.5));
  EXPECT_TRUE(in_design_space(*find_condition(3)->param("p"), 2));
}

}  // namespace
}  // namespace automode
