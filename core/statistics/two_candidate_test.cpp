#include "core/statistics/two_candidate_test.h"

#include "core/statistics/wilcoxon.h"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <vector>

namespace automode {

PairVerdict two_candidate_test(std::span<const double> first, std::span<const double> second, double alpha,
                               double* p_value) {
  assert(first.size() == second.size());
  if (p_value) *p_value = std::nan("");
  std::vector<double> differences(first.size());
  bool first_never_worse = true, second_never_worse = true;
  for (size_t i = 0; i < first.size(); ++i) {
    differences[i] = first[i] - second[i];
    first_never_worse = first_never_worse && first[i] <= second[i];
    second_never_worse = second_never_worse && second[i] <= first[i];
  }
  // the obvious answer needs no test; when every row ties the second one goes
  if (first_never_worse) return PairVerdict::DropSecond;
  if (second_never_worse) return PairVerdict::DropFirst;

  const double p = wilcoxon_signed_rank_p(differences);
  if (p_value) *p_value = p;
  if (!(p < alpha)) return PairVerdict::KeepBoth;
  // costs are minimised: a positive pseudo-median of first − second means the first is worse
  return hodges_lehmann(differences) > 0 ? PairVerdict::DropFirst : PairVerdict::DropSecond;
}

}  // namespace automode
