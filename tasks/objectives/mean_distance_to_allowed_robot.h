#pragma once
/// mean_distance_to_allowed_robot (tasks.md §4.3, §8), CFA: at t = T, the mean over grid points of
/// the domain of the distance to the closest robot outside every forbidden region; when no robot is
/// allowed, the fallback distance for every point and the flag "no_allowed_robot".
#include <optional>
#include <span>
#include <vector>

#include "core/geometry/dodecagon.h"
#include "core/geometry/pose.h"
#include "core/geometry/shapes.h"
#include "tasks/objectives/objective.h"
#include "tasks/objectives/region_grid.h"

namespace automode {

struct MeanDistanceToAllowedRobotParams {
  std::vector<Region> forbidden;
  std::optional<Region> domain;  ///< nullopt: the arena interior
  double grid_h = 0.01;
  double fallback_distance = 2.5;
  double arena_side = 0.66;
};

/// The mean_distance_to_allowed_robot measure definition, with its precomputed grid (read-only,
/// shared by all runs); its measures refer to it, so it must outlive them.
class MeanDistanceToAllowedRobot final : public ObjectiveDefinition {
 public:
  explicit MeanDistanceToAllowedRobot(MeanDistanceToAllowedRobotParams params);
  std::unique_ptr<ObjectiveMeasure> start(int robot_count, int total_ticks) const override;
  std::string measure_name() const override { return "mean_distance_to_allowed_robot"; }
  const MeanDistanceToAllowedRobotParams& params() const { return params_; }
  std::string describe() const;

  const PointSet& points() const { return points_; }
  bool allowed(Vec2 robot) const;
  /// F and flags for one configuration of robots (the poses at T)
  ObjectiveResult evaluate(std::span<const Pose> poses) const;

 private:
  MeanDistanceToAllowedRobotParams params_;
  PointSet points_;
};

/// Mean over `points` of the distance to the closest of `robots` (robots non-empty); shared with SPC.
double mean_nearest_distance(const PointSet& points, std::span<const Vec2> robots);

}  // namespace automode
