#pragma once
/// Spearman's rank correlation, as R's cor(x, y, method = "spearman"): Pearson's correlation of
/// the two samples' ranks, ties given their average rank (so not the 1 − 6Σd²/(n(n²−1)) shortcut,
/// which is exact only without ties).
#include <span>

namespace automode {

/// ρ of paired samples of equal size; NaN with fewer than 2 pairs, when either sample is
/// constant (R: NA with a warning) or holds a NaN.
double spearman(std::span<const double> x, std::span<const double> y);

}  // namespace automode
