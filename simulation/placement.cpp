#include "simulation/placement.h"

#include <cmath>
#include <string>

#include "simulation/epuck_geometry.h"

namespace automode {

Expected<std::vector<Pose>> place_robots(const StaticGeometry& world, int robot_count, RandomStream& rng) {
  const PlacementSpec& spec = world.task().placement;
  std::vector<Pose> poses;
  poses.reserve(robot_count);
  const double min_pair = 2 * epuck::kRadius;
  for (int i = 0; i < robot_count; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < spec.max_tries && !placed; ++attempt) {
      const double radius = spec.radius_m * std::sqrt(rng.uniform());
      const double angle = 2 * std::numbers::pi * rng.uniform();
      const double heading = 2 * std::numbers::pi * rng.uniform();
      const Vec2 p = unit(angle) * radius;
      if (!world.arena().contains(p)) continue;
      if (world.static_distance(p) < epuck::kRadius) continue;
      bool clear = true;
      for (const Pose& q : poses)
        if (length_squared(p - Vec2{q.x, q.y}) < min_pair * min_pair) { clear = false; break; }
      if (!clear) continue;
      poses.push_back({p.x, p.y, heading});
      placed = true;
    }
    if (!placed)
      return Error{"placement failed: robot " + std::to_string(i + 1) + " found no free spot in " +
                   std::to_string(spec.max_tries) + " tries"};
  }
  return poses;
}

}  // namespace automode
