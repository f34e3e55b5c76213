#include "simulation/sensor_models.h"

#include <algorithm>
#include <cmath>

#include "core/rm1/rm1_io.h"

namespace automode {

double proximity_response(double d) {
  if (!(d <= 0.05)) return 0;
  return std::clamp(298.701 * d * d - 36.8961 * d + 1.08212, 0.0, 1.0);
}

double light_factor(double distance, double intensity) {
  if (intensity <= 0) return 0;
  const double l = distance / intensity;
  return l <= 2.5 ? std::exp(-2 * l) : 0.0;
}

void add_light_contribution(std::array<double, 8>& readings, double bearing, double f) {
  for (int i = 0; i < 8; ++i) {
    const double delta = std::fabs(wrap_signed(bearing - kSensorAngles[i]));
    if (delta < std::numbers::pi / 2) readings[i] += f * (1 - 2 * delta / std::numbers::pi);
  }
}

}  // namespace automode
