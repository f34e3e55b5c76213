#pragma once
/// F-Race as irace runs it (design-methods.md §3): candidates raced on the design's instances with
/// common random numbers; Friedman + Conover against the best (k ≥ 3), the two-candidate rule
/// (k = 2); first test after 5 instances; non-elitist stop rules. The tests' sums are extended row
/// by row (O(log t) per step for two candidates), equal to the bit to recomputing them.
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/design/instance_list.h"
#include "core/design/run_request.h"

namespace automode {

struct RaceCandidate {
  int64_t id = 0;
  std::string design;  ///< canonical FSM string (or weights), the runs' design
  /// costs already known by instance index (an elite's earlier runs, elitist racing only)
  std::map<int, double> known;
};

struct RaceSettings {
  int min_survival = 1;
  int first_test = 5;
  int each_test = 1;
  double alpha = 0.05;
  long budget = 0;  ///< B_race: runs this race may start
  int iteration = 1;
  // elitist racing (design-methods.md §7.1)
  bool elitist = false;
  int elitist_limit = 2;        ///< stop after this many consecutive tests without elimination
  std::vector<int> schedule;    ///< instance indices to race on first (new ones, then old ones shuffled)
  int old_instances = 0;        ///< how many of the schedule are previously seen instances
};

/// One step of the race, for the log.
struct RaceStep {
  int iteration = 0;
  int task = 0;          ///< race task t (1-based)
  int instance = 0;      ///< index in the design's instance list
  uint64_t seed = 0;
  int alive_before = 0;
  bool tested = false;
  std::string test;      ///< "friedman", "wilcoxon", "dominance" or ""
  double statistic = std::numeric_limits<double>::quiet_NaN();
  double p_value = std::numeric_limits<double>::quiet_NaN();
  std::vector<int64_t> eliminated;
  int64_t best = 0;      ///< lowest rank sum among the alive after this step
  double best_mean_cost = 0;
  long runs_used = 0;    ///< by this race so far
};

struct RaceResult {
  std::vector<int64_t> ranking;       ///< the alive candidates, best first (rank sum over all rows)
  std::map<int64_t, std::map<int, double>> costs;  ///< every candidate's costs by instance index
  std::vector<double> mean_costs;     ///< of each ranked candidate over the race's rows
  std::vector<int64_t> elites;        ///< first min(alive, min_survival), duplicates removed
  long runs_used = 0;
  int tasks = 0;
  std::string stop_reason;
};

/// Runs one race. `on_step` receives every step (after its batch and test).
RaceResult run_race(const std::vector<RaceCandidate>& candidates, const RaceSettings& settings,
                    InstanceList& instances, RunEvaluator& evaluator,
                    const std::function<void(const RaceStep&)>& on_step = {});

/// w_r = (E − r + 1) / (E(E+1)/2) for ranks r = 1..E.
std::vector<double> elite_weights(int elite_count);

}  // namespace automode
