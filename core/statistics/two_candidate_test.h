#pragma once
/// The race test when exactly two candidates are alive (design-methods.md §2.4, irace's aux_friedman).
#include <cstddef>
#include <span>
#include <vector>

#include "core/statistics/signed_rank_tracker.h"

namespace automode {

/// What the two-candidate test decides.
enum class PairVerdict { KeepBoth, DropFirst, DropSecond };

/// Dominance shortcut, else paired Wilcoxon on first − second and, if p < α, drop the one the Hodges–Lehmann sign says is worse; `p_value` (optional) gets the Wilcoxon p, or NaN when dominance decided.
PairVerdict two_candidate_test(std::span<const double> first, std::span<const double> second, double alpha = 0.05,
                               double* p_value = nullptr);

/// two_candidate_test over rows added one at a time: the dominance flags and the signed ranks are
/// updated per row (O(log n)); only a significant test computes the Hodges–Lehmann sign, from all
/// rows. verdict() equals two_candidate_test of the same rows, p-value bit for bit.
class TwoCandidateTracker {
 public:
  void add(double first, double second);
  size_t rows() const { return differences_.size(); }
  PairVerdict verdict(double alpha = 0.05, double* p_value = nullptr) const;

 private:
  std::vector<double> differences_;  ///< first − second, per row
  bool first_never_worse_ = true, second_never_worse_ = true;
  SignedRankTracker ranks_;
};

}  // namespace automode
