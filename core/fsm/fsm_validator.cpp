#include "core/fsm/fsm_validator.h"

#include <cmath>
#include <initializer_list>
#include <string_view>

#include "core/util/number_format.h"

namespace automode {

bool in_design_space(const ParameterSpec& spec, double value) {
  if (!std::isfinite(value) || value < spec.min || value > spec.max) return false;
  return spec.type == ParamType::Real || value == std::floor(value);
}

std::string describe_domain(const ParameterSpec& spec) {
  if (spec.type == ParamType::Integer) return "integer " + format_shortest(spec.min) + ".." + format_shortest(spec.max);
  return "real [" + format_shortest(spec.min) + ", " + format_shortest(spec.max) + "]";
}

namespace {

class Checker {
 public:
  explicit Checker(std::vector<FsmIssue>& issues) : issues_(issues) {}

  void error(std::string message) { issues_.push_back({true, std::move(message), state_, edge_}); }
  void warning(std::string message) { issues_.push_back({false, std::move(message), state_, edge_}); }
  /// where the next findings are
  void at(int state, int edge = -1) {
    state_ = state;
    edge_ = edge;
  }

  // params of one module: expressible keys, duplicates, relevance, design space, required ones
  void params(const std::string& where, const ModuleSpec* module, const ModuleParams& params,
              std::span<const std::string_view> writable) {
    for (size_t a = 0; a < params.values.size(); ++a) {
      const auto& [key, value] = params.values[a];
      const std::string shown = key + " = " + format_shortest(value);
      bool repeated = false;
      for (size_t b = 0; b < a; ++b) repeated = repeated || params.values[b].first == key;
      if (repeated) {
        error(where + ": parameter " + key + " given twice");
        continue;
      }
      if (!std::isfinite(value)) {
        error(where + ": parameter " + key + " is not a finite number");
        continue;
      }
      bool expressible = false;
      for (auto w : writable) expressible = expressible || key == w;
      if (!expressible) {
        std::string list;
        for (auto w : writable) list += (list.empty() ? "" : ", ") + std::string(w);
        error(where + ": parameter '" + key + "' cannot be written in the FSM string (expected one of " + list + ")");
        continue;
      }
      if (!module) continue;
      const ParameterSpec* spec = module->param(key);
      if (!spec) {
        warning(where + ": parameter " + shown + " is irrelevant to " + std::string(module->label) +
                " (kept; AutoMoDe ignores it)");
      } else if (!in_design_space(*spec, value)) {
        error(where + ": parameter " + shown + " outside the design space (" + describe_domain(*spec) + ")");
      }
    }
    if (!module) return;
    for (const auto& spec : module->params)
      if (!params.get(std::string(spec.flag)))
        error(where + ": " + std::string(module->label) + " needs parameter " + std::string(spec.flag) + " (" +
              describe_domain(spec) + "), missing");
  }

 private:
  std::vector<FsmIssue>& issues_;
  int state_ = -1, edge_ = -1;
};

}  // namespace

std::vector<FsmIssue> validate_fsm(const Pfsm& fsm, int max_states, int max_edges) {
  std::vector<FsmIssue> issues;
  Checker check(issues);
  const int k = static_cast<int>(fsm.states.size());
  if (k < 1 || k > max_states)
    check.error("the FSM has " + std::to_string(k) + " states: expected 1.." + std::to_string(max_states));

  for (int i = 0; i < k; ++i) {
    const PfsmState& state = fsm.states[i];
    check.at(i);
    std::string where = "state " + std::to_string(i);
    const ModuleSpec* behaviour = find_behaviour(state.behaviour);
    if (!behaviour)
      check.error(where + ": behaviour id " + std::to_string(state.behaviour) + " is not an AutoMoDe behaviour id 0.." +
                  std::to_string(kModuleCount - 1));
    else
      where += " (" + std::string(behaviour->label) + ")";
    check.params(where, behaviour, state.params, behaviour_param_flags());

    const int t = static_cast<int>(state.edges.size());
    if (t > max_edges)
      check.error(where + ": " + std::to_string(t) + " outgoing edges, expected 0.." + std::to_string(max_edges));

    for (int j = 0; j < t; ++j) {
      const PfsmEdge& edge = state.edges[j];
      check.at(i, j);
      std::string at = "edge " + std::to_string(i) + "x" + std::to_string(j);
      if (edge.target == i)
        check.error(at + ": self-loop to state " + std::to_string(i) + " (the FSM string cannot express it)");
      else if (edge.target < 0 || edge.target >= k)
        check.error(at + ": target state " + std::to_string(edge.target) + " out of range 0.." + std::to_string(k - 1));
      const ModuleSpec* condition = find_condition(edge.condition);
      if (!condition)
        check.error(at + ": condition id " + std::to_string(edge.condition) + " is not an AutoMoDe condition id 0.." +
                    std::to_string(kModuleCount - 1));
      else
        at += " (" + std::string(condition->label) + ")";
      check.params(at, condition, edge.params, condition_param_flags());
    }
    check.at(i);
  }
  return issues;
}

std::vector<FsmIssue> fsm_problems(const Pfsm& fsm, int max_states, int max_edges) {
  const int k = static_cast<int>(fsm.states.size());
  if (k == 0)  // validate_fsm's "0 states", said as what it means to a designer
    return {{true, "no initial state: the FSM has no state (expected 1.." + std::to_string(max_states) + ")", -1, -1}};
  std::vector<FsmIssue> issues = validate_fsm(fsm, max_states, max_edges);
  // a walk along the transitions from the initial state
  std::vector<bool> reached(static_cast<size_t>(k), false);
  std::vector<int> stack{0};
  reached[0] = true;
  while (!stack.empty()) {
    const int s = stack.back();
    stack.pop_back();
    for (const PfsmEdge& e : fsm.states[static_cast<size_t>(s)].edges)
      if (e.target >= 0 && e.target < k && !reached[static_cast<size_t>(e.target)]) {
        reached[static_cast<size_t>(e.target)] = true;
        stack.push_back(e.target);
      }
  }
  for (int i = 0; i < k; ++i)
    if (!reached[static_cast<size_t>(i)])
      issues.push_back({false, "state " + std::to_string(i) + ": unreachable (no transition path from state 0 leads to it)",
                        i, -1});
  return issues;
}

}  // namespace automode
