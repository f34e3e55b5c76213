// fsm_problems: every violation of the paper's design space at once, each with its place, and the
// warnings a designer wants (unreachable states, no initial state).
#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_validator.h"

namespace automode {
namespace {

bool has(const std::vector<FsmIssue>& issues, bool error, int state, int edge, const std::string& part) {
  for (const FsmIssue& i : issues)
    if (i.error == error && i.state == state && i.edge == edge && i.message.find(part) != std::string::npos) return true;
  return false;
}

TEST(FsmProblems, ListsEveryViolationWithItsPlace) {
  // five states, one with five edges, a self-loop, a value out of range, a missing parameter
  Pfsm fsm;
  for (int i = 0; i < 5; ++i) fsm.states.push_back(PfsmState{1, {}, {}});
  for (int j = 0; j < 5; ++j) fsm.states[0].edges.push_back(PfsmEdge{1, 5, ModuleParams{{{"p", 0.5}}}});
  fsm.states[1].edges.push_back(PfsmEdge{1, 5, ModuleParams{{{"p", 0.5}}}});
  fsm.states[2] = PfsmState{0, ModuleParams{{{"rwm", 150}}}, {}};
  fsm.states[3].edges.push_back(PfsmEdge{0, 3, ModuleParams{{{"p", 4}}}});  // neighbour count without w
  const auto issues = fsm_problems(fsm);
  EXPECT_TRUE(has(issues, true, -1, -1, "5 states"));
  EXPECT_TRUE(has(issues, true, 0, -1, "5 outgoing edges"));
  EXPECT_TRUE(has(issues, true, 1, 0, "self-loop"));
  EXPECT_TRUE(has(issues, true, 2, -1, "rwm = 150 outside the design space (integer 1..100)"));
  EXPECT_TRUE(has(issues, true, 3, 0, "needs parameter w"));
  // S2, S3 and S4 have no way in from S0 (only S0 → S1 and S1 → S1)
  EXPECT_TRUE(has(issues, false, 2, -1, "unreachable"));
  EXPECT_TRUE(has(issues, false, 3, -1, "unreachable"));
  EXPECT_TRUE(has(issues, false, 4, -1, "unreachable"));
  EXPECT_FALSE(has(issues, false, 1, -1, "unreachable"));
}

TEST(FsmProblems, AValidReachableFsmHasNone) {
  auto read = read_fsm(
      "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
      "--n1x1 0 --c1x1 1 --p1x1 1");
  ASSERT_TRUE(read.ok());
  EXPECT_TRUE(fsm_problems(read->fsm).empty());
}

TEST(FsmProblems, NoStateMeansNoInitialState) {
  const auto issues = fsm_problems(Pfsm{});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_TRUE(issues[0].error);
  EXPECT_NE(issues[0].message.find("no initial state"), std::string::npos);
}

TEST(FsmProblems, ValidatorIssuesNameTheirPlace) {
  Pfsm fsm{{PfsmState{1, {}, {PfsmEdge{0, 5, ModuleParams{{{"p", 2}}}}}}}};
  const auto issues = validate_fsm(fsm);
  ASSERT_FALSE(issues.empty());
  for (const FsmIssue& i : issues) {
    EXPECT_EQ(i.state, 0) << i.message;
    EXPECT_EQ(i.edge, 0) << i.message;
  }
}

}  // namespace
}  // namespace automode
