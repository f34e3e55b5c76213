#pragma once
/// largest_component_coverage (tasks.md §4.2, §8), LCN: at t = T, the area of the union of the
/// cover discs of the largest connected component (edge when centre distance < connect_radius),
/// clipped to the arena or to a disc, by grid quadrature over the component's enlarged bounding box.
#include <span>

#include "core/geometry/dodecagon.h"
#include "core/geometry/pose.h"
#include "tasks/objectives/objective.h"

namespace automode {

enum class ComponentTieBreak { LargestArea, First };

struct LargestComponentCoverageParams {
  double connect_radius = 0.25;
  double cover_radius = 0.35;
  double clip_disc_radius = 0;  ///< 0: clip to the arena; R > 0: clip to the disc of radius R ("disc:R")
  double grid_h = 0.005;
  ComponentTieBreak tie_break = ComponentTieBreak::LargestArea;
  double arena_side = 0.66;
};

/// The largest_component_coverage measure definition; its measures refer to it, so it must outlive them.
class LargestComponentCoverage final : public ObjectiveDefinition {
 public:
  explicit LargestComponentCoverage(LargestComponentCoverageParams params);
  std::unique_ptr<ObjectiveMeasure> start(int robot_count, int total_ticks) const override;
  std::string measure_name() const override { return "largest_component_coverage"; }
  const LargestComponentCoverageParams& params() const { return params_; }
  std::string describe() const;

  /// F for one configuration of robots (the poses at T)
  double evaluate(std::span<const Pose> poses) const;
  /// area of (∪ cover discs of `centres`) ∩ clip, by the grid rule
  double coverage_area(std::span<const Vec2> centres) const;

 private:
  bool inside_clip(Vec2 p) const;
  LargestComponentCoverageParams params_;
  Dodecagon arena_;
};

}  // namespace automode
