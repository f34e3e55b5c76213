#include "core/modules/module_registry.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

namespace automode {

namespace {

// editor defaults: the parameters of Fig. 2 (modules-and-fsm.md §6.1: attraction α = 5, black
// floor β = 1, fixed probability β = 0.25), elsewhere the middle of the range (integers floored)
constexpr std::array<ParameterSpec, 1> kRwm{{{"rwm", "tau", "τ", ParamType::Integer, 1, 100,
                                              "maximum length of an avoidance turn, in control steps", 50, "RWM"}}};
constexpr std::array<ParameterSpec, 1> kAtt{{{"att", "alpha", "α", ParamType::Real, 1, 5,
                                              "attraction gain (its integer part acts)", 5, "ATT"}}};
constexpr std::array<ParameterSpec, 1> kRep{{{"rep", "alpha", "α", ParamType::Real, 1, 5,
                                              "repulsion gain (its integer part acts, squared)", 3, "REP"}}};
constexpr std::array<ParameterSpec, 1> kFloorBeta{{{"p", "beta", "β", ParamType::Real, 0, 1,
                                                    "probability of firing when the condition holds", 1, "P"}}};
constexpr std::array<ParameterSpec, 1> kFixedBeta{{{"p", "beta", "β", ParamType::Real, 0, 1,
                                                    "probability of firing when the condition holds", 0.25, "P"}}};
constexpr std::array<ParameterSpec, 2> kCount{{{"p", "xi", "ξ", ParamType::Integer, 1, 10,
                                                "neighbour count at which the logistic is one half", 5, "B"},
                                               {"w", "eta", "η", ParamType::Real, 0, 20, "steepness of the logistic", 10, "W"}}};
constexpr std::array<ParameterSpec, 2> kInvertedCount{{{"p", "xi", "ξ", ParamType::Integer, 1, 10,
                                                        "neighbour count at which the logistic is one half", 5, "BI"},
                                                       {"w", "eta", "η", ParamType::Real, 0, 20, "steepness of the logistic", 10,
                                                        "WI"}}};

constexpr std::array<ModuleSpec, kModuleCount> kBehaviours{{
    {ModuleKind::Behaviour, 0, "Exploration", "exploration", kRwm,
     "go straight; turn away from obstacles ahead for a random number of steps"},
    {ModuleKind::Behaviour, 1, "Stop", "stop", {}, "stand still"},
    {ModuleKind::Behaviour, 2, "Phototaxis", "phototaxis", {}, "go towards the light, avoiding obstacles"},
    {ModuleKind::Behaviour, 3, "Anti-Phototaxis", "anti-phototaxis", {},
     "go away from the light, avoiding obstacles"},
    {ModuleKind::Behaviour, 4, "Attraction", "attraction", kAtt, "go towards neighbours, avoiding obstacles"},
    {ModuleKind::Behaviour, 5, "Repulsion", "repulsion", kRep, "go away from neighbours, avoiding obstacles"},
}};

constexpr std::array<ModuleSpec, kModuleCount> kConditions{{
    {ModuleKind::Condition, 0, "BlackFloor", "black-floor", kFloorBeta, "the floor under the robot is black"},
    {ModuleKind::Condition, 1, "GrayFloor", "gray-floor", kFloorBeta, "the floor under the robot is gray"},
    {ModuleKind::Condition, 2, "WhiteFloor", "white-floor", kFloorBeta, "the floor under the robot is white"},
    {ModuleKind::Condition, 3, "NeighborsCount", "neighbor-count", kCount,
     "many neighbours: 1/(1+exp(η(ξ−n)))"},
    {ModuleKind::Condition, 4, "InvertedNeighborsCount", "inverted-neighbor-count", kInvertedCount,
     "few neighbours: 1 − 1/(1+exp(η(ξ−n)))"},
    {ModuleKind::Condition, 5, "FixedProbability", "fixed-probability", kFixedBeta, "fires with probability β"},
}};

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// every parameter's flag (or named stem) of `modules`, each once, in registry order
template <std::string_view ParameterSpec::*Field>
std::vector<std::string_view> flags_of(std::span<const ModuleSpec> modules) {
  std::vector<std::string_view> flags;
  for (const ModuleSpec& m : modules)
    for (const ParameterSpec& p : m.params)
      if (std::find(flags.begin(), flags.end(), p.*Field) == flags.end()) flags.push_back(p.*Field);
  return flags;
}

const ModuleSpec* find_by_name(std::span<const ModuleSpec> modules, std::string_view name) {
  for (const auto& m : modules)
    if (iequals(m.name, name)) return &m;
  return nullptr;
}

}  // namespace

const ParameterSpec* ModuleSpec::param(std::string_view flag) const {
  for (const auto& p : params)
    if (p.flag == flag) return &p;
  return nullptr;
}

std::span<const ModuleSpec> behaviours() { return kBehaviours; }
std::span<const ModuleSpec> conditions() { return kConditions; }

std::span<const std::string_view> behaviour_param_flags() {
  static const std::vector<std::string_view> flags = flags_of<&ParameterSpec::flag>(kBehaviours);
  return flags;
}
std::span<const std::string_view> condition_param_flags() {
  static const std::vector<std::string_view> flags = flags_of<&ParameterSpec::flag>(kConditions);
  return flags;
}
std::span<const std::string_view> behaviour_named_flags() {
  static const std::vector<std::string_view> flags = flags_of<&ParameterSpec::named_flag>(kBehaviours);
  return flags;
}
std::span<const std::string_view> condition_named_flags() {
  static const std::vector<std::string_view> flags = flags_of<&ParameterSpec::named_flag>(kConditions);
  return flags;
}
const ModuleSpec* find_behaviour(int id) { return id >= 0 && id < kModuleCount ? &kBehaviours[id] : nullptr; }
const ModuleSpec* find_condition(int id) { return id >= 0 && id < kModuleCount ? &kConditions[id] : nullptr; }
const ModuleSpec* find_behaviour_by_name(std::string_view name) { return find_by_name(kBehaviours, name); }
const ModuleSpec* find_condition_by_name(std::string_view name) { return find_by_name(kConditions, name); }

}  // namespace automode
