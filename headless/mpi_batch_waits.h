#pragma once
/// Where the slots of an MPI design spend their time, batch by batch and iteration by iteration.
/// A slot is one simulating process (rank 0's own evaluation thread or a worker rank); times are
/// slot-seconds, summed over the slots. Within a batch a slot is busy (running a simulation),
/// waiting for its next run (hand-over: messages, rank 0's polling), or done with nothing left to
/// take while the batch's last runs finish — the wait at the race's synchronisation point, since
/// the race tests only complete instances. Between batches every slot waits for the optimiser
/// (the race's tests, sampling, the ledger). No MPI in here: the evaluator feeds measured records.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace automode::cli {

/// One batch as rank 0 measured it; times in seconds on rank 0's clock.
struct BatchRecord {
  int iteration = 0;
  std::string phase;
  long runs = 0;
  double start_s = 0, end_s = 0;  ///< first hand-out, last result handled
  double busy_s = 0;              ///< Σ wall time of the runs on their slots
  double handover_s = 0;          ///< Σ over slots of the gaps before and between their runs
  double dispatcher_cpu_s = 0;    ///< CPU time of rank 0's dispatching thread during the batch
};

/// The figures of one iteration (or generation, or phase) of one session.
struct IterationWaits {
  int session = 1, iteration = 0;
  std::string phase;
  long batches = 0, runs = 0, batch_min = 0, batch_max = 0;
  double wall_s = 0;  ///< Σ over its batches of (gap before the batch + the batch)
  double busy_s = 0, handover_s = 0, sync_wait_s = 0, optimiser_wait_s = 0, dispatcher_cpu_s = 0;
  /// share of the slots' time spent simulating
  double efficiency(int slots) const { return wall_s > 0 ? busy_s / (slots * wall_s) : 0; }
};

class BatchWaits {
 public:
  /// `slots` simulate in parallel, `ranks` MPI processes; `session` numbers this process's rows
  /// (a resumed design appends a new session). Time 0 is when the session's evaluator started:
  /// the gap before the first batch is the job's start-up (and ledger replay on resume).
  BatchWaits(int ranks, int slots, int session);

  /// Adds a finished batch; returns the iteration it closes when it starts a new (iteration, phase).
  std::optional<IterationWaits> add(const BatchRecord& batch);
  /// Closes the open iteration (end of the design); nothing when it is empty.
  std::optional<IterationWaits> finish();

  const std::vector<IterationWaits>& iterations() const { return closed_; }
  /// the session's totals over every batch so far
  IterationWaits totals() const { return totals_; }
  int slots() const { return slots_; }
  int session() const { return session_; }

  static const char* waits_header();
  static const char* batches_header();
  /// CSV rows (no header) of the closed iterations, and of every batch added
  std::string waits_rows() const;
  std::string batches_rows() const { return batch_rows_; }
  /// one line for the progress output
  std::string summary(const IterationWaits& w, std::string_view label) const;

 private:
  int ranks_, slots_, session_;
  double previous_end_s_ = 0;
  long batch_count_ = 0;
  std::optional<IterationWaits> open_;
  std::vector<IterationWaits> closed_;
  IterationWaits totals_;
  std::string batch_rows_;
};

/// The session number after those in an existing file of either format (its first column), 1 when
/// `csv` is empty or holds only the header; nullopt when its header is not `header`.
std::optional<int> next_session(std::string_view csv, std::string_view header);

/// 100 · part / whole, 0 when whole is 0: the shares of the waits summaries
double percent(double part, double whole);

}  // namespace automode::cli
