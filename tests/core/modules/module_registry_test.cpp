#include "core/modules/module_registry.h"

#include <gtest/gtest.h>

#include <string>

namespace automode {
namespace {

// ids, DOT labels and named-dialect names of modules-and-fsm.md §2, §3 and §5.4
struct Entry {
  int id;
  const char* label;
  const char* name;
};

constexpr Entry kBehaviourTable[] = {
    {0, "Exploration", "exploration"},   {1, "Stop", "stop"},
    {2, "Phototaxis", "phototaxis"},     {3, "Anti-Phototaxis", "anti-phototaxis"},
    {4, "Attraction", "attraction"},     {5, "Repulsion", "repulsion"},
};

constexpr Entry kConditionTable[] = {
    {0, "BlackFloor", "black-floor"},
    {1, "GrayFloor", "gray-floor"},
    {2, "WhiteFloor", "white-floor"},
    {3, "NeighborsCount", "neighbor-count"},
    {4, "InvertedNeighborsCount", "inverted-neighbor-count"},
    {5, "FixedProbability", "fixed-probability"},
};

TEST(ModuleRegistry, BehavioursInIdOrderWithLabelsAndNames) {
  ASSERT_EQ(behaviours().size(), 6u);
  for (const Entry& e : kBehaviourTable) {
    const ModuleSpec& m = behaviours()[e.id];
    EXPECT_EQ(m.kind, ModuleKind::Behaviour);
    EXPECT_EQ(m.id, e.id);
    EXPECT_EQ(m.label, e.label);
    EXPECT_EQ(m.name, e.name);
    EXPECT_EQ(find_behaviour(e.id), &m);
    EXPECT_EQ(find_behaviour_by_name(e.name), &m);
  }
}

TEST(ModuleRegistry, ConditionsInIdOrderWithLabelsAndNames) {
  ASSERT_EQ(conditions().size(), 6u);
  for (const Entry& e : kConditionTable) {
    const ModuleSpec& m = conditions()[e.id];
    EXPECT_EQ(m.kind, ModuleKind::Condition);
    EXPECT_EQ(m.id, e.id);
    EXPECT_EQ(m.label, e.label);
    EXPECT_EQ(m.name, e.name);
    EXPECT_EQ(find_condition(e.id), &m);
    EXPECT_EQ(find_condition_by_name(e.name), &m);
  }
}

TEST(ModuleRegistry, UnknownIdsAreNull) {
  // the visualisation tool's "Light" condition 6 and Gianduja's behaviours 6, 7 are not modules here
  EXPECT_EQ(find_behaviour(-1), nullptr);
  EXPECT_EQ(find_behaviour(6), nullptr);
  EXPECT_EQ(find_behaviour(7), nullptr);
  EXPECT_EQ(find_condition(-1), nullptr);
  EXPECT_EQ(find_condition(6), nullptr);
}

TEST(ModuleRegistry, NameLookupIgnoresCaseOnly) {
  ASSERT_NE(find_behaviour_by_name("Anti-Phototaxis"), nullptr);
  EXPECT_EQ(find_behaviour_by_name("Anti-Phototaxis")->id, 3);
  EXPECT_EQ(find_condition_by_name("FIXED-PROBABILITY")->id, 5);
  EXPECT_EQ(find_behaviour_by_name("antiphototaxis"), nullptr);
  EXPECT_EQ(find_behaviour_by_name("black-floor"), nullptr);  // a condition, not a behaviour
  EXPECT_EQ(find_condition_by_name("stop"), nullptr);
  EXPECT_EQ(find_condition_by_name(""), nullptr);
}

void expect_param(const ParameterSpec* p, const char* named, ParamType type, double min, double max) {
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->named_flag, named);
  EXPECT_EQ(p->type, type);
  EXPECT_EQ(p->min, min);
  EXPECT_EQ(p->max, max);
}

TEST(ModuleRegistry, BehaviourParametersAndDomains) {
  // §2: rwm integer 1..100; att, rep real [1, 5]; the others none
  expect_param(find_behaviour(0)->param("rwm"), "tau", ParamType::Integer, 1, 100);
  EXPECT_EQ(find_behaviour(0)->params.size(), 1u);
  for (int id : {1, 2, 3}) EXPECT_TRUE(find_behaviour(id)->params.empty()) << id;
  expect_param(find_behaviour(4)->param("att"), "alpha", ParamType::Real, 1, 5);
  EXPECT_EQ(find_behaviour(4)->params.size(), 1u);
  expect_param(find_behaviour(5)->param("rep"), "alpha", ParamType::Real, 1, 5);
  EXPECT_EQ(find_behaviour(5)->params.size(), 1u);
  EXPECT_EQ(find_behaviour(0)->param("att"), nullptr);
}

TEST(ModuleRegistry, ConditionParametersAndDomains) {
  // §3: β real [0, 1] in p for 0, 1, 2, 5; ξ integer 1..10 in p and η real [0, 20] in w for 3, 4
  for (int id : {0, 1, 2, 5}) {
    const ModuleSpec* m = find_condition(id);
    expect_param(m->param("p"), "beta", ParamType::Real, 0, 1);
    EXPECT_EQ(m->params.size(), 1u);
    EXPECT_EQ(m->param("w"), nullptr);
  }
  for (int id : {3, 4}) {
    const ModuleSpec* m = find_condition(id);
    expect_param(m->param("p"), "xi", ParamType::Integer, 1, 10);
    expect_param(m->param("w"), "eta", ParamType::Real, 0, 20);
    EXPECT_EQ(m->params.size(), 2u);
    // the code's order: p (ξ) then w (η), quirk C17
    EXPECT_EQ(m->params[0].flag, "p");
    EXPECT_EQ(m->params[1].flag, "w");
  }
}

TEST(ModuleRegistry, DesignSpaceLimits) {
  // design-methods.md §10: at most 4 states with at most 4 outgoing edges each
  EXPECT_EQ(kMaxStates, 4);
  EXPECT_EQ(kMaxEdges, 4);
}

}  // namespace
}  // namespace automode
