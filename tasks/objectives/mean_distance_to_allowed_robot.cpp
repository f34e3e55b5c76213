#include "tasks/objectives/mean_distance_to_allowed_robot.h"

#include <algorithm>
#include <cmath>

#include "core/util/number_format.h"
#include "tasks/objectives/final_poses_measure.h"

namespace automode {

double mean_nearest_distance(const PointSet& points, std::span<const Vec2> robots) {
  const size_t n = points.size();
  if (n == 0 || robots.empty()) return 0;
  // blocks of points, robots outer and points inner, so the min loop vectorises
  constexpr size_t kBlock = 256;
  double best[kBlock];
  double sum = 0;
  const double* px = points.x.data();
  const double* py = points.y.data();
  for (size_t start = 0; start < n; start += kBlock) {
    const size_t m = std::min(kBlock, n - start);
    for (size_t k = 0; k < m; ++k) best[k] = INFINITY;
    for (Vec2 r : robots) {
      for (size_t k = 0; k < m; ++k) {
        const double dx = px[start + k] - r.x, dy = py[start + k] - r.y;
        const double d2 = dx * dx + dy * dy;
        best[k] = d2 < best[k] ? d2 : best[k];
      }
    }
    for (size_t k = 0; k < m; ++k) sum += std::sqrt(best[k]);
  }
  return sum / static_cast<double>(n);
}

MeanDistanceToAllowedRobot::MeanDistanceToAllowedRobot(MeanDistanceToAllowedRobotParams params)
    : params_(std::move(params)) {
  const Dodecagon arena(params_.arena_side);
  points_ = grid_points(arena, params_.domain ? &*params_.domain : nullptr, params_.grid_h);
}

std::unique_ptr<ObjectiveMeasure> MeanDistanceToAllowedRobot::start(int robot_count, int) const {
  return std::make_unique<FinalPosesMeasure<MeanDistanceToAllowedRobot>>(*this, robot_count);
}

bool MeanDistanceToAllowedRobot::allowed(Vec2 robot) const {
  for (const Region& f : params_.forbidden)
    if (region_contains(f, robot)) return false;
  return true;
}

ObjectiveResult MeanDistanceToAllowedRobot::evaluate(std::span<const Pose> poses) const {
  Vec2 allowed_robots[64];
  std::vector<Vec2> many;
  size_t count = 0;
  for (const Pose& p : poses) {
    const Vec2 c{p.x, p.y};
    if (!allowed(c)) continue;
    if (count < 64) allowed_robots[count] = c;
    else {
      if (many.empty()) many.assign(allowed_robots, allowed_robots + 64);
      many.push_back(c);
    }
    ++count;
  }
  if (count == 0) return {params_.fallback_distance, {"no_allowed_robot"}};
  std::span<const Vec2> robots = count <= 64 ? std::span<const Vec2>(allowed_robots, count) : std::span<const Vec2>(many);
  return {mean_nearest_distance(points_, robots), {}};
}

std::string MeanDistanceToAllowedRobot::describe() const {
  auto f = [](double v) { return format_stream_default(v); };
  std::string s = "mean distance from a point of " +
                  (params_.domain ? "[" + describe_region(*params_.domain) + "]" : std::string("the arena")) +
                  " to the closest robot outside";
  for (const Region& r : params_.forbidden) s += " [" + describe_region(r) + "]";
  return s + " (grid " + f(params_.grid_h) + " m, " + std::to_string(points_.size()) + " points, fallback " +
         f(params_.fallback_distance) + " m)";
}

}  // namespace automode
