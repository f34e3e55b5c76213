#pragma once
/// One control step of each AutoMoDe behaviour (modules-and-fsm.md §2), on RM1.2 inputs.
#include "core/random/random_stream.h"
#include "core/rm1/reference_model_1_2.h"

namespace automode {

enum BehaviourId : int { kExploration = 0, kStop = 1, kPhototaxis = 2, kAntiPhototaxis = 3, kAttraction = 4, kRepulsion = 5 };

/// Exploration's internal state; reset on entering its FSM state.
struct ExplorationState {
  bool turning = false;
  int steps_left = 0;  ///< signed turn counter k
  bool turn_left = false;
};

/// Exploration: walk straight; on an obstacle in front draw a turn of max(1, k) steps, k ∈ {0..r−1}.
WheelCommand exploration_step(ExplorationState& state, int r, const ReferenceModel12& rm, RandomStream& control);
/// Phototaxis (sign +1) and anti-phototaxis (sign −1): ±L − 5·P.
WheelCommand phototaxis_step(const ReferenceModel12& rm, double sign);
/// Attraction: rab(α) − 6·P.
WheelCommand attraction_step(const ReferenceModel12& rm, int alpha);
/// Repulsion: −ρ·rab(ρ) − 5·P (the neighbour term scaled twice, quirk C13).
WheelCommand repulsion_step(const ReferenceModel12& rm, int rho);

}  // namespace automode
