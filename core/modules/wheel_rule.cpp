#include "core/modules/wheel_rule.h"

#include <algorithm>

namespace automode {

WheelCommand wheels_towards(Vec2 v, double vmax) {
  const double theta = wrap_unsigned(angle_of(v));
  double left, right;
  if (theta > 0 && theta < std::numbers::pi) {  // target on the left
    right = 1;
    left = std::cos(theta);
  } else {
    left = 1;
    right = std::cos(theta);
  }
  const double factor = vmax / std::max(std::fabs(left), std::fabs(right));
  return {left * factor, right * factor};
}

}  // namespace automode
