#pragma once
/// A design as a job on disk (DIR): settings.json written first, evaluations.csv (the ledger and
/// checkpoint) appended as runs finish, log.jsonl rewritten as the method proceeds, design.json
/// written atomically at the end. `resume` re-reads every setting from DIR and finishes with the
/// result an uninterrupted run would have given.
#include <cstdint>
#include <functional>
#include <string>

#include "core/design/design_result.h"
#include "core/design/run_request.h"
#include "core/util/expected.h"

namespace automode {

struct DesignSettings {
  std::string method;     ///< vanilla, chocolate, evostick
  std::string task_name;  ///< as given (built-in id or file)
  std::string task_text;  ///< the task's JSON, stored so a resume runs on exactly the same task
  long budget = 0;
  uint64_t seed = 1;
  std::string version;
  int min_survival = 0;        ///< 0: the method's default (Vanilla 1, Chocolate floor(2 + log2 d))
  bool post_selection = false; ///< Chocolate option (irace 4.x)
  bool elitist = false;        ///< Chocolate option: irace ≥ 2 elitist racing
  bool uniform_mutation = false;  ///< EvoStick option: U(−1, 1) as the reference code
};

/// Live figures for a progress display.
struct DesignProgress {
  long runs_done = 0;
  long budget = 0;
  int iteration = 0;
  int alive = 0;
  double best_mean_cost = 0;
  bool has_best = false;
};

/// Checks a method's name and its minimum budget; the message says the minimum.
Expected<bool> check_design_settings(const DesignSettings& settings, int max_states = 4, int max_edges = 4);

class DesignJob {
 public:
  /// A new job in `dir`, which must not exist; writes settings.json.
  static Expected<DesignJob> create(const std::string& dir, const DesignSettings& settings);
  /// A job interrupted (or finished) in `dir`.
  static Expected<DesignJob> resume(const std::string& dir);

  const DesignSettings& settings() const { return settings_; }
  const std::string& dir() const { return dir_; }
  /// true when design.json already exists
  bool finished() const;

  /// Runs (or finishes) the design with `simulator` doing the runs; `progress` after every batch
  /// and race step. Writes design.json; returns the result.
  Expected<DesignResult> run(RunEvaluator& simulator, const std::function<void(const DesignProgress&)>& progress = {});

  /// runs answered from the ledger of an interrupted session (after run())
  long replayed() const { return replayed_; }
  double simulated_ms() const { return simulated_ms_; }
  /// wall seconds the optimiser spent outside batches of runs, and inside them (after run())
  double optimiser_seconds() const { return optimiser_seconds_; }
  double run_seconds() const { return run_seconds_; }

 private:
  DesignJob(std::string dir, DesignSettings settings) : dir_(std::move(dir)), settings_(std::move(settings)) {}
  std::string dir_;
  DesignSettings settings_;
  long replayed_ = 0;
  double simulated_ms_ = 0;
  double optimiser_seconds_ = 0;
  double run_seconds_ = 0;
};

}  // namespace automode
