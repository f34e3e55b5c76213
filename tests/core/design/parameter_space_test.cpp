#include "core/design/parameter_space.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"

namespace automode {
namespace {

// §8's candidate example
constexpr const char* kIraceCandidate =
    "--nstates 2 --s0 4 --att0 3.52 --n0 1 --n0x0 0 --c0x0 3 --p0x0 4 --w0x0 10.5 --s1 1 --n1 1 --n1x0 0 --c1x0 0 "
    "--p1x0 0.37";
// modules-and-fsm.md §6.4
constexpr const char* kFourStates =
    "--nstates 4 --s0 5 --rep0 2.7 --n0 1 --n0x0 2 --c0x0 2 --p0x0 0.35 --s1 3 --n1 2 --n1x0 0 --c1x0 4 --p1x0 3 "
    "--w1x0 5.25 --n1x1 2 --c1x1 5 --p1x1 0.05 --s2 0 --rwm2 7 --n2 1 --n2x0 2 --c2x0 0 --p2x0 1 --s3 1 --n3 1 "
    "--n3x0 1 --c3x0 3 --p3x0 2 --w3x0 20";

Pfsm read_ok(std::string_view text) {
  auto result = read_fsm(text);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message) << "\n  in: " << text;
  return result.ok() ? result->fsm : Pfsm{};
}

int index_of(const ParameterSpace& space, std::string_view name) {
  auto k = space.find(name);
  EXPECT_TRUE(k.has_value()) << name;
  return k ? *k : 0;
}

std::string collapse_spaces(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == ' ' && !out.empty() && out.back() == ' ') continue;
    out += c;
  }
  return out;
}

bool at_most_two_decimals(double v) { return std::fabs(v * 100 - std::round(v * 100)) < 1e-6; }

TEST(ParameterSpace, DimensionIs133ForFourByFour) {
  const auto space = ParameterSpace::pfsm();
  EXPECT_EQ(space.size(), 133);
  EXPECT_EQ(space.d(), 133);
  EXPECT_EQ(ParameterSpace::pfsm(2, 3).d(), 1 + 5 * 2 + 7 * 2 * 3);
  EXPECT_EQ(ParameterSpace::pfsm(6, 5).d(), 1 + 5 * 6 + 7 * 6 * 5);
}

TEST(ParameterSpace, TableOrderNamesAndSwitches) {
  const auto space = ParameterSpace::pfsm();
  const std::vector<std::pair<std::string, std::string>> first{
      {"NumStates", "--nstates"}, {"S0", "--s0"},     {"RWM0", "--rwm0"},   {"ATT0", "--att0"}, {"REP0", "--rep0"},
      {"NumConnections0", "--n0"}, {"N0x0", "--n0x0"}, {"C0x0", "--c0x0"},   {"P0x0", "--p0x0"}, {"B0x0", "--p0x0"},
      {"W0x0", "--w0x0"},          {"BI0x0", "--p0x0"}, {"WI0x0", "--w0x0"}, {"N0x1", "--n0x1"}};
  for (size_t n = 0; n < first.size(); ++n) {
    EXPECT_EQ(space.parameter(static_cast<int>(n)).name, first[n].first);
    EXPECT_EQ(space.parameter(static_cast<int>(n)).flag, first[n].second);
  }
  // state blocks of 5 + 7E parameters
  EXPECT_EQ(space.parameter(34).name, "S1");
  EXPECT_EQ(space.parameter(132).name, "WI3x3");
}

