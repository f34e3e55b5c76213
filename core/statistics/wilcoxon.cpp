#include "core/statistics/wilcoxon.h"

#include "core/statistics/distributions.h"
#include "core/statistics/ranks.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace automode {
namespace {

std::vector<double> non_zero(std::span<const double> differences) {
  std::vector<double> kept;
  kept.reserve(differences.size());
  for (double d : differences)
    if (d != 0) kept.push_back(d);
  return kept;
}

// the k-th smallest (0-based) of the sums x_i + x_j, i ≤ j, of ascending x, without forming all
// n(n+1)/2 of them (Johnson & Mizoguchi): row i holds x_i + x_j for j ≥ i, ascending in j, and
// each round keeps only the columns [lo_i, hi_i) that can still hold the answer.
double kth_walsh_sum(const std::vector<double>& x, int64_t k) {
  const int64_t n = static_cast<int64_t>(x.size());
  std::vector<int64_t> lo(static_cast<size_t>(n)), hi(static_cast<size_t>(n), n);
  for (int64_t i = 0; i < n; ++i) lo[static_cast<size_t>(i)] = i;
  std::vector<int64_t> below(static_cast<size_t>(n)), up_to(static_cast<size_t>(n));
  std::vector<std::pair<double, int64_t>> medians;
  for (;;) {
    int64_t active = 0;
    for (int64_t i = 0; i < n; ++i) active += hi[static_cast<size_t>(i)] - lo[static_cast<size_t>(i)];
    // few candidates left: list them; k counts from the start of the whole set
    if (active <= std::max<int64_t>(n, 256)) {
      int64_t eliminated_low = 0;
      std::vector<double> left;
      left.reserve(static_cast<size_t>(active));
      for (int64_t i = 0; i < n; ++i) {
        eliminated_low += lo[static_cast<size_t>(i)] - i;
        for (int64_t j = lo[static_cast<size_t>(i)]; j < hi[static_cast<size_t>(i)]; ++j)
          left.push_back(x[static_cast<size_t>(i)] + x[static_cast<size_t>(j)]);
      }
      const int64_t r = k - eliminated_low;
      assert(r >= 0 && r < static_cast<int64_t>(left.size()));
      std::nth_element(left.begin(), left.begin() + r, left.end());
      return left[static_cast<size_t>(r)];
    }
    // pivot: the weighted median of the rows' middle elements, so each round drops ≥ 1/4 of them
    medians.clear();
    for (int64_t i = 0; i < n; ++i) {
      const int64_t w = hi[static_cast<size_t>(i)] - lo[static_cast<size_t>(i)];
      if (w > 0) medians.emplace_back(x[static_cast<size_t>(i)] + x[static_cast<size_t>((lo[static_cast<size_t>(i)] + hi[static_cast<size_t>(i)] - 1) / 2)], w);
    }
    std::sort(medians.begin(), medians.end());
    double pivot = medians.back().first;
    for (int64_t acc = 0; const auto& [value, w] : medians) {
      acc += w;
      if (2 * acc >= active) {
        pivot = value;
        break;
      }
    }
    // per row, how many sums are < pivot and ≤ pivot; the boundaries move left as x_i grows
    int64_t total_below = 0, total_up_to = 0;
    int64_t p_lt = n, p_le = n;
    for (int64_t i = 0; i < n; ++i) {
      while (p_lt > 0 && x[static_cast<size_t>(i)] + x[static_cast<size_t>(p_lt - 1)] >= pivot) --p_lt;
      while (p_le > 0 && x[static_cast<size_t>(i)] + x[static_cast<size_t>(p_le - 1)] > pivot) --p_le;
      below[static_cast<size_t>(i)] = std::max(p_lt, i) - i;
      up_to[static_cast<size_t>(i)] = std::max(p_le, i) - i;
      total_below += below[static_cast<size_t>(i)];
      total_up_to += up_to[static_cast<size_t>(i)];
    }
    if (k >= total_below && k < total_up_to) return pivot;
    for (int64_t i = 0; i < n; ++i) {
      const size_t s = static_cast<size_t>(i);
      if (k < total_below) hi[s] = std::min(hi[s], i + below[s]);
      else lo[s] = std::max(lo[s], i + up_to[s]);
      hi[s] = std::max(hi[s], lo[s]);
    }
  }
}

}  // namespace

