#include "views/snapshot_interpolation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace automode::views {

ArenaSnapshot interpolate_snapshots(const ArenaSnapshot& from, const ArenaSnapshot& to, double alpha) {
  if (from.robots.size() != to.robots.size()) return to;
  alpha = std::clamp(alpha, 0.0, 1.0);
  ArenaSnapshot out = from;
  for (size_t i = 0; i < out.robots.size(); ++i) {
    const Pose a = from.robots[i].pose, b = to.robots[i].pose;
    double turn = std::remainder(b.theta - a.theta, 2 * std::numbers::pi);  // shorter arc
    out.robots[i].pose = {a.x + alpha * (b.x - a.x), a.y + alpha * (b.y - a.y),
                          std::remainder(a.theta + alpha * turn, 2 * std::numbers::pi)};
  }
  return out;
}

}  // namespace automode::views
