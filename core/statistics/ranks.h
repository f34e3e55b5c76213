#pragma once
/// Within-row ranks for the Friedman test (design-methods.md §2.1).
#include <span>
#include <vector>

namespace automode {

/// Ranks of `costs`, 1 = lowest, equal costs get the average of the ranks they span (R: rank(x)).
std::vector<double> rank_row(std::span<const double> costs);

/// Σ (g³ − g) over the groups of equal values in `costs`, g the size of each group (0 without ties).
double tie_group_sum(std::span<const double> costs);

}  // namespace automode
