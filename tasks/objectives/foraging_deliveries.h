#pragma once
/// foraging_deliveries (tasks.md §5.2, §8): each robot carries a flag, set within a source; outside
/// every source, a robot in the nest delivers (F += 1) if carrying and drops the flag.
#include <vector>

#include "core/geometry/shapes.h"
#include "tasks/objectives/objective.h"

namespace automode {

struct ForagingDeliveriesParams {
  std::vector<Region> sources;
  Region nest = HalfPlane{-0.6, true};
};

/// The foraging_deliveries measure definition; its measures refer to it, so it must outlive them.
/// A half-plane nest includes its boundary line (§5.2: "y ≤ −0.6").
class ForagingDeliveries final : public ObjectiveDefinition {
 public:
  explicit ForagingDeliveries(ForagingDeliveriesParams params) : params_(std::move(params)) {}
  std::unique_ptr<ObjectiveMeasure> start(int robot_count, int total_ticks) const override;
  std::string measure_name() const override { return "foraging_deliveries"; }
  const ForagingDeliveriesParams& params() const { return params_; }
  std::string describe() const;
  bool in_nest(Vec2 p) const;

 private:
  ForagingDeliveriesParams params_;
};

}  // namespace automode
