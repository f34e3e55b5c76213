#pragma once
/// Runs a study into its output directory DIR (docs/protocols.md):
///  design phase — a DesignJob per automatic (method, task) in DIR/designs/<method>-<task>/,
///    resumed if unfinished, skipped if finished; human and reused designs come from the
///    snapshot; all of them written to DIR/designs.csv; check 6 against every design's ledger;
///  assessment phase — the runs of DIR/schedule.csv in order, simulation or pseudo-reality,
///    each appended to DIR/runs.csv (fsync'ed) as soon as it and every run before it finished,
///    so the record is the same whatever the number of threads and after any kill and resume.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "experiments/design/design_job.h"
#include "core/util/expected.h"
#include "experiments/study/study_loader.h"

namespace automode {

struct StudyProgress {
  std::string phase;  ///< "design" or "assessment"
  int done = 0;       ///< designs finished, or runs recorded (including those of earlier sessions)
  int total = 0;      ///< automatic designs, or runs to simulate
  std::string what;   ///< "Chocolate on sca", or "Vanilla on lcn (pseudo-reality), run 3"
  const DesignProgress* design = nullptr;  ///< the live figures of the design in progress
};

struct StudyRunOptions {
  int jobs = 1;
  /// stop after recording this many new assessment runs (< 0: run them all); a later run or
  /// resume continues from there
  long max_runs = -1;
  /// called from the running thread(s), one call at a time
  std::function<void(const StudyProgress&)> progress;
  /// when set (by another thread), stop after the runs in flight: a design in progress stays
  /// resumable, runs.csv keeps its prefix; the summary says cancelled
  const std::atomic<bool>* cancel = nullptr;
};

struct StudyRunSummary {
  int designs_total = 0;
  int designs_made = 0;      ///< designed (or finished) in this session
  int runs_total = 0;        ///< runs the study simulates (tracking-log runs excluded)
  int runs_before = 0;       ///< already in runs.csv when this session started
  int runs_recorded = 0;     ///< recorded in this session
  bool cancelled = false;    ///< options.cancel stopped the session before its end
  bool complete() const { return !cancelled && runs_before + runs_recorded == runs_total; }
};

/// Starts the study in `dir` (created; it must not exist or be empty) or continues it if `dir`
/// already holds this same study. A directory holding another study, or anything else, is
/// refused and left untouched.
Expected<StudyRunSummary> run_study(const LoadedStudy& study, const std::string& dir, const StudyRunOptions& options);

/// Continues the study in `dir` from DIR/study.json.
Expected<StudyRunSummary> resume_study(const std::string& dir, const StudyRunOptions& options);

}  // namespace automode
