#include "core/geometry/dodecagon.h"

#include <limits>

namespace automode {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Dodecagon::Dodecagon(double side)
    : side_(side),
      apothem_(side / (2 * std::tan(15 * kDeg))),
      circumradius_(side / (2 * std::sin(15 * kDeg))) {
  for (int k = 0; k < 12; ++k) normals_[k] = unit(30 * kDeg * k);
}

double Dodecagon::area() const { return 3 * (2 + std::sqrt(3.0)) * side_ * side_; }

Vec2 Dodecagon::vertex(int k) const { return unit((15 + 30 * k) * kDeg) * circumradius_; }

bool Dodecagon::contains(Vec2 p) const {
  if (length_squared(p) <= apothem_ * apothem_) return true;  // inside the inscribed circle
  for (const Vec2& n : normals_)
    if (dot(p, n) > apothem_) return false;
  return true;
}

double Dodecagon::inner_distance(Vec2 p, int* side_index) const {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 12; ++k) {
    double d = apothem_ - dot(p, normals_[k]);
    if (d < best) {
      best = d;
      if (side_index) *side_index = k;
    }
  }
  return best;
}

}  // namespace automode
