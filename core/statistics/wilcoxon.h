#pragma once
/// Paired two-sided Wilcoxon signed-rank test with R's defaults and the Hodges–Lehmann estimate
/// (design-methods.md §2.4).
#include <span>

namespace automode {

/// What wilcox.test(x, y, paired = TRUE) reports for the differences x − y.
struct WilcoxonResult {
  double statistic = 0;  ///< V = sum of the ranks of |δ| over the positive δ
  double p_value = 1;    ///< two-sided; 1 when every difference is zero
  int n = 0;             ///< number of non-zero differences
  bool exact = false;    ///< exact null distribution (n < 50, no zeros, no ties) or normal approximation
};

/// Two-sided signed-rank test of `differences`: zeros dropped; exact below 50 when no zeros and no ties, else normal with tie and continuity corrections.
WilcoxonResult wilcoxon_signed_rank(std::span<const double> differences);

/// The test from its summary: V, the number n of non-zero differences, whether any difference was
/// zero, and Σ (g³ − g) over the groups of equal |δ|; wilcoxon_signed_rank and SignedRankTracker
/// both end here, so equal summaries give equal p-values to the last bit.
WilcoxonResult wilcoxon_from_summary(double statistic, int n, bool zeros, double tie_sum);

/// The two-sided p-value of wilcoxon_signed_rank(differences).
double wilcoxon_signed_rank_p(std::span<const double> differences);

/// P(V ≤ v) under the null for n untied non-zero differences (R: psignrank(v, n)); n ≤ 1000.
double signed_rank_cdf(double v, int n);

/// Median of the Walsh averages (δ_a + δ_b)/2, a ≤ b, of the non-zero differences; 0 when there are none.
double hodges_lehmann(std::span<const double> differences);

}  // namespace automode
