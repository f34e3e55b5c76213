#include "core/modules/wheel_rule.h"

#include <algorithm>

namespace automode {

WheelCommand wheels_towards(Vec2 v, double vmax) {
  // θ = angle of v in [0, 2π): 0 < θ < π exactly when v.y > 0, and cos θ = v.x / |v|
  const double cos_theta = v.x / length(v);
  double left, right;
  if (v.y > 0) {  // target on the left
    right = 1;
    left = cos_theta;
  } else {
    left = 1;
    right = cos_theta;
  }
  const double factor = vmax / std::max(std::fabs(left), std::fabs(right));
  return {left * factor, right * factor};
}

}  // namespace automode
