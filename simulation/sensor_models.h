#pragma once
/// Noise-free sensor responses of the simulated e-puck (robot-model.md §5–§7).
#include <algorithm>
#include <array>

#include "core/geometry/vec2.h"

namespace automode {

/// ARGoS proximity curve: clip(298.701d² − 36.8961d + 1.08212, 0, 1) for a hit at d ≤ 0.05 m.
inline double proximity_response(double d) {
  if (!(d <= 0.05)) return 0;
  return std::clamp(298.701 * d * d - 36.8961 * d + 1.08212, 0.0, 1.0);
}

/// Light intensity factor f = exp(−2D/I) if D/I ≤ 2.5, else 0 (D the 3-D distance).
double light_factor(double distance, double intensity);

/// Adds f·(1 − 2δ_i/π) to each sensor whose direction is within π/2 of the light bearing φ.
void add_light_contribution(std::array<double, 8>& readings, double bearing, double f);

}  // namespace automode
