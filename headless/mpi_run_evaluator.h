#pragma once
/// The MPI side of a design: rank 0 hands single runs to the worker ranks as they become free
/// (no barrier but the batch the race waits for), workers simulate and report, and each worker's
/// idle time is measured.
#include <functional>
#include <string>
#include <vector>

#include "core/design/run_request.h"

namespace automode::cli {

class MpiRunEvaluator : public RunEvaluator {
 public:
  explicit MpiRunEvaluator(int ranks);
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override;
  /// tells the workers to stop and collects (idle seconds, busy seconds) per worker
  std::vector<std::pair<double, double>> stop_workers();

 private:
  int ranks_;
};

/// The loop of a worker rank: receives the task text, then runs until told to stop.
int mpi_worker_loop();

/// Rank 0: sends the task text to every worker (empty: abort).
void mpi_broadcast_task(const std::string& task_text);

}  // namespace automode::cli
