#include "tasks/objectives/area_perimeter_coverage.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/util/number_format.h"
#include "tasks/objectives/final_poses_measure.h"
#include "tasks/objectives/mean_distance_to_allowed_robot.h"

namespace automode {

AreaPerimeterCoverage::AreaPerimeterCoverage(AreaPerimeterCoverageParams params) : params_(std::move(params)) {
  const Dodecagon arena(params_.arena_side);
  square_points_ = grid_points(arena, &params_.square, params_.grid_h);
  const int m = params_.circle_points;
  circle_points_.x.resize(static_cast<size_t>(m));
  circle_points_.y.resize(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    const double phi = 2 * std::numbers::pi * (k + 0.5) / m;
    circle_points_.x[static_cast<size_t>(k)] = params_.circle.center.x + params_.circle.radius * std::cos(phi);
    circle_points_.y[static_cast<size_t>(k)] = params_.circle.center.y + params_.circle.radius * std::sin(phi);
  }
}

std::unique_ptr<ObjectiveMeasure> AreaPerimeterCoverage::start(int robot_count, int) const {
  return std::make_unique<FinalPosesMeasure<AreaPerimeterCoverage>>(*this, robot_count);
}

bool AreaPerimeterCoverage::on_perimeter(Vec2 robot) const {
  return std::fabs(length(robot - params_.circle.center) - params_.circle.radius) <= params_.tolerance;
}

AreaPerimeterTerms AreaPerimeterCoverage::terms(std::span<const Pose> poses) const {
  std::vector<Vec2> in_square, on_circle;
  in_square.reserve(poses.size());
  on_circle.reserve(poses.size());
  for (const Pose& p : poses) {
    const Vec2 c{p.x, p.y};
    if (region_contains(params_.square, c)) in_square.push_back(c);
    if (on_perimeter(c)) on_circle.push_back(c);
  }
  AreaPerimeterTerms t;
  t.area_failed = in_square.empty();
  t.perimeter_failed = on_circle.empty();
  t.mean_area = t.area_failed ? params_.fallback_area : mean_nearest_distance(square_points_, in_square);
  t.mean_perimeter = t.perimeter_failed ? params_.fallback_perimeter : mean_nearest_distance(circle_points_, on_circle);
  return t;
}

ObjectiveResult AreaPerimeterCoverage::evaluate(std::span<const Pose> poses) const {
  const AreaPerimeterTerms t = terms(poses);
  ObjectiveResult r{t.mean_area / params_.c_a + t.mean_perimeter / params_.c_p, {}};
  // the paper's rule (either kind missing) for the analysis, and which kind is missing for users
  if (t.area_failed || t.perimeter_failed) r.flags.push_back("major_failure");
  if (t.area_failed) r.flags.push_back("no_robot_in_square");
  if (t.perimeter_failed) r.flags.push_back("no_robot_on_perimeter");
  return r;
}

std::string AreaPerimeterCoverage::describe() const {
  auto f = [](double v) { return format_stream_default(v); };
  return "E[d_a]/" + f(params_.c_a) + " + E[d_p]/" + f(params_.c_p) + " with the area [" +
         describe_region(params_.square) + "] (" + std::to_string(square_points_.size()) +
         " points) and the perimeter of [" + describe_region(params_.circle) + "] (" +
         std::to_string(circle_points_.size()) + " points, tolerance " + f(params_.tolerance) +
         " m); fallbacks " + f(params_.fallback_area) + " / " + f(params_.fallback_perimeter) + " on major failure";
}

}  // namespace automode