TEST(ParameterSpace, TypesDomainsAndConditionsOfTheTable) {
  const auto space = ParameterSpace::pfsm();
  using T = SpaceParameterType;
  struct Row {
    const char* name;
    T type;
    double lb, ub;
  };
  for (const Row& r : {Row{"NumStates", T::Integer, 1, 4}, Row{"RWM2", T::Integer, 1, 100}, Row{"ATT1", T::Real, 1, 5},
                       Row{"REP3", T::Real, 1, 5}, Row{"NumConnections1", T::Integer, 1, 4}, Row{"N1x2", T::Integer, 0, 2},
                       Row{"P0x3", T::Real, 0, 1}, Row{"B2x1", T::Integer, 1, 10}, Row{"W2x1", T::Real, 0, 20},
                       Row{"BI3x0", T::Integer, 1, 10}, Row{"WI3x0", T::Real, 0, 20}}) {
    const auto& p = space.parameter(index_of(space, r.name));
    EXPECT_EQ(p.type, r.type) << r.name;
    EXPECT_EQ(p.lb, r.lb) << r.name;
    EXPECT_EQ(p.ub, r.ub) << r.name;
  }
  const auto& s = space.parameter(index_of(space, "S2"));
  EXPECT_EQ(s.type, T::Categorical);
  EXPECT_EQ(s.levels, (std::vector<std::string>{"0", "1", "2", "3", "4", "5"}));
  EXPECT_EQ(space.parameter(index_of(space, "C1x1")).levels.size(), 6u);
  const auto& n = space.parameter(index_of(space, "N1x2"));
  ASSERT_TRUE(n.upper_from.has_value());
  EXPECT_EQ(n.upper_from->parent, index_of(space, "NumStates"));
  EXPECT_EQ(n.upper_from->offset, -2);

  // activity, evaluated on values already set
  const int ns = index_of(space, "NumStates");
  Configuration c(133);
  EXPECT_TRUE(space.is_active(ns, c));
  EXPECT_FALSE(space.is_active(index_of(space, "S0"), c));  // NA parent
  c[static_cast<size_t>(ns)] = 1;
  EXPECT_TRUE(space.is_active(index_of(space, "S0"), c));
  EXPECT_FALSE(space.is_active(index_of(space, "S1"), c));
  EXPECT_FALSE(space.is_active(index_of(space, "NumConnections0"), c));
  c[static_cast<size_t>(ns)] = 2;
  EXPECT_TRUE(space.is_active(index_of(space, "NumConnections0"), c));
  EXPECT_TRUE(space.is_active(index_of(space, "NumConnections1"), c));
  EXPECT_FALSE(space.is_active(index_of(space, "NumConnections2"), c));
  EXPECT_EQ(space.bounds(index_of(space, "N0x0"), c), (std::pair<double, double>{0, 0}));
  c[static_cast<size_t>(ns)] = 4;
  EXPECT_EQ(space.bounds(index_of(space, "N0x0"), c), (std::pair<double, double>{0, 2}));
  const int cond = index_of(space, "C0x0");
  for (int id = 0; id < 6; ++id) {
    c[static_cast<size_t>(cond)] = id;
    EXPECT_EQ(space.is_active(index_of(space, "P0x0"), c), id == 0 || id == 1 || id == 2 || id == 5);
    EXPECT_EQ(space.is_active(index_of(space, "B0x0"), c), id == 3);
    EXPECT_EQ(space.is_active(index_of(space, "W0x0"), c), id == 3);
    EXPECT_EQ(space.is_active(index_of(space, "BI0x0"), c), id == 4);
    EXPECT_EQ(space.is_active(index_of(space, "WI0x0"), c), id == 4);
  }
}

TEST(ParameterSpace, SamplingOrderFollowsTheDependencyChain) {
  const auto space = ParameterSpace::pfsm();
  auto order = space.sampling_order();
  ASSERT_EQ(order.size(), 133u);
  std::vector<int> position(133);
  for (size_t n = 0; n < order.size(); ++n) position[static_cast<size_t>(order[n])] = static_cast<int>(n);
  auto pos = [&](const char* name) { return position[static_cast<size_t>(index_of(space, name))]; };
  EXPECT_EQ(pos("NumStates"), 0);
  EXPECT_LT(pos("S3"), pos("RWM0"));
  EXPECT_LT(pos("REP3"), pos("NumConnections0"));
  EXPECT_LT(pos("NumConnections3"), pos("N0x0"));
  EXPECT_LT(pos("N3x3"), pos("C0x0"));
  EXPECT_LT(pos("C3x3"), pos("P0x0"));
  EXPECT_LT(pos("P0x0"), pos("B0x0"));
}

TEST(ParameterSpace, IraceCandidateExampleRoundTrips) {
  const auto space = ParameterSpace::pfsm();
  const Pfsm fsm = read_ok(kIraceCandidate);
  auto config = space.from_pfsm(fsm);
  ASSERT_TRUE(config.ok()) << config.error().message;
  EXPECT_TRUE(space.contains(*config));
  EXPECT_EQ(space.to_fsm_string(*config), kIraceCandidate);
  EXPECT_EQ(space.to_pfsm(*config), fsm);
  EXPECT_EQ(*(*config)[static_cast<size_t>(index_of(space, "ATT0"))], 3.52);
  EXPECT_EQ(*(*config)[static_cast<size_t>(index_of(space, "B0x0"))], 4);
  EXPECT_FALSE((*config)[static_cast<size_t>(index_of(space, "P0x0"))].has_value());
  EXPECT_FALSE((*config)[static_cast<size_t>(index_of(space, "S2"))].has_value());
}

