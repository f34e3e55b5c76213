#include "core/neural/evostick_network.h"

#include <algorithm>
#include <cmath>

namespace automode {

namespace {
struct GrayModel {
  double mean, sd;
};
// means and standard deviations of the reference's recorded real gray readings (left, centre, right)
constexpr GrayModel kGray[3] = {{0.407, 0.184}, {0.342, 0.119}, {0.423, 0.179}};
}  // namespace

std::array<double, kEvoInputs> evostick_inputs(const ReferenceModel12& rm, RandomStream& evo_ground) {
  std::array<double, kEvoInputs> x{};
  for (int i = 0; i < 8; ++i) x[i] = rm.raw_proximity()[i];
  for (int i = 0; i < 8; ++i) x[8 + i] = rm.raw_light()[i];
  const double g = rm.ground();
  for (int k = 0; k < 3; ++k) {
    if (g <= 0.1) x[16 + k] = 0;
    else if (g >= 0.95) x[16 + k] = 1;
    else x[16 + k] = std::clamp(kGray[k].mean + kGray[k].sd * evo_ground.normal(), 0.0, 1.0);
  }
  x[19] = 1.0 - 2.0 / (1.0 + std::exp(static_cast<double>(rm.neighbours())));
  PolarVector v = rm.rab(1.0);
  if (v.value > 0) v.value = 2.0 / (1.0 + std::exp(-v.value)) - 1.0;
  const Vec2 vv = v.vector();
  for (int k = 0; k < 4; ++k) x[20 + k] = std::max(0.0, dot(vv, unit((2 * k + 1) * std::numbers::pi / 4)));
  x[24] = 1.0;
  return x;
}

WheelCommand evostick_outputs(const EvoWeights& w, const std::array<double, kEvoInputs>& x) {
  double out[2];
  for (int o = 0; o < 2; ++o) {
    double s = 0;
    for (int i = 0; i < kEvoInputs; ++i) s += w[o * kEvoInputs + i] * x[i];
    const double y = 1.0 / (1.0 + std::exp(-4.924273 * s));
    out[o] = 0.12 * (2 * y - 1);
  }
  return {out[0], out[1]};
}

}  // namespace automode
