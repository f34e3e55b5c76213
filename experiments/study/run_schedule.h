#pragma once
/// The study's seeds and its assessment order (protocol-and-analysis.md §3), all from the study
/// seed: the master seed of each design, the assessment seeds s_r of each task (shared by every
/// method and environment, so run r pairs the methods), and the run order: per task and
/// environment, `runs` rounds each holding every method once in a fresh random order ("rounds"),
/// or one permutation of all runs ("shuffled").
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiments/study/study.h"
#include "experiments/study/study_checks.h"
#include "core/util/expected.h"

namespace automode {

/// One assessment run of the schedule.
struct ScheduledRun {
  int order = 0;      ///< 1-based position in the schedule; the key of runs.csv
  std::string task;   ///< task key
  std::string environment;
  int round = 0;      ///< 1-based round ("rounds"); 0 for "shuffled"
  std::string method; ///< method name
  int run_index = 0;  ///< 1-based r: the seed s_r
  uint64_t seed = 0;
};

/// The master seed of the design of `method` on `task`, in [1, 2³¹ − 1] (as `automode design --seed`).
uint64_t study_design_seed(const Study& study, const std::string& method, const std::string& task);

/// The assessment seeds s_1..s_runs of every task, in [1, 2³¹ − 1] (as `automode evaluate --seed`),
/// distinct across the study and drawn past every instance seed a design of the study itself can
/// use (the first `budget` seeds of each design's instance list), so check 6 holds by construction
/// for the study's own designs.
std::map<std::string, std::vector<uint64_t>> study_assessment_seeds(const Study& study);

/// The whole schedule, task by task (study order), environment by environment; orders 1..N.
std::vector<ScheduledRun> build_schedule(const Study& study);

/// The instance seeds a design used: the seed column of its evaluations.csv (header checked; a
/// torn last line ignored).
Expected<std::set<uint64_t>> read_ledger_seeds(const std::string& evaluations_csv);

/// A design's seeds for check 6.
struct DesignSeeds {
  std::string label;  ///< e.g. "Chocolate on sca"
  std::string path;   ///< its evaluations.csv
  std::set<uint64_t> seeds;
};

/// Check 6: every assessment seed differs from every seed of every design; errors name the seed,
/// the task and run, and the design's ledger.
std::vector<StudyIssue> check_seed_disjointness(const std::vector<ScheduledRun>& schedule,
                                                const std::vector<DesignSeeds>& designs);

}  // namespace automode