TEST(ParameterSpace, FourStateExampleRoundTripsWithSkipSelfTargets) {
  const auto space = ParameterSpace::pfsm();
  const Pfsm fsm = read_ok(kFourStates);
  auto config = space.from_pfsm(fsm);
  ASSERT_TRUE(config.ok()) << config.error().message;
  EXPECT_EQ(space.to_fsm_string(*config), kFourStates);
  // state 3's edge: written 1 (skip-self), absolute target 1
  EXPECT_EQ(*(*config)[static_cast<size_t>(index_of(space, "N3x0"))], 1);
  EXPECT_EQ(space.to_pfsm(*config).states[3].edges[0].target, 1);
  EXPECT_EQ(space.to_pfsm(*config).states[0].edges[0].target, 3);
}

TEST(ParameterSpace, OneStateMachine) {
  const auto space = ParameterSpace::pfsm();
  auto config = space.from_pfsm(read_ok("--nstates 1 --s0 0 --rwm0 20"));
  ASSERT_TRUE(config.ok());
  EXPECT_EQ(space.to_fsm_string(*config), "--nstates 1 --s0 0 --rwm0 20");
}

TEST(ParameterSpace, MachinesOutsideTheSpaceAreRefused) {
  const auto space = ParameterSpace::pfsm();
  // a state without edges in a 3-state machine (legal grammar, §6.2) has no NumConnections value
  auto absorbing = space.from_pfsm(read_ok(
      "--nstates 3 --s0 0 --rwm0 50 --n0 1 --n0x0 0 --c0x0 0 --p0x0 0.8 --s1 1 --n1 1 --n1x0 1 --c1x0 5 --p1x0 0.1 --s2 2"));
  ASSERT_FALSE(absorbing.ok());
  EXPECT_NE(absorbing.error().message.find("state 2"), std::string::npos);
  Pfsm self_loop{{PfsmState{1, {}, {PfsmEdge{0, 5, ModuleParams{{{"p", 0.5}}}}}}, PfsmState{1, {}, {PfsmEdge{0, 5, ModuleParams{{{"p", 0.5}}}}}}}};
  auto loop = space.from_pfsm(self_loop);
  ASSERT_FALSE(loop.ok());
  EXPECT_NE(loop.error().message.find("target 0"), std::string::npos);
  Pfsm missing{{PfsmState{0, {}, {}}}};
  EXPECT_FALSE(space.from_pfsm(missing).ok());
  Pfsm out_of_range{{PfsmState{0, ModuleParams{{{"rwm", 101}}}, {}}}};
  auto range = space.from_pfsm(out_of_range);
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().message.find("RWM0"), std::string::npos);
  EXPECT_FALSE(space.from_pfsm(Pfsm{std::vector<PfsmState>(5, PfsmState{1, {}, {}})}).ok());
  EXPECT_FALSE(space.from_pfsm(Pfsm{}).ok());
}

TEST(ParameterSpace, IrrelevantModuleParametersAreDropped) {
  const auto space = ParameterSpace::pfsm();
  Pfsm stop{{PfsmState{1, ModuleParams{{{"rwm", 5}}}, {}}}};
  auto config = space.from_pfsm(stop);
  ASSERT_TRUE(config.ok());
  EXPECT_EQ(space.to_fsm_string(*config), "--nstates 1 --s0 1");
}

TEST(ParameterSpace, ValidateNamesEveryProblem) {
  const auto space = ParameterSpace::pfsm();
  auto config = *space.from_pfsm(read_ok(kIraceCandidate));
  config[static_cast<size_t>(index_of(space, "S3"))] = 2;          // inactive with a value
  config[static_cast<size_t>(index_of(space, "W0x0"))] = 20.5;     // out of range
  config[static_cast<size_t>(index_of(space, "P1x0"))].reset();    // active without value
  config[static_cast<size_t>(index_of(space, "N0x0"))] = 1;        // above NumStates − 2
  const auto problems = space.validate(config);
  EXPECT_EQ(problems.size(), 4u);
  EXPECT_FALSE(space.contains(config));
  EXPECT_FALSE(space.contains(Configuration(3)));
}

