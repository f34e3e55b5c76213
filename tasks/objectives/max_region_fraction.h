#pragma once
/// max_region_fraction (tasks.md §5.1, §8): F = max_k N_k(T) / N, Vanilla's aggregation.
#include <vector>

#include "core/geometry/shapes.h"
#include "tasks/objectives/objective.h"

namespace automode {

struct MaxRegionFractionParams {
  std::vector<Region> regions;
};

/// The max_region_fraction measure definition; its measures refer to it, so it must outlive them.
class MaxRegionFraction final : public ObjectiveDefinition {
 public:
  explicit MaxRegionFraction(MaxRegionFractionParams params) : params_(std::move(params)) {}
  std::unique_ptr<ObjectiveMeasure> start(int robot_count, int total_ticks) const override;
  std::string measure_name() const override { return "max_region_fraction"; }
  const MaxRegionFractionParams& params() const { return params_; }
  std::string describe() const;

 private:
  MaxRegionFractionParams params_;
};

}  // namespace automode
