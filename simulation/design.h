#pragma once
/// A design to evaluate: a PFSM (AutoMoDe) or an EvoStick network. Read-only during runs.
#include <functional>
#include <memory>
#include <string>

#include "core/fsm/compiled_pfsm.h"
#include "core/fsm/pfsm.h"
#include "core/neural/evostick_network.h"
#include "core/util/expected.h"

namespace automode {

/// A controller given as code: wheel command of `robot` (0-based) from its RM1.2 layer and its
/// CONTROL stream. Must be safe to call from several runs at once.
using ControllerFunction = std::function<WheelCommand(int robot, const ReferenceModel12& rm, RandomStream& control)>;

struct Design {
  enum class Kind { Fsm, Network, Function };
  Kind kind = Kind::Fsm;
  Pfsm fsm;
  CompiledPfsm compiled;
  EvoWeights weights{};
  std::shared_ptr<const ControllerFunction> function;

  static Design from_fsm(const Pfsm& fsm);
  static Design from_weights(const EvoWeights& weights);
  static Design from_function(ControllerFunction function);
};

/// A design from its text form: a canonical FSM string, or "weights:" + 50 numbers in [−5, 5].
Expected<Design> parse_design(const std::string& text);

}  // namespace automode
