#include "simulation/design.h"

namespace automode {

Design Design::from_fsm(const Pfsm& fsm) {
  Design d;
  d.kind = Kind::Fsm;
  d.fsm = fsm;
  d.compiled = CompiledPfsm::compile(fsm);
  return d;
}

Design Design::from_weights(const EvoWeights& weights) {
  Design d;
  d.kind = Kind::Network;
  d.weights = weights;
  return d;
}

Design Design::from_function(ControllerFunction function) {
  Design d;
  d.kind = Kind::Function;
  d.function = std::make_shared<const ControllerFunction>(std::move(function));
  return d;
}

}  // namespace automode
