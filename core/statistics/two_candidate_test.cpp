#include "core/statistics/two_candidate_test.h"

#include "core/statistics/wilcoxon.h"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <vector>

namespace automode {
namespace {

// the rule once the dominance flags and the Wilcoxon p of `differences` are known
PairVerdict decide(bool first_never_worse, bool second_never_worse, double p, std::span<const double> differences,
                   double alpha, double* p_value) {
  if (p_value) *p_value = std::nan("");
  // the obvious answer needs no test; when every row ties the second one goes
  if (first_never_worse) return PairVerdict::DropSecond;
  if (second_never_worse) return PairVerdict::DropFirst;
  if (p_value) *p_value = p;
  if (!(p < alpha)) return PairVerdict::KeepBoth;
  // costs are minimised: a positive pseudo-median of first − second means the first is worse
  return hodges_lehmann(differences) > 0 ? PairVerdict::DropFirst : PairVerdict::DropSecond;
}

}  // namespace

PairVerdict two_candidate_test(std::span<const double> first, std::span<const double> second, double alpha,
                               double* p_value) {
  assert(first.size() == second.size());
  std::vector<double> differences(first.size());
  bool first_never_worse = true, second_never_worse = true;
  for (size_t i = 0; i < first.size(); ++i) {
    differences[i] = first[i] - second[i];
    first_never_worse = first_never_worse && first[i] <= second[i];
    second_never_worse = second_never_worse && second[i] <= first[i];
  }
  const double p = first_never_worse || second_never_worse ? std::nan("") : wilcoxon_signed_rank_p(differences);
  return decide(first_never_worse, second_never_worse, p, differences, alpha, p_value);
}

void TwoCandidateTracker::add(double first, double second) {
  differences_.push_back(first - second);
  ranks_.add(differences_.back());
  first_never_worse_ = first_never_worse_ && first <= second;
  second_never_worse_ = second_never_worse_ && second <= first;
}

PairVerdict TwoCandidateTracker::verdict(double alpha, double* p_value) const {
  const double p = first_never_worse_ || second_never_worse_ ? std::nan("") : ranks_.result().p_value;
  return decide(first_never_worse_, second_never_worse_, p, differences_, alpha, p_value);
}

}  // namespace automode
