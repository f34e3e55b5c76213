#include "core/modules/behaviours.h"

#include "core/modules/wheel_rule.h"

namespace automode {

WheelCommand exploration_step(ExplorationState& s, int r, const ReferenceModel12& rm, RandomStream& control) {
  const double vmax = rm.vmax();
  if (!s.turning) {
    const PolarVector p = rm.prox();
    if (p.value >= 0.1 && p.angle >= -std::numbers::pi / 2 && p.angle <= std::numbers::pi / 2) {
      s.turning = true;
      s.steps_left = static_cast<int>(control.below(r));
      s.turn_left = p.angle < 0;  // obstacle on the right: turn left
    }
    // the turn starts at the next step
    return {vmax, vmax};
  }
  --s.steps_left;
  WheelCommand command = s.turn_left ? WheelCommand{-vmax, vmax} : WheelCommand{vmax, -vmax};
  if (s.steps_left <= 0) s.turning = false;
  return command;
}

WheelCommand phototaxis_step(const ReferenceModel12& rm, double sign) {
  Vec2 v = rm.light_vector() * sign - rm.prox_vector() * 5.0;
  return wheels_towards(apply_weak_vector_rule(v), rm.vmax());
}

WheelCommand attraction_step(const ReferenceModel12& rm, int alpha) {
  Vec2 v = rm.rab_vector(alpha) - rm.prox_vector() * 6.0;
  return wheels_towards(apply_weak_vector_rule(v), rm.vmax());
}

WheelCommand repulsion_step(const ReferenceModel12& rm, int rho) {
  Vec2 v = rm.rab_vector(rho) * (-static_cast<double>(rho)) - rm.prox_vector() * 5.0;
  return wheels_towards(apply_weak_vector_rule(v), rm.vmax());
}

}  // namespace automode