TEST(ParameterSpace, UniformSamplesParseAndLieInTheSpace) {
  const auto space = ParameterSpace::pfsm();
  RandomStream rng(7, StreamKind::Pseudo, 0);
  std::map<int, int> num_states;
  int one_state = 0, rwm_checked = 0;
  const int ns = index_of(space, "NumStates");
  for (int n = 0; n < 10000; ++n) {
    const Configuration c = space.sample_uniform(rng);
    ASSERT_TRUE(space.contains(c)) << space.validate(c).front();
    const std::string text = space.to_fsm_string(c);
    auto read = read_fsm(text);
    ASSERT_TRUE(read.ok()) << read.error().message << "\n  in: " << text;
    EXPECT_TRUE(read->warnings.empty()) << text;
    EXPECT_EQ(write_fsm(read->fsm), text);
    EXPECT_EQ(space.to_pfsm(c), read->fsm);
    auto back = space.from_pfsm(read->fsm);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, c);

    const int k = static_cast<int>(*c[static_cast<size_t>(ns)]);
    ++num_states[k];
    one_state += k == 1;
    for (int i = 0; i < 4; ++i) {
      const auto& s = c[static_cast<size_t>(index_of(space, "S" + std::to_string(i)))];
      EXPECT_EQ(s.has_value(), i < k);
      const auto& rwm = c[static_cast<size_t>(index_of(space, "RWM" + std::to_string(i)))];
      EXPECT_EQ(rwm.has_value(), s.has_value() && *s == 0);
      rwm_checked += rwm.has_value();
      for (int j = 0; j < 4; ++j) {
        const auto& t = c[static_cast<size_t>(index_of(space, "N" + std::to_string(i) + "x" + std::to_string(j)))];
        if (t) {
          EXPECT_GE(*t, 0);
          EXPECT_LE(*t, k - 2);
        }
      }
    }
    for (int p = 0; p < space.size(); ++p) {
      if (c[static_cast<size_t>(p)] && space.parameter(p).type == SpaceParameterType::Real) {
        EXPECT_TRUE(at_most_two_decimals(*c[static_cast<size_t>(p)])) << *c[static_cast<size_t>(p)];
      }
    }
  }
  ASSERT_EQ(num_states.size(), 4u);
  for (const auto& [k, count] : num_states) EXPECT_NEAR(count, 2500, 200) << "NumStates = " << k;
  // one-state machines a quarter of the time: uniform per parameter, not per machine
  EXPECT_NEAR(one_state / 10000.0, 0.25, 0.02);
  EXPECT_GT(rwm_checked, 3000);
}

TEST(ParameterSpace, UniformLevelsAndTargetsAreUniform) {
  const auto space = ParameterSpace::pfsm();
  RandomStream rng(11, StreamKind::Pseudo, 0);
  std::map<int, int> behaviours, targets_in_four, rwm_ends;
  const int s0 = index_of(space, "S0"), ns = index_of(space, "NumStates"), n0x0 = index_of(space, "N0x0");
  const int rwm0 = index_of(space, "RWM0");
  for (int n = 0; n < 20000; ++n) {
    const Configuration c = space.sample_uniform(rng);
    ++behaviours[static_cast<int>(*c[static_cast<size_t>(s0)])];
    if (*c[static_cast<size_t>(ns)] == 4) ++targets_in_four[static_cast<int>(*c[static_cast<size_t>(n0x0)])];
    if (c[static_cast<size_t>(rwm0)]) ++rwm_ends[static_cast<int>(*c[static_cast<size_t>(rwm0)])];
  }
  for (int b = 0; b < 6; ++b) EXPECT_NEAR(behaviours[b], 20000 / 6.0, 250) << b;
  int total = 0;
  for (const auto& [t, count] : targets_in_four) total += count;
  ASSERT_EQ(targets_in_four.size(), 3u);
  for (const auto& [t, count] : targets_in_four) EXPECT_NEAR(count, total / 3.0, 150) << t;
  EXPECT_GT(rwm_ends[1], 0);
  EXPECT_GT(rwm_ends[100], 0);
}

TEST(ParameterSpace, UniformSamplingIsDeterministic) {
  const auto space = ParameterSpace::pfsm();
  RandomStream a(3, StreamKind::Pseudo, 0), b(3, StreamKind::Pseudo, 0);
  for (int n = 0; n < 100; ++n) EXPECT_EQ(space.sample_uniform(a), space.sample_uniform(b));
}

TEST(ParameterSpace, RoundingIsHalfAwayFromZeroToTwoDecimals) {
  const auto space = ParameterSpace::pfsm();
  EXPECT_EQ(space.round_real(3.525), 3.53);
  EXPECT_EQ(space.round_real(-3.525), -3.53);
  EXPECT_EQ(space.round_real(0.374999), 0.37);
  EXPECT_EQ(space.round_real(10.5), 10.5);
}

