#include "core/fsm/fsm_writer.h"

#include <string_view>

#include "core/modules/module_registry.h"
#include "core/util/number_format.h"

namespace automode {

namespace {


std::string edge_suffix(int i, int j) { return std::to_string(i) + "x" + std::to_string(j); }

// skip-self index of target among the k - 1 states other than i (§5.1); a self-loop has none,
// so it comes out as k - 1, an index the reader refuses, like any out-of-range target
int skip_self(int i, int target, int k) {
  if (target == i) return k - 1;
  return target < i ? target : target - 1;
}

// the paper-dialect flag of key when the module uses it, else the numeric one (display only)
std::string named_flag(const ModuleSpec* module, std::string_view key) {
  const ParameterSpec* spec = module ? module->param(key) : nullptr;
  return std::string(spec ? spec->named_flag : key);
}

std::string module_word(const ModuleSpec* module, int id) {
  return module ? std::string(module->name) : std::to_string(id);
}

}  // namespace

std::string write_fsm(const Pfsm& fsm) {
  std::string out = "--nstates " + std::to_string(fsm.states.size());
  for (size_t si = 0; si < fsm.states.size(); ++si) {
    const int i = static_cast<int>(si);
    const PfsmState& state = fsm.states[si];
    out += " --s" + std::to_string(i) + " " + std::to_string(state.behaviour);
    for (auto key : behaviour_param_flags())
      if (auto v = state.params.get(std::string(key)))
        out += " --" + std::string(key) + std::to_string(i) + " " + format_shortest(*v);
    // a state without edges has no --ni token (§6.2, §6.3)
    if (state.edges.empty()) continue;
    out += " --n" + std::to_string(i) + " " + std::to_string(state.edges.size());
    for (size_t sj = 0; sj < state.edges.size(); ++sj) {
      const PfsmEdge& edge = state.edges[sj];
      const std::string ij = edge_suffix(i, static_cast<int>(sj));
      out += " --n" + ij + " " + std::to_string(skip_self(i, edge.target, static_cast<int>(fsm.states.size())));
      out += " --c" + ij + " " + std::to_string(edge.condition);
      for (auto key : condition_param_flags())
        if (auto v = edge.params.get(std::string(key))) out += " --" + std::string(key) + ij + " " + format_shortest(*v);
    }
  }
  return out;
}

std::string write_fsm_named(const Pfsm& fsm) {
  std::string out = "--nstates " + std::to_string(fsm.states.size());
  for (size_t si = 0; si < fsm.states.size(); ++si) {
    const int i = static_cast<int>(si);
    const PfsmState& state = fsm.states[si];
    const ModuleSpec* behaviour = find_behaviour(state.behaviour);
    out += " --s" + std::to_string(i) + " " + module_word(behaviour, state.behaviour);
    for (auto key : behaviour_param_flags())
      if (auto v = state.params.get(std::string(key)))
        out += " --" + named_flag(behaviour, key) + std::to_string(i) + " " + format_shortest(*v);
    if (state.edges.empty()) continue;
    out += " --n" + std::to_string(i) + " " + std::to_string(state.edges.size());
    for (size_t sj = 0; sj < state.edges.size(); ++sj) {
      const PfsmEdge& edge = state.edges[sj];
      const ModuleSpec* condition = find_condition(edge.condition);
      const std::string ij = edge_suffix(i, static_cast<int>(sj));
      // absolute target, as in the paper's Fig. 2
      out += " --n" + ij + " " + std::to_string(edge.target);
      out += " --c" + ij + " " + module_word(condition, edge.condition);
      for (auto key : condition_param_flags())
        if (auto v = edge.params.get(std::string(key)))
          out += " --" + named_flag(condition, key) + ij + " " + format_shortest(*v);
    }
  }
  return out;
}

}  // namespace automode
