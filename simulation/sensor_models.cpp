#include "simulation/sensor_models.h"

#include <algorithm>
#include <cmath>

#include "core/rm1/rm1_io.h"

namespace automode {

double light_factor(double distance, double intensity) {
  if (intensity <= 0) return 0;
  const double l = distance / intensity;
  return l <= 2.5 ? std::exp(-2 * l) : 0.0;
}

void add_light_contribution(std::array<double, 8>& readings, double bearing, double f) {
  // bearing ∈ (−π, π] and the sensor angles ∈ (0, 2π), so bearing − angle ∈ (−3π, π): one turn at
  // most to add, which wrap_signed would do too; branch-free, so the 8 ramps vectorise
  constexpr double pi = std::numbers::pi;
  for (int i = 0; i < 8; ++i) {
    double d = bearing - kSensorAngles[i];
    d = d <= -pi ? d + 2 * pi : d;
    const double delta = std::fabs(d);
    readings[i] += delta < pi / 2 ? f * (1 - 2 * delta / pi) : 0.0;
  }
}

}  // namespace automode
