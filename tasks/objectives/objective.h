#pragma once
/// The objective-measure interface (tasks.md §8): a read-only definition parsed from a task file
/// starts one mutable measure per run, which is fed the poses of every tick, so the same code
/// scores a simulated run and an imported tracking log.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/geometry/pose.h"

namespace automode {

enum class Direction { Max, Min };

/// The cost a design method minimises for a score F (design-methods.md §1; irace minimises too):
/// −F for a maximised objective, F for a minimised one. score_of_cost is its inverse. The only
/// place the sign is decided.
inline double cost_of_score(double score, Direction direction) { return direction == Direction::Max ? -score : score; }
inline double score_of_cost(double cost, Direction direction) { return direction == Direction::Max ? -cost : cost; }

/// F and the flags a measure raised (e.g. "major_failure", "no_allowed_robot").
struct ObjectiveResult {
  double value = 0;
  std::vector<std::string> flags;
};

/// Per-run state of a measure.
class ObjectiveMeasure {
 public:
  virtual ~ObjectiveMeasure() = default;
  /// poses of all robots (index = robot id − 1) at tick t = 1..T, after the physics of that tick
  virtual void observe(int tick, std::span<const Pose> poses) = 0;
  /// F after the last observed tick (T)
  virtual ObjectiveResult finish() = 0;
  /// F if the run ended after the last observed tick, for live display; equals finish() after
  /// tick T. Before any tick: the value of no observation, as finish() would give it (0 for the
  /// counts, the fallback of a coverage measure).
  virtual ObjectiveResult current() const = 0;
};

/// A measure with its parameters, shared read-only by all runs of a task.
class ObjectiveDefinition {
 public:
  virtual ~ObjectiveDefinition() = default;
  virtual std::unique_ptr<ObjectiveMeasure> start(int robot_count, int total_ticks) const = 0;
  virtual std::string measure_name() const = 0;
};

}  // namespace automode
