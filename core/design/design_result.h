#pragma once
/// What a design method returns and reports while it runs.
#include <string>

#include "core/design/evostick.h"
#include "core/design/race.h"

namespace automode {

struct DesignResult {
  std::string best;               ///< canonical FSM string, or "weights:" + 50 numbers
  double best_mean_cost = 0;      ///< over the instances it was last raced / post-evaluated on
  int best_instances = 0;         ///< how many
  long runs_used = 0;
  int iterations = 0;             ///< races (Vanilla 1, Chocolate N_iter) or generations (EvoStick)
  std::string stop_reason;
};

/// Receives a method's progress; every callback is optional.
class DesignObserver {
 public:
  virtual ~DesignObserver() = default;
  /// an iteration (race) starts with `candidates` candidates and a budget of `budget` runs
  virtual void on_iteration(int /*iteration*/, int /*candidates*/, long /*budget*/, int /*elites*/) {}
  virtual void on_race_step(const RaceStep&) {}
  virtual void on_race_end(int /*iteration*/, const RaceResult&) {}
  virtual void on_soft_restart(int /*iteration*/, int /*similar_pairs*/) {}
  virtual void on_generation(const EvoStickGeneration&) {}
};

}  // namespace automode
