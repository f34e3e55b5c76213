#include "core/fsm/fsm_dot.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "core/modules/module_registry.h"
#include "core/util/number_format.h"

namespace automode {

namespace {

// AutoMoDe's GetDOTDescription: label, then "\n key=value" per parameter in std::map (sorted) order
std::string description(const ModuleSpec* module, int id, const ModuleParams& params) {
  std::string out = module ? std::string(module->label) : "Unknown" + std::to_string(id);
  auto sorted = params.values;
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [key, value] : sorted) out += "\\n" + key + "=" + format_stream_default(value);
  return out;
}

std::string condition_node(size_t i, size_t j) { return "C" + std::to_string(i) + "x" + std::to_string(j); }

}  // namespace

std::string fsm_to_dot(const Pfsm& fsm) {
  const auto& states = fsm.states;
  std::string out = "digraph finite_state_machine{rankdir=LR;";

  out += "node [shape = doublecircle]; ";
  if (!states.empty())
    out += "S0 [label=\"" + description(find_behaviour(states[0].behaviour), states[0].behaviour, states[0].params) +
           "\"; color=blue];";

  // the reference concatenates the other states without separators and ends them with one ';'
  out += "node [shape = circle];";
  for (size_t i = 1; i < states.size(); ++i)
    out += "S" + std::to_string(i) + " [label=\"" +
           description(find_behaviour(states[i].behaviour), states[i].behaviour, states[i].params) + "\"; color=blue]";
  if (states.size() > 1) out += ";";

  out += "node [shape = diamond];";
  for (size_t i = 0; i < states.size(); ++i)
    for (size_t j = 0; j < states[i].edges.size(); ++j) {
      const PfsmEdge& edge = states[i].edges[j];
      out += condition_node(i, j) + " [label=\"" + description(find_condition(edge.condition), edge.condition, edge.params) +
             "\"; color=green];";
    }
  for (size_t i = 0; i < states.size(); ++i)
    for (size_t j = 0; j < states[i].edges.size(); ++j) {
      out += "S" + std::to_string(i) + " -> " + condition_node(i, j) + ";";
      out += condition_node(i, j) + " -> S" + std::to_string(states[i].edges[j].target) + ";";
    }
  out += "}";
  return out;
}

}  // namespace automode
