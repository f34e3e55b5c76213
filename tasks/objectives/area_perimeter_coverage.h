#pragma once
/// area_perimeter_coverage (tasks.md §4.4, §8), SPC: F = E[d_a]/c_a + E[d_p]/c_p at t = T, with d_a
/// the distance from a point of the square to the closest robot inside it and d_p the distance from
/// a point of the circle to the closest robot on the perimeter (|r_i − r| ≤ tolerance). A missing
/// kind of robot is a major failure: flag "major_failure" (the paper's and/or rule) with
/// "no_robot_in_square" and/or "no_robot_on_perimeter" saying which, and the fallback mean.
#include <span>

#include "core/geometry/pose.h"
#include "core/geometry/shapes.h"
#include "tasks/objectives/objective.h"
#include "tasks/objectives/region_grid.h"

namespace automode {

struct AreaPerimeterCoverageParams {
  Region square = OrientedBox{{-0.6, 0}, {0.6, 0.6}, 0};
  Circle circle{{0.6, 0}, 0.3};
  double tolerance = 0.04;
  double c_a = 0.08;
  double c_p = 0.06;
  double fallback_area = 0.85;
  double fallback_perimeter = 0.6;
  double grid_h = 0.01;
  int circle_points = 3600;
  double arena_side = 0.66;
};

/// The two terms of F before scaling.
struct AreaPerimeterTerms {
  double mean_area = 0;       ///< E[d_a], or the fallback
  double mean_perimeter = 0;  ///< E[d_p], or the fallback
  bool area_failed = false;
  bool perimeter_failed = false;
};

/// The area_perimeter_coverage measure definition, with its precomputed points (read-only, shared by
/// all runs); its measures refer to it, so it must outlive them.
class AreaPerimeterCoverage final : public ObjectiveDefinition {
 public:
  explicit AreaPerimeterCoverage(AreaPerimeterCoverageParams params);
  std::unique_ptr<ObjectiveMeasure> start(int robot_count, int total_ticks) const override;
  std::string measure_name() const override { return "area_perimeter_coverage"; }
  const AreaPerimeterCoverageParams& params() const { return params_; }
  std::string describe() const;

  const PointSet& square_points() const { return square_points_; }
  const PointSet& circle_points() const { return circle_points_; }
  bool on_perimeter(Vec2 robot) const;
  AreaPerimeterTerms terms(std::span<const Pose> poses) const;
  /// F and flags for one configuration of robots (the poses at T)
  ObjectiveResult evaluate(std::span<const Pose> poses) const;

 private:
  AreaPerimeterCoverageParams params_;
  PointSet square_points_;
  PointSet circle_points_;
};

}  // namespace automode
