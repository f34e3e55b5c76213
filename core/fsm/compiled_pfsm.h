#pragma once
/// A PFSM reduced to the effective values AutoMoDe acts on (truncated rwm, 8-bit att/rep and ξ),
/// laid out flat for the tick loop. Built once per design, shared read-only by all runs.
#include <vector>

#include "core/fsm/pfsm.h"
#include "core/modules/conditions.h"

namespace automode {

struct CompiledEdge {
  int target = 0;
  int condition = 0;
  ConditionParams params;
};

struct CompiledState {
  int behaviour = 0;
  int gain = 0;  ///< r for Exploration, α for Attraction, ρ for Repulsion
  int first_edge = 0;
  int edge_count = 0;
  unsigned behaviour_needs = 0;  ///< SensorNeed bits its behaviour reads
  unsigned edge_needs = 0;       ///< SensorNeed bits its outgoing conditions read
};

struct CompiledPfsm {
  std::vector<CompiledState> states;
  std::vector<CompiledEdge> edges;
  int max_edges = 0;
  unsigned needs = 0;  ///< SensorNeed bits any state's behaviour or condition reads


  static CompiledPfsm compile(const Pfsm& fsm);
};

}  // namespace automode
