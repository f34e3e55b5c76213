#pragma once
/// Runs a compiled PFSM on one robot with AutoMoDe's semantics (modules-and-fsm.md §4): start in
/// state 0, no transition tested on the entry step, edges shuffled in place, first firing wins.
#include <vector>

#include "core/fsm/compiled_pfsm.h"
#include "core/modules/behaviours.h"

namespace automode {

class PfsmExecutor {
 public:
  /// Start of a run; `fsm` must outlive the executor.
  void reset(const CompiledPfsm* fsm);
  /// One control step: behaviour of the current state, then (unless just entered) the transitions.
  WheelCommand step(const ReferenceModel12& rm, RandomStream& control);
  int state() const { return state_; }
  /// SensorNeed bits the next step() reads: its state's behaviour, and its conditions unless entering
  unsigned needs() const {
    const CompiledState& s = fsm_->states[state_];
    if (entering_) return s.behaviour_needs;
    // a turning Exploration steps on without looking (entering resets the turn)
    const bool turning = s.behaviour == kExploration && exploration_.turning;
    return (turning ? 0u : s.behaviour_needs) | s.edge_needs;
  }

 private:
  const CompiledPfsm* fsm_ = nullptr;
  int state_ = 0;
  bool entering_ = true;
  std::vector<int> order_;  ///< edge indices of the current state, shuffled in place
  ExplorationState exploration_;
};

}  // namespace automode