TEST(ParameterSpace, SimilarityUsesNormalisedDistanceAndNaRules) {
  const auto space = ParameterSpace::pfsm();
  const auto a = *space.from_pfsm(read_ok(kIraceCandidate));
  auto b = a;
  EXPECT_TRUE(space.similar(a, b, 0.01));
  b[static_cast<size_t>(index_of(space, "W0x0"))] = 10.5 + 0.2;  // 0.2/20 = 0.01
  EXPECT_TRUE(space.similar(a, b, 0.01));
  b[static_cast<size_t>(index_of(space, "W0x0"))] = 10.5 + 0.25;
  EXPECT_FALSE(space.similar(a, b, 0.01));
  b = a;
  b[static_cast<size_t>(index_of(space, "C1x0"))] = 1;
  EXPECT_FALSE(space.similar(a, b, 0.01));
  b = a;
  b[static_cast<size_t>(index_of(space, "S2"))] = 1;  // one NA
  EXPECT_FALSE(space.similar(a, b, 0.01));
}

TEST(ParameterSpace, IraceParametersFileHasTheRowsOfTheTable) {
  const auto space = ParameterSpace::pfsm();
  const std::string file = space.irace_parameters_file();
  std::vector<std::string> rows;
  std::istringstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') rows.push_back(collapse_spaces(line));
  ASSERT_EQ(rows.size(), 133u);
  auto has = [&](const std::string& row) { return std::find(rows.begin(), rows.end(), row) != rows.end(); };
  for (const char* row : {
           R"(NumStates "--nstates " i (1, 4))",
           R"(S0 "--s0 " c (0, 1, 2, 3, 4, 5) | as.numeric(NumStates) > 0)",
           R"(RWM0 "--rwm0 " i (1, 100) | as.numeric(S0) == 0)",
           R"(ATT0 "--att0 " r (1, 5) | as.numeric(S0) == 4)",
           R"(REP0 "--rep0 " r (1, 5) | as.numeric(S0) == 5)",
           R"(NumConnections0 "--n0 " i (1, 4) | as.numeric(NumStates) > 1)",
           R"(NumConnections1 "--n1 " i (1, 4) | as.numeric(NumStates) > 1)",
           R"(NumConnections3 "--n3 " i (1, 4) | as.numeric(NumStates) > 3)",
           R"(N0x0 "--n0x0 " i (0, NumStates - 2) | as.numeric(NumConnections0) > 0)",
           R"(C0x0 "--c0x0 " c (0, 1, 2, 3, 4, 5) | as.numeric(NumConnections0) > 0)",
           R"(P0x0 "--p0x0 " r (0, 1) | as.numeric(C0x0) %in% c(0, 1, 2, 5))",
           R"(B0x0 "--p0x0 " i (1, 10) | as.numeric(C0x0) == 3)",
           R"(W0x0 "--w0x0 " r (0, 20) | as.numeric(C0x0) == 3)",
           R"(BI0x0 "--p0x0 " i (1, 10) | as.numeric(C0x0) == 4)",
           R"(WI3x3 "--w3x3 " r (0, 20) | as.numeric(C3x3) == 4)",
       })
    EXPECT_TRUE(has(row)) << row << "\n" << file;
  EXPECT_EQ(rows.front().rfind("NumStates ", 0), 0u);
}

TEST(ParameterSpace, GenericSpaceWithTextLevels) {
  SpaceParameter mode{"mode", "--mode", SpaceParameterType::Categorical, {"fast", "slow"}, 0, 0, {}, {}};
  SpaceParameter speed{"speed", "--speed", SpaceParameterType::Real, {}, 0.5, 2, {}, {ConditionOp::Equal, 0, {1}}};
  const ParameterSpace space({mode, speed});
  EXPECT_EQ(space.d(), 2);
  const std::string file = collapse_spaces(space.irace_parameters_file());
  EXPECT_NE(file.find(R"(mode "--mode " c ("fast", "slow"))"), std::string::npos) << file;
  EXPECT_NE(file.find(R"(speed "--speed " r (0.5, 2) | mode == "slow")"), std::string::npos) << file;
  EXPECT_EQ(space.to_fsm_string({1, 1.25}), "--mode slow --speed 1.25");
  EXPECT_TRUE(space.contains({0, std::nullopt}));
  EXPECT_FALSE(space.contains({0, 1.0}));
}

}  // namespace
}  // namespace automode
