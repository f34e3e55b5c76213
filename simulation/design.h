#pragma once
/// A design to evaluate: a PFSM (AutoMoDe) or an EvoStick network. Read-only during runs.
#include <string>

#include "core/fsm/compiled_pfsm.h"
#include "core/fsm/pfsm.h"
#include "core/neural/evostick_network.h"

namespace automode {

struct Design {
  enum class Kind { Fsm, Network };
  Kind kind = Kind::Fsm;
  Pfsm fsm;
  CompiledPfsm compiled;
  EvoWeights weights{};

  static Design from_fsm(const Pfsm& fsm);
  static Design from_weights(const EvoWeights& weights);
};

}  // namespace automode
