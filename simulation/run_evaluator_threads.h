#pragma once
/// The RunEvaluator of one process: a batch's runs spread over `jobs` threads, results in request
/// order, each depending only on its (design, seed).
#include <functional>

#include "core/design/run_request.h"
#include "simulation/simulation_options.h"
#include "simulation/world.h"

namespace automode {

class ThreadedRunEvaluator : public RunEvaluator {
 public:
  ThreadedRunEvaluator(const World& world, int jobs, SimulationOptions options = {});
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override;

 private:
  const World& world_;
  int jobs_;
  SimulationOptions options_;
};

/// One run of a design given as text (RunRequest::design); cost from the task's direction.
RunOutcome run_design_text(const World& world, const std::string& design, uint64_t seed,
                           const SimulationOptions& options = {});

}  // namespace automode
