#pragma once
/// One evaluation (a whole run) and batches of them on a thread pool. A run's result depends
/// only on (world, design, seed, options), never on the number of threads.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/util/expected.h"
#include "simulation/simulation.h"

namespace automode {

struct EvaluationResult {
  uint64_t seed = 0;
  double score = 0;
  std::vector<std::string> flags;
  PenetrationStats penetration;
  uint64_t state_hash = 0;
  int ticks = 0;
  int box2d_steps = 0;
  double cpu_ms = 0;  ///< wall time of this run on its thread
};

/// Called after every tick of a run (pose recording, GUI snapshots).
using TickCallback = std::function<void(const Simulation&)>;

Expected<EvaluationResult> evaluate_run(const World& world, const Design& design, uint64_t seed,
                                        const SimulationOptions& options = {}, const TickCallback& on_tick = {});

/// Runs every seed on `jobs` threads; results in seed order. `on_done(count)` after each run.
std::vector<Expected<EvaluationResult>> evaluate_seeds(const World& world, const Design& design,
                                                       const std::vector<uint64_t>& seeds, int jobs,
                                                       const SimulationOptions& options = {},
                                                       const std::function<void(int)>& on_done = {});

/// Hardware threads, at least 1.
int default_jobs();

}  // namespace automode
