#pragma once
/// What a design method asks the engine to simulate, and what comes back. core/ knows nothing of
/// the simulator: an implementation of RunEvaluator (threads, MPI, a replayed ledger) does the runs.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace automode {

/// One simulation: a design (canonical FSM string, or "weights:" + 50 numbers) on one seed.
struct RunRequest {
  int64_t candidate = 0;   ///< design-wide candidate id (ledger key)
  std::string design;      ///< canonical FSM string, or "weights:w0 w1 … w49"
  uint64_t seed = 0;       ///< the instance: initial condition and all noise streams
  int iteration = 0;       ///< race / generation number, for the ledger
  int instance = 0;        ///< index of the seed in the design's instance list (1-based), for the ledger
  int task = 0;            ///< race task t (1-based) or run index within a generation, for the ledger
  std::string phase;       ///< e.g. "race", "generation", "post-evaluation"
};

/// The result of one simulation.
struct RunOutcome {
  double score = 0;  ///< F
  double cost = 0;   ///< −F for maximised tasks, F for minimised ones; +∞ if the run failed
  std::vector<std::string> flags;
  double wall_ms = 0;
  bool failed = false;
  std::string error;
};

/// Called once per finished run (request index, outcome), one call at a time, as runs finish.
using RunDone = std::function<void(size_t, const RunOutcome&)>;

/// Runs batches of simulations; outcomes in request order. Implementations may run a batch in
/// parallel but must return results that depend only on each request.
class RunEvaluator {
 public:
  virtual ~RunEvaluator() = default;
  /// runs the batch, reporting each run to `on_done` as soon as it finishes (ledger, progress)
  virtual std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) = 0;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch) { return run(batch, {}); }
};

/// Prefix marking an EvoStick design in RunRequest::design.
inline constexpr std::string_view kWeightsPrefix = "weights:";

}  // namespace automode
