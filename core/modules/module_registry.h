#pragma once
/// The one static registry of AutoMoDe modules (modules-and-fsm.md §2, §3): ids, labels, names,
/// parameters with their flags in both dialects, their design-space ranges, the editor's defaults
/// and the irace names. The FSM reader, writer and validator, the compiled PFSM, DOT, the design
/// space and the editor iterate it: a module is added here and in its test.
#include <optional>
#include <span>
#include <string_view>

namespace automode {

enum class ModuleKind { Behaviour, Condition };
enum class ParamType { Integer, Real };

/// One module parameter: its flag in the numeric string, its name in the paper dialect, its range.
struct ParameterSpec {
  std::string_view flag;        ///< numeric-dialect flag stem: "rwm", "att", "rep", "p", "w"
  std::string_view named_flag;  ///< paper-dialect stem: "tau", "alpha", "beta", "xi", "eta"
  std::string_view symbol;      ///< the paper's symbol, for display
  ParamType type;
  double min;
  double max;
  std::string_view meaning;
  double editor_default;   ///< what a new state or edge starts with in the editor (Fig. 2's values)
  std::string_view irace;  ///< the irace parameter stem (reference grammar): "RWM", "P", "B", "WI"…
};

/// A behaviour or a condition.
struct ModuleSpec {
  ModuleKind kind;
  int id;                        ///< AutoMoDe id
  std::string_view label;        ///< AutoMoDe DOT label, e.g. "Anti-Phototaxis"
  std::string_view name;         ///< paper-dialect name, e.g. "anti-phototaxis"
  std::span<const ParameterSpec> params;
  std::string_view description;

  const ParameterSpec* param(std::string_view flag) const;
};

/// Largest state and edge counts of the paper's design space.
inline constexpr int kMaxStates = 4;
inline constexpr int kMaxEdges = 4;
inline constexpr int kModuleCount = 6;

std::span<const ModuleSpec> behaviours();
std::span<const ModuleSpec> conditions();
/// The numeric-dialect flags of every behaviour's (condition's) parameters, each once, in
/// registry order: {"rwm", "att", "rep"} and {"p", "w"}.
std::span<const std::string_view> behaviour_param_flags();
std::span<const std::string_view> condition_param_flags();
/// The paper-dialect stems the same way: {"tau", "alpha"} and {"beta", "xi", "eta"}.
std::span<const std::string_view> behaviour_named_flags();
std::span<const std::string_view> condition_named_flags();
/// nullptr when id is not a valid AutoMoDe id
const ModuleSpec* find_behaviour(int id);
const ModuleSpec* find_condition(int id);
/// lookup by paper-dialect name (case-insensitive)
const ModuleSpec* find_behaviour_by_name(std::string_view name);
const ModuleSpec* find_condition_by_name(std::string_view name);

}  // namespace automode
