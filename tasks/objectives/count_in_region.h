#pragma once
/// count_in_region (tasks.md §8): N(t) = robots whose centre is in a region; F = Σ_{t ≥ from_tick}
/// N(t), N(T) or N(T)/N. SCA and AAC (§4.1, §4.5) and the smoke task (§5.3).
#include "core/geometry/shapes.h"
#include "tasks/objectives/objective.h"

namespace automode {

enum class CountAggregate { SumOverTicks, Final, FinalFraction };

struct CountInRegionParams {
  Region region = Circle{};
  CountAggregate aggregate = CountAggregate::SumOverTicks;
  int from_tick = 1;  ///< first tick summed by sum_over_ticks
};

/// The count_in_region measure definition.
class CountInRegion final : public ObjectiveDefinition {
 public:
  explicit CountInRegion(CountInRegionParams params) : params_(std::move(params)) {}
  std::unique_ptr<ObjectiveMeasure> start(int robot_count, int total_ticks) const override;
  std::string measure_name() const override { return "count_in_region"; }
  const CountInRegionParams& params() const { return params_; }
  std::string describe() const;

 private:
  CountInRegionParams params_;
};

}  // namespace automode
