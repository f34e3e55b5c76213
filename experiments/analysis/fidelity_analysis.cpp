#include "experiments/analysis/fidelity_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/statistics/box_stats.h"
#include "core/statistics/mann_whitney.h"
#include "core/statistics/spearman.h"

namespace automode {

namespace {

FidelityPair pair_statistics(const FidelityPairInput& in, double tolerance) {
  FidelityPair p;
  p.task = in.task;
  p.id = in.id;
  p.fsm = in.fsm;
  p.seeds = static_cast<int>(std::min(in.here.size(), in.reference.size()));
  p.here_median = fivenum(in.here)[2];
  p.reference_median = fivenum(in.reference)[2];
  if (p.reference_median != 0) {
    p.relative_difference = (p.here_median - p.reference_median) / std::fabs(p.reference_median);
    p.within = std::fabs(p.relative_difference) <= tolerance;
  } else {
    p.relative_difference = std::numeric_limits<double>::quiet_NaN();
    p.within = p.here_median == 0;
  }
  p.p_value = in.here.empty() || in.reference.empty() ? 1.0 : mann_whitney(in.here, in.reference).p_value;
  return p;
}

}  // namespace

FidelityAnalysis analyze_fidelity(const std::vector<FidelityPairInput>& inputs, double tolerance) {
  FidelityAnalysis a;
  a.tolerance = tolerance;
  for (const FidelityPairInput& in : inputs) a.pairs.push_back(pair_statistics(in, tolerance));
  std::vector<std::string> order;
  for (const FidelityPair& p : a.pairs)
    if (std::find(order.begin(), order.end(), p.task) == order.end()) order.push_back(p.task);
  for (const std::string& task : order) {
    FidelityTask t;
    t.task = task;
    std::vector<double> here, ref;
    int higher = 0, lower = 0, within = 0;
    for (const FidelityPair& p : a.pairs) {
      if (p.task != task) continue;
      here.push_back(p.here_median);
      ref.push_back(p.reference_median);
      higher += p.here_median > p.reference_median;
      lower += p.here_median < p.reference_median;
      within += p.within;
    }
    t.pairs = static_cast<int>(here.size());
    t.spearman = spearman(here, ref);
    t.share_higher = static_cast<double>(higher) / t.pairs;
    t.share_lower = static_cast<double>(lower) / t.pairs;
    t.share_within = static_cast<double>(within) / t.pairs;
    a.tasks.push_back(std::move(t));
  }
  return a;
}

}  // namespace automode
