#pragma once
/// The run ledger of a design (design-methods.md §1.1): every simulation, appended as it finishes to
/// DIR/evaluations.csv. It is also the checkpoint: on resume the optimiser starts again from its
/// seed and every run already in the ledger is answered from it instead of being simulated, so a
/// resumed design is identical to an uninterrupted one whatever moment it was killed at.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "core/design/run_request.h"
#include "core/util/expected.h"

namespace automode {

/// Thrown out of LedgerEvaluator::run when a row could not be written (a full disk, a file size
/// limit): the design method unwinds and the design job reports it; earlier rows are on disk.
struct LedgerWriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Fixed columns of evaluations.csv. `check` chains the rows (tamper evidence, issue 14 F6): each
/// row's check is ledger_check(the previous row's check, the row before its check); the first row
/// chains from the design's settings, so an edited, inserted or removed row, or a ledger resumed
/// under other settings, is found at its line.
inline constexpr const char* kLedgerHeader =
    "run,design_id,method,iteration,phase,task,instance,candidate,seed,score,cost,flags,wall_ms,version,n_sub,design,check";
/// The header of ledgers written before the check column (automode ≤ 0.3.0).
inline constexpr const char* kUncheckedLedgerHeader =
    "run,design_id,method,iteration,phase,task,instance,candidate,seed,score,cost,flags,wall_ms,version,n_sub,design";

/// 16 hex digits of FNV-1a 64 over `previous` + "," + `row` (not a cryptographic hash: it finds
/// edits and mixed files, it does not resist a forger).
std::string ledger_check(std::string_view previous, std::string_view row);

/// The complete rows of a ledger, by (design text, seed), in file order.
using LedgerRuns = std::map<std::pair<std::string, uint64_t>, std::vector<RunOutcome>>;

struct LedgerContent {
  LedgerRuns runs;
  size_t complete_bytes = 0;  ///< the header and the complete rows; a torn last line lies beyond
  long rows = 0;              ///< complete rows
  std::string last_check;     ///< the last row's check; the chain's start when there is no row
};

/// Reads a ledger's text; errors name `path` and the line. A torn last line is left out. With a
/// `chain_start` every row's check is verified against it and the rows before; without, the
/// checks are read but not verified (a reader that wants only the seeds).
Expected<LedgerContent> parse_ledger(std::string_view content, const std::string& path,
                                     std::optional<std::string> chain_start);

/// Fault injection for the kill -9 tests: with this environment variable set to N, the process
/// sends itself SIGKILL right after the ledger's row N is written, a kill at a known moment
/// instead of a sleep and a race (tests/headless/design_cli_test.cpp, study_cli_test.cpp).
inline constexpr const char* kKillAtRowVariable = "AUTOMODE_TEST_KILL_AT_LEDGER_ROW";

class LedgerEvaluator : public RunEvaluator {
 public:
  /// Opens (or creates) the ledger at `path`; existing complete rows become the replay cache. A
  /// torn last line (a kill during a write) is dropped; any other malformed row is an error.
  /// `design_id` names the design in every row; `n_sub` is the engine's physics steps per tick.
  /// `chain_start` starts the rows' check chain (DesignJob: a hash of its settings).
  static Expected<std::unique_ptr<LedgerEvaluator>> open(const std::string& path, RunEvaluator& inner,
                                                         const std::string& design_id, const std::string& method,
                                                         const std::string& version, const std::string& chain_start,
                                                         int n_sub = 1);
  using Replay = LedgerRuns;
  ~LedgerEvaluator() override;

  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override;
  long runs() const { return runs_; }              ///< runs requested so far (budget counter)
  long replayed() const { return replayed_; }      ///< of which answered from the ledger
  long simulated() const { return runs_ - replayed_; }
  double simulated_ms() const { return simulated_ms_; }
  long rows() const { return rows_; }                         ///< rows in the ledger file
  const std::string& last_check() const { return check_; }  ///< the last row's check

 private:
  LedgerEvaluator(std::FILE* file, RunEvaluator& inner, std::string design_id, std::string method, std::string version,
                  int n_sub, LedgerContent content);
  void append(const RunRequest& r, const RunOutcome& o);
  void sync_if_due();
  void note_write_error(const std::string& what);  ///< keeps the first; run() throws it


  std::FILE* file_;
  RunEvaluator& inner_;
  std::string design_id_, method_, version_;
  int n_sub_ = 1;
  Replay replay_;  ///< rows of the interrupted session not yet consumed, per (design, seed)
  long runs_ = 0, replayed_ = 0, rows_ = 0;
  std::string check_;  ///< the chain's last value
  long kill_at_row_ = 0;  ///< kKillAtRowVariable: the process kills itself after writing this row
  double simulated_ms_ = 0;
  std::chrono::steady_clock::time_point last_sync_;
  std::string path_;
  std::string write_error_;  ///< the first row that could not be written, for LedgerWriteError
};

}  // namespace automode
