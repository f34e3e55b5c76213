#pragma once
/// Two-sided Mann–Whitney U (Wilcoxon rank-sum) test of two independent samples, as R's
/// wilcox.test(x, y, exact = FALSE, correct = TRUE): normal approximation with the ties correction
/// of the variance and a continuity correction of 0.5.
#include <span>

namespace automode {

struct MannWhitneyResult {
  double statistic = 0;  ///< R's W = U of x: rank sum of x in the pooled sample − nx(nx + 1)/2
  double z = 0;          ///< (W − nx·ny/2 − sign·0.5) / σ; 0 when σ = 0
  double p_value = 1;    ///< two-sided; 1 when every value of both samples is equal (R gives NaN)
};

/// The test of x against y; both samples must be non-empty and hold no NaN.
MannWhitneyResult mann_whitney(std::span<const double> x, std::span<const double> y);

}  // namespace automode
