#pragma once
/// How closely this simulator reproduces another one (or robots) on the same (task, FSM) pairs
/// (issue 13, `automode fidelity`): per pair both medians, the relative difference and a
/// Mann–Whitney p; per task the Spearman correlation of the medians and the shares of pairs
/// above, below and within a tolerance. The two sides' random streams differ, so only the
/// distributions are compared, never seed by seed.
#include <string>
#include <vector>

namespace automode {

/// One (task, FSM) pair: the reference's scores and the scores here, on as many seeds.
struct FidelityPairInput {
  std::string task;  ///< the task as the reference names it
  std::string id;    ///< the FSM's label
  std::string fsm;   ///< the canonical FSM string
  std::vector<double> reference, here;
};

struct FidelityPair {
  std::string task, id, fsm;
  int seeds = 0;                    ///< runs on each side
  double here_median = 0, reference_median = 0;
  double relative_difference = 0;   ///< (here − ref)/|ref| of the medians; NaN when ref's median is 0
  double p_value = 1;               ///< two-sided Mann–Whitney (R's wilcox.test, normal approximation)
  bool within = false;              ///< |relative difference| ≤ tolerance; with ref's median 0: here's is 0 too
};

struct FidelityTask {
  std::string task;
  int pairs = 0;
  double spearman = 0;  ///< of the two medians over the task's pairs; NaN below 2 pairs or a constant side
  double share_higher = 0, share_lower = 0, share_within = 0;  ///< here > ref, here < ref, within tolerance
};

struct FidelityAnalysis {
  double tolerance = 0.15;
  std::vector<FidelityPair> pairs;  ///< in the input's order
  std::vector<FidelityTask> tasks;  ///< in order of first appearance
};

/// The statistics of `inputs` (each with a non-empty reference and here of any sizes).
FidelityAnalysis analyze_fidelity(const std::vector<FidelityPairInput>& inputs, double tolerance);

}  // namespace automode
