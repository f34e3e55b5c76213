#pragma once
/// The irace-style parameter space of the design methods (modules-and-fsm.md §8): typed parameters
/// with switches, domains, activity conditions and a dependency order, generated from the module
/// registry for the PFSM, or given as a list for any other space.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/fsm/pfsm.h"
#include "core/modules/module_registry.h"
#include "core/random/random_stream.h"
#include "core/util/expected.h"

namespace automode {

/// One value per parameter of a space, in the space's table order; nullopt is irace's NA
/// (inactive). Categorical values are level indices (for the PFSM space, the module ids).
using Configuration = std::vector<std::optional<double>>;

/// irace's parameter types: c, i, r.
enum class SpaceParameterType { Categorical, Integer, Real };

/// How an activity condition compares its parent's value.
enum class ConditionOp { Always, Greater, Equal, In };

/// When a parameter is active: `parent` (an earlier parameter) is not NA and its value compares
/// with `values` as `op` says (Greater/Equal use values[0]; a categorical parent's values are level
/// indices).
struct ActivityCondition {
  ConditionOp op = ConditionOp::Always;
  int parent = -1;
  std::vector<double> values;
};

/// Upper bound taken from another parameter's value: ub = value(parent) + offset.
struct DependentBound {
  int parent = -1;
  double offset = 0;
};

/// One parameter: name, switch, type, domain, activity condition.
struct SpaceParameter {
  std::string name;                       ///< irace name, e.g. "NumConnections0"
  std::string flag;                       ///< switch without its trailing space, e.g. "--n0"
  SpaceParameterType type = SpaceParameterType::Real;
  std::vector<std::string> levels;        ///< categorical values, in order
  double lb = 0;                          ///< numerical lower bound
  double ub = 0;                          ///< numerical upper bound; with upper_from, the widest one
  std::optional<DependentBound> upper_from;  ///< dependent domain (N_ixj ∈ [0, NumStates − 2])
  ActivityCondition condition;

  /// integer or real
  bool numerical() const { return type != SpaceParameterType::Categorical; }
};

/// An ordered parameter space; immutable once built, shared by samplers and models.
class ParameterSpace {
 public:
  /// Any space: parameters in table order, sampled in `sampling_order` (empty: table order); every
  /// condition parent and bound parent must come earlier in the sampling order.
  explicit ParameterSpace(std::vector<SpaceParameter> parameters, std::vector<int> sampling_order = {},
                          int digits = 2);

  /// The PFSM space of §8 for at most `max_states` states and `max_edges` edges per state, with
  /// modules, ids and ranges from the module registry.
  static ParameterSpace pfsm(int max_states = kMaxStates, int max_edges = kMaxEdges);

  /// number of parameters, fixed ones included
  int size() const { return static_cast<int>(parameters_.size()); }
  /// parameter `index` of the table order
  const SpaceParameter& parameter(int index) const { return parameters_[static_cast<size_t>(index)]; }
  /// all parameters, in table order
  std::span<const SpaceParameter> parameters() const { return parameters_; }
  /// parameter indices in dependency order (§8: NumStates → S → RWM/ATT/REP → NumConnections → N → C → P/B/W/BI/WI)
  std::span<const int> sampling_order() const { return order_; }
  /// decimals kept for reals (scenario `digits`)
  int digits() const { return digits_; }
  /// index of the parameter with this name
  std::optional<int> find(std::string_view name) const;

  /// true for the space built by pfsm()
  bool is_pfsm() const { return !roles_.empty(); }
  /// S and E of the PFSM space (0 for other spaces)
  int max_states() const { return max_states_; }
  int max_edges() const { return max_edges_; }

  /// fixed: one categorical level, or equal bounds of a non-dependent numerical parameter
  bool is_fixed(int index) const;
  /// number of non-fixed parameters (133 for the 4 × 4 PFSM space)
  int d() const;

  /// whether parameter `index` is active given the values already set in `config`
  bool is_active(int index, const Configuration& config) const;
  /// numerical bounds of `index`, the dependent one evaluated on `config`
  std::pair<double, double> bounds(int index, const Configuration& config) const;
  /// everything wrong with `config`: wrong size, active without value, inactive with value, out of domain
  std::vector<std::string> validate(const Configuration& config) const;
  /// validate() finds nothing
  bool contains(const Configuration& config) const { return validate(config).empty(); }

  /// §6.1: one configuration drawn uniformly, parameter by parameter in dependency order
  Configuration sample_uniform(RandomStream& rng) const;
  /// §6.1 for one active parameter, its bounds evaluated on the values already drawn in `config`
  double sample_uniform_value(int index, const Configuration& config, RandomStream& rng) const;
  /// rounds a real to the space's digits, half away from zero
  double round_real(double value) const;

  /// §6.5: all categorical values equal and every numerical |x − y|/(ub − lb) ≤ threshold; two NA
  /// are equal, one NA is different
  bool similar(const Configuration& a, const Configuration& b, double threshold) const;

  /// switch and value of every active parameter, in table order; for the PFSM space this is the
  /// candidate FSM string (§8), in write_fsm's canonical form
  std::string to_fsm_string(const Configuration& config) const;
  /// the text irace passes for one value: level, integer or shortest real
  std::string value_text(int index, double value) const;
  /// the PFSM of a configuration of the PFSM space (absolute edge targets)
  Pfsm to_pfsm(const Configuration& config) const;
  /// the configuration of a PFSM, for seeding; an error when the machine is outside the space.
  /// Parameters a module does not use (a warning for the reader) have no place here and are dropped.
  Expected<Configuration> from_pfsm(const Pfsm& fsm) const;

  /// the whole space in irace's parameter-file syntax, one aligned row per parameter
  std::string irace_parameters_file() const;

 private:
  // what a parameter of the PFSM space stands for
  struct PfsmRole {
    enum class Kind { NumStates, Behaviour, BehaviourParam, NumConnections, Target, Condition, ConditionParam };
    Kind kind = Kind::NumStates;
    int state = -1;
    int edge = -1;
    std::string key;  // module parameter key ("rwm", "p", "w"...)
  };

  std::vector<SpaceParameter> parameters_;
  std::vector<int> order_;
  int digits_ = 2;
  std::vector<PfsmRole> roles_;
  int max_states_ = 0;
  int max_edges_ = 0;
};

}  // namespace automode
