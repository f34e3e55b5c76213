#pragma once
/// The race test when exactly two candidates are alive (design-methods.md §2.4, irace's aux_friedman).
#include <span>

namespace automode {

/// What the two-candidate test decides.
enum class PairVerdict { KeepBoth, DropFirst, DropSecond };

/// Dominance shortcut, else paired Wilcoxon on first − second and, if p < α, drop the one the Hodges–Lehmann sign says is worse; `p_value` (optional) gets the Wilcoxon p, or NaN when dominance decided.
PairVerdict two_candidate_test(std::span<const double> first, std::span<const double> second, double alpha = 0.05,
                               double* p_value = nullptr);

}  // namespace automode
