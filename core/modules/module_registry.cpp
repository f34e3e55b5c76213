#include "core/modules/module_registry.h"

#include <array>
#include <cctype>

namespace automode {

namespace {

constexpr std::array<ParameterSpec, 1> kRwm{{{"rwm", "tau", "τ", ParamType::Integer, 1, 100,
                                              "maximum length of an avoidance turn, in control steps"}}};
constexpr std::array<ParameterSpec, 1> kAtt{{{"att", "alpha", "α", ParamType::Real, 1, 5,
                                              "attraction gain (its integer part acts)"}}};
constexpr std::array<ParameterSpec, 1> kRep{{{"rep", "alpha", "α", ParamType::Real, 1, 5,
                                              "repulsion gain (its integer part acts, squared)"}}};
constexpr std::array<ParameterSpec, 1> kBeta{{{"p", "beta", "β", ParamType::Real, 0, 1,
                                               "probability of firing when the condition holds"}}};
constexpr std::array<ParameterSpec, 2> kCount{{{"p", "xi", "ξ", ParamType::Integer, 1, 10,
                                                "neighbour count at which the logistic is one half"},
                                               {"w", "eta", "η", ParamType::Real, 0, 20,
                                                "steepness of the logistic"}}};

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
    {ModuleKind::Condition, 0, "BlackFloor", "black-floor", kBeta, "the floor under the robot is black"},
    {ModuleKind::Condition, 1, "GrayFloor", "gray-floor", kBeta, "the floor under the robot is gray"},
    {ModuleKind::Condition, 2, "WhiteFloor", "white-floor", kBeta, "the floor under the robot is white"},
    {ModuleKind::Condition, 3, "NeighborsCount", "neighbor-count", kCount,
     "many neighbours: 1/(1+exp(η(ξ−n)))"},
    {ModuleKind::Condition, 4, "InvertedNeighborsCount", "inverted-neighbor-count", kCount,
     "few neighbours: 1 − 1/(1+exp(η(ξ−n)))"},
    {ModuleKind::Condition, 5, "FixedProbability", "fixed-probability", kBeta, "fires with probability β"},
}};

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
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
const ModuleSpec* find_behaviour(int id) { return id >= 0 && id < kModuleCount ? &kBehaviours[id] : nullptr; }
const ModuleSpec* find_condition(int id) { return id >= 0 && id < kModuleCount ? &kConditions[id] : nullptr; }
const ModuleSpec* find_behaviour_by_name(std::string_view name) { return find_by_name(kBehaviours, name); }
const ModuleSpec* find_condition_by_name(std::string_view name) { return find_by_name(kConditions, name); }

}  // namespace automode
