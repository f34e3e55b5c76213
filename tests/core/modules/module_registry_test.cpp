#include "core/modules/module_registry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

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

// the lists the reader, writer, validator and design space iterate come from the modules' own
// parameters (issue 14 item 2: the registry is the only list)
TEST(ModuleRegistry, TheFlagListsAreTheModulesParameters) {
  auto list = [](std::span<const std::string_view> flags) { return std::vector<std::string_view>(flags.begin(), flags.end()); };
  EXPECT_EQ(list(behaviour_param_flags()), (std::vector<std::string_view>{"rwm", "att", "rep"}));
  EXPECT_EQ(list(condition_param_flags()), (std::vector<std::string_view>{"p", "w"}));
  EXPECT_EQ(list(behaviour_named_flags()), (std::vector<std::string_view>{"tau", "alpha"}));
  EXPECT_EQ(list(condition_named_flags()), (std::vector<std::string_view>{"beta", "xi", "eta"}));
}

TEST(ModuleRegistry, IraceNamesFollowTheReferenceGrammar) {
  // new_grammar.txt: RWMi, ATTi, REPi; Pixj for the floors and the fixed probability, Bixj/Wixj
  // for NeighborsCount, BIixj/WIixj for InvertedNeighborsCount
  EXPECT_EQ(find_behaviour(0)->param("rwm")->irace, "RWM");
  EXPECT_EQ(find_behaviour(4)->param("att")->irace, "ATT");
  EXPECT_EQ(find_behaviour(5)->param("rep")->irace, "REP");
  for (int id : {0, 1, 2, 5}) EXPECT_EQ(find_condition(id)->param("p")->irace, "P") << id;
  EXPECT_EQ(find_condition(3)->param("p")->irace, "B");
  EXPECT_EQ(find_condition(3)->param("w")->irace, "W");
  EXPECT_EQ(find_condition(4)->param("p")->irace, "BI");
  EXPECT_EQ(find_condition(4)->param("w")->irace, "WI");
}

TEST(ModuleRegistry, EditorDefaultsAreFig2sValuesOrTheMiddleOfTheRange) {
  // modules-and-fsm.md §6.1: attraction α = 5, floors β = 1, fixed probability β = 0.25
  EXPECT_EQ(find_behaviour(4)->param("att")->editor_default, 5);
  for (int id : {0, 1, 2}) EXPECT_EQ(find_condition(id)->param("p")->editor_default, 1) << id;
  EXPECT_EQ(find_condition(5)->param("p")->editor_default, 0.25);
  std::vector<ModuleSpec> all(behaviours().begin(), behaviours().end());
  all.insert(all.end(), conditions().begin(), conditions().end());
  for (const ModuleSpec& m : all)
    for (const ParameterSpec& p : m.params) {
      EXPECT_GE(p.editor_default, p.min) << m.name << " " << p.flag;
      EXPECT_LE(p.editor_default, p.max) << m.name << " " << p.flag;
      if (p.type == ParamType::Integer) {
        EXPECT_EQ(p.editor_default, std::floor(p.editor_default)) << m.name;
      }
      const bool fig2 = (m.name == "attraction") || (m.kind == ModuleKind::Condition && p.flag == "p" && p.named_flag == "beta");
      if (!fig2) {
        const double mid = (p.min + p.max) / 2;
        EXPECT_EQ(p.editor_default, p.type == ParamType::Integer ? std::floor(mid) : mid) << m.name << " " << p.flag;
      }
    }
}

}  // namespace
}  // namespace automode
