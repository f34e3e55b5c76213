#pragma once
/// A RunEvaluator the GUI can stop: it hands the inner evaluator a batch in chunks of a few runs
/// per thread and, once cancelled, throws RunsCancelled before the next chunk. The design method
/// unwinds without writing design.json; every finished run is already in the ledger, so the
/// directory resumes to the result an uninterrupted design gives (design_job.h).
#include <atomic>
#include <exception>

#include "core/design/run_request.h"

namespace automode::studio {

/// Thrown out of run() after a cancel; caught by whoever started the design.
struct RunsCancelled : std::exception {
  const char* what() const noexcept override { return "the design was cancelled"; }
};

class CancellableEvaluator : public RunEvaluator {
 public:
  /// `chunk`: runs handed to `inner` at a time (≥ 1); a cancel waits for at most one chunk
  CancellableEvaluator(RunEvaluator& inner, const std::atomic<bool>& cancelled, size_t chunk);
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override;

 private:
  RunEvaluator& inner_;
  const std::atomic<bool>& cancelled_;
  size_t chunk_;
};

}  // namespace automode::studio