double signed_rank_cdf(double v, int n) {
  if (n < 0 || n > 1000 || std::isnan(v)) return std::nan("");
  const int64_t max_sum = static_cast<int64_t>(n) * (n + 1) / 2;
  // R floors the quantile with a small tolerance
  const double q = std::floor(v + 1e-7);
  if (q < 0) return 0.0;
  if (q >= static_cast<double>(max_sum)) return 1.0;
  // counts[s] = number of subsets of {1..n} whose sum is s; doubles, as R's csignrank, since
  // 2^n overflows any integer for large n (exact in the < 50 range the test uses)
  std::vector<double> counts(static_cast<size_t>(max_sum) + 1, 0.0);
  counts[0] = 1;
  for (int r = 1; r <= n; ++r)
    for (int64_t s = static_cast<int64_t>(r) * (r + 1) / 2; s >= r; --s) counts[static_cast<size_t>(s)] += counts[static_cast<size_t>(s - r)];
  double lower = 0;
  const int64_t upper_q = static_cast<int64_t>(q);
  for (int64_t s = 0; s <= upper_q; ++s) lower += counts[static_cast<size_t>(s)];
  return std::ldexp(lower, -n);
}

WilcoxonResult wilcoxon_from_summary(double statistic, int n, bool zeros, double tie_sum) {
  WilcoxonResult result;
  result.n = n;
  if (n == 0) return result;  // R gives NaN; nothing to test, so nothing is significant
  result.statistic = statistic;
  const double nd = n;
  const double mean = nd * (nd + 1) / 4;
  result.exact = n < 50 && !zeros && tie_sum == 0;
  if (result.exact) {
    // R: the tail on the statistic's side, doubled; by symmetry P(V ≥ v) = P(V ≤ n(n+1)/2 − v),
    // summed directly so that a small upper tail keeps its precision
    const double p = statistic > mean ? signed_rank_cdf(nd * (nd + 1) / 2 - statistic, n) : signed_rank_cdf(statistic, n);
    result.p_value = std::min(1.0, 2 * p);
    return result;
  }
  const double sigma = std::sqrt(nd * (nd + 1) * (2 * nd + 1) / 24 - tie_sum / 48);
  double z = statistic - mean;
  const double correction = z > 0 ? 0.5 : (z < 0 ? -0.5 : 0.0);
  z = (z - correction) / sigma;
  result.p_value = std::min(1.0, 2 * std::min(normal_cdf(z), normal_survival(z)));
  return result;
}

WilcoxonResult wilcoxon_signed_rank(std::span<const double> differences) {
  const std::vector<double> x = non_zero(differences);
  if (x.empty()) return wilcoxon_from_summary(0, 0, true, 0);
  std::vector<double> magnitude(x.size());
  for (size_t i = 0; i < x.size(); ++i) magnitude[i] = std::fabs(x[i]);
  const std::vector<double> ranks = rank_row(magnitude);
  double statistic = 0;
  for (size_t i = 0; i < x.size(); ++i)
    if (x[i] > 0) statistic += ranks[i];
  return wilcoxon_from_summary(statistic, static_cast<int>(x.size()), x.size() != differences.size(),
                               tie_group_sum(magnitude));
}

double wilcoxon_signed_rank_p(std::span<const double> differences) { return wilcoxon_signed_rank(differences).p_value; }

double hodges_lehmann(std::span<const double> differences) {
  std::vector<double> x = non_zero(differences);
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const int64_t n = static_cast<int64_t>(x.size());
  const int64_t count = n * (n + 1) / 2;
  // R: median(sort(outer(x, x, "+")[upper triangle]) / 2)
  const double upper = kth_walsh_sum(x, count / 2) / 2;
  if (count % 2 == 1) return upper;
  const double lower = kth_walsh_sum(x, count / 2 - 1) / 2;
  return (lower + upper) / 2;
}

}  // namespace automode
