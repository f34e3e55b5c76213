// Deployment of a PFSM with AutoMoDe: the canonical string of modules-and-fsm.md §5 and the limits of §5.3.
#include "core/fsm/automode_export.h"

#include <gtest/gtest.h>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/reference_fsms.h"

namespace automode {
namespace {

Pfsm read(const std::string& text, bool lenient = false) {
  FsmReadOptions o;
  o.lenient = lenient;
  auto r = read_fsm(text, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r->fsm;
}

TEST(AutomodeExport, Fig2GivesTheCanonicalStringOfSpec61) {
  // §6.1: the named dialect's absolute target 1 of state 0 becomes skip-self index 0
  const Pfsm fsm = read(
      "--nstates 2 --s0 attraction --alpha0 5 --n0 1 --n0x0 1 --c0x0 black-floor --beta0x0 1 --s1 stop --n1 2 "
      "--n1x0 0 --c1x0 fixed-probability --beta1x0 0.25 --n1x1 0 --c1x1 gray-floor --beta1x1 1");
  auto s = automode_fsm_string(fsm);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(*s,
            "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
            "--n1x1 0 --c1x1 1 --p1x1 1");
  EXPECT_EQ(*s, kFig2Fsm);
}

TEST(AutomodeExport, FourStatesKeepSkipSelfTargetsOfSpec64) {
  const std::string spec64 =
      "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
      "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
      "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20";
  const Pfsm fsm = read(spec64);
  // absolute targets in the model: state 0 → 3, state 1 → 0 and 3, state 2 → 3, state 3 → 1
  EXPECT_EQ(fsm.states[0].edges[0].target, 3);
  EXPECT_EQ(fsm.states[3].edges[0].target, 1);
  auto s = automode_fsm_string(fsm);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(*s, spec64);
}

TEST(AutomodeExport, OneStateWithoutEdges) {
  auto s = automode_fsm_string(read("--nstates 1 --s0 0 --rwm0 20"));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(*s, "--nstates 1 --s0 0 --rwm0 20");
}

PfsmState stop_state(std::vector<PfsmEdge> edges = {}) { return PfsmState{1, {}, std::move(edges)}; }
PfsmEdge to(int target) { return PfsmEdge{target, 5, ModuleParams{{{"p", 0.5}}}}; }

TEST(AutomodeExport, MoreThanFourStatesIsRefused) {
  Pfsm fsm;
  for (int i = 0; i < 5; ++i) fsm.states.push_back(stop_state({to((i + 1) % 5)}));
  auto s = automode_fsm_string(fsm);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("5 states"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("1..4"), std::string::npos) << s.error().message;
}

TEST(AutomodeExport, MoreThanFourEdgesIsRefused) {
  Pfsm fsm{{stop_state({to(1), to(1), to(1), to(1), to(1)}), stop_state()}};
  auto s = automode_fsm_string(fsm);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("5 outgoing edges"), std::string::npos) << s.error().message;
}

TEST(AutomodeExport, ValuesOutsideTheModuleRangesAreRefusedEvenWhenReadLeniently) {
  // rwm ∈ [1, 100], att ∈ [1, 5], β ∈ [0, 1], ξ ∈ [1, 10], η ∈ [0, 20] (§5.3, §8)
  for (const char* text : {"--nstates 1 --s0 0 --rwm0 0", "--nstates 1 --s0 4 --att0 7",
                           "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1.5 --s1 1",
                           "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 3 --p0x0 11 --w0x0 1 --s1 1",
                           "--nstates 2 --s0 1 --n0 1 --n0x0 0 --c0x0 4 --p0x0 2 --w0x0 25 --s1 1"}) {
    auto s = automode_fsm_string(read(text, /*lenient=*/true));
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.error().message.find("outside the design space"), std::string::npos) << s.error().message;
    EXPECT_NE(s.error().message.find("not deployable with AutoMoDe"), std::string::npos);
  }
}

TEST(AutomodeExport, SelfLoopsUnknownModulesAndMissingParametersAreRefused) {
  auto self = automode_fsm_string(Pfsm{{stop_state({to(0)}), stop_state()}});
  ASSERT_FALSE(self.ok());
  EXPECT_NE(self.error().message.find("self-loop"), std::string::npos);

  auto unknown = automode_fsm_string(Pfsm{{PfsmState{6, {}, {}}}});
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("behaviour id 6"), std::string::npos);

  auto missing = automode_fsm_string(Pfsm{{PfsmState{0, {}, {}}}});  // Exploration without rwm
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("rwm"), std::string::npos);
}

}  // namespace
}  // namespace automode
