#pragma once
/// `automode bench --scores`: per-run scores of a suite of FSMs × tasks (task,fsm_id,seed,score),
/// and `--compare BEFORE.csv AFTER.csv`: whether an engine change moved the score distributions
/// (issue 12: medians within 2 %, no Mann–Whitney p < 0.01). docs/performance.md has the rules.
#include <string>
#include <vector>

namespace automode::cli {

/// Exit code of a comparison that found a moved distribution.
inline constexpr int kExitCheckFailed = 1;

/// Default --runs of --scores.
inline constexpr int kScoresDefaultRuns = 100;

struct ScoresOptions {
  std::string fsm_list;            ///< an id,source,fsm CSV; empty: resources/bench/scores-suite.csv
  std::vector<std::string> tasks;
  int runs = kScoresDefaultRuns;   ///< seeds 1..runs
  int jobs = 1;
  std::string out;                 ///< CSV path, written atomically (with OUT.json beside it); empty: stdout
};

int run_scores(const ScoresOptions& options);

struct CompareOptions {
  std::string before, after;
  double median_tolerance = 0.02;  ///< relative to |median before|; × the task's spread when that median is 0
  double alpha = 0.01;             ///< a Mann–Whitney p below it fails
  bool json = false;
};

/// Prints one row per (task, fsm_id); kExitCheckFailed when any fails or is missing from AFTER.
int compare_scores(const CompareOptions& options);

}  // namespace automode::cli
