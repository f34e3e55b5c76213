#include "app/objective_replay.h"

#include <limits>

namespace automode::studio {

void ObjectiveReplay::reset(const ObjectiveDefinition* definition, int robots, int total_ticks) {
  definition_ = definition;
  robots_ = robots;
  total_ticks_ = total_ticks;
  restart();
}

void ObjectiveReplay::restart() {
  measure_ = definition_ ? definition_->start(robots_, total_ticks_) : nullptr;
  observed_ = 0;
}

void ObjectiveReplay::observe(std::span<const Pose> poses) {
  if (!measure_ || robots_ <= 0) return;
  for (size_t at = 0; at + static_cast<size_t>(robots_) <= poses.size(); at += static_cast<size_t>(robots_))
    measure_->observe(++observed_, poses.subspan(at, static_cast<size_t>(robots_)));
}

ObjectiveResult ObjectiveReplay::current() const {
  if (!measure_) return {std::numeric_limits<double>::quiet_NaN(), {}};
  return measure_->current();
}

}  // namespace automode::studio
