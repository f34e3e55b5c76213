#include "core/fsm/compiled_pfsm.h"

#include <algorithm>
#include <cstdint>

#include "core/modules/behaviours.h"
#include "core/modules/sensor_needs.h"

namespace automode {

namespace {
// the reference stores att, rep and ξ in unsigned 8-bit fields; rwm is truncated to an integer
int to_uint8(double v) { return static_cast<int>(static_cast<uint8_t>(static_cast<int>(v))); }
}  // namespace

CompiledPfsm CompiledPfsm::compile(const Pfsm& fsm) {
  CompiledPfsm c;
  for (const PfsmState& s : fsm.states) {
    CompiledState cs;
    cs.behaviour = s.behaviour;
    switch (s.behaviour) {
      case kExploration: cs.gain = static_cast<int>(s.params.get("rwm").value_or(0)); break;
      case kAttraction: cs.gain = to_uint8(s.params.get("att").value_or(0)); break;
      case kRepulsion: cs.gain = to_uint8(s.params.get("rep").value_or(0)); break;
      default: break;
    }
    cs.first_edge = static_cast<int>(c.edges.size());
    cs.edge_count = static_cast<int>(s.edges.size());
    c.max_edges = std::max(c.max_edges, cs.edge_count);
    for (const PfsmEdge& e : s.edges) {
      CompiledEdge ce;
      ce.target = e.target;
      ce.condition = e.condition;
      const double p = e.params.get("p").value_or(0);
      if (e.condition == kNeighborsCount || e.condition == kInvertedNeighborsCount) {
        ce.params.xi = to_uint8(p);
        ce.params.eta = e.params.get("w").value_or(0);
      } else {
        ce.params.beta = p;
      }
      c.edges.push_back(ce);
      cs.edge_needs |= condition_needs(e.condition);
    }
    cs.behaviour_needs = behaviour_needs(cs.behaviour);
    c.needs |= cs.behaviour_needs | cs.edge_needs;
    c.states.push_back(cs);
  }
  return c;
}

}  // namespace automode
