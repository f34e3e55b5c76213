#include "core/fsm/pfsm_executor.h"

namespace automode {

void PfsmExecutor::reset(const CompiledPfsm* fsm) {
  fsm_ = fsm;
  state_ = 0;
  entering_ = true;
  order_.clear();
  order_.reserve(fsm->max_edges);
  exploration_ = {};
}

WheelCommand PfsmExecutor::step(const ReferenceModel12& rm, RandomStream& control) {
  const CompiledState& s = fsm_->states[state_];
  if (entering_) exploration_ = {};

  WheelCommand command;
  switch (s.behaviour) {
    case kExploration: command = exploration_step(exploration_, s.gain, rm, control); break;
    case kStop: command = {0, 0}; break;
    case kPhototaxis: command = phototaxis_step(rm, +1.0); break;
    case kAntiPhototaxis: command = phototaxis_step(rm, -1.0); break;
    case kAttraction: command = attraction_step(rm, s.gain); break;
    case kRepulsion: command = repulsion_step(rm, s.gain); break;
    default: break;
  }

  if (entering_) {
    order_.clear();
    for (int j = 0; j < s.edge_count; ++j) order_.push_back(s.first_edge + j);
    entering_ = false;
    return command;
  }
  control.shuffle(order_.data(), static_cast<int>(order_.size()));
  for (int index : order_) {
    const CompiledEdge& e = fsm_->edges[index];
    if (condition_fires(e.condition, e.params, rm, control)) {
      state_ = e.target;
      entering_ = true;
      break;
    }
  }
  return command;
}

}  // namespace automode
