#pragma once
/// F at any tick of a recorded run, from the run's poses alone: a fresh measure of the task's
/// objective is fed the recorded poses tick by tick (observe() is cheap) and asked for current()
/// at the ticks wanted (about 1 ms for the coverage tasks). Asking for later ticks continues the
/// same measure; an earlier tick starts a fresh one. Used on the GUI thread, never by the run.
#include <memory>
#include <span>

#include "core/geometry/pose.h"
#include "tasks/objectives/objective.h"

namespace automode::studio {

class ObjectiveReplay {
 public:
  /// a run of `robots` robots over `total_ticks` ticks scored by `definition` (kept by the caller)
  void reset(const ObjectiveDefinition* definition, int robots, int total_ticks);
  bool ready() const { return definition_ != nullptr; }
  /// the last tick fed to the measure (0: none, the initial placement)
  int observed() const { return observed_; }
  /// feeds the poses of tick observed() + 1, …: `poses` holds whole ticks, tick-major
  void observe(std::span<const Pose> poses);
  /// back to no observation
  void restart();
  /// F if the run ended at observed()
  ObjectiveResult current() const;

 private:
  const ObjectiveDefinition* definition_ = nullptr;
  std::unique_ptr<ObjectiveMeasure> measure_;
  int robots_ = 0;
  int total_ticks_ = 0;
  int observed_ = 0;
};

}  // namespace automode::studio
