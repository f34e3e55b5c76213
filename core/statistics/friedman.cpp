#include "core/statistics/friedman.h"

#include "core/statistics/distributions.h"
#include "core/statistics/ranks.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>

namespace automode {

FriedmanAccumulator::FriedmanAccumulator(size_t k) : rank_sums_(k, 0.0) {}

void FriedmanAccumulator::add_row(std::span<const double> costs) {
  const size_t k = rank_sums_.size();
  assert(costs.size() == k);
  ++rows_;
  if (k == 0) return;
  const std::vector<double> ranks = rank_row(costs);
  for (size_t j = 0; j < k; ++j) {
    rank_sums_[j] += ranks[j];
    sum_sq_ranks_ += ranks[j] * ranks[j];
  }
  tie_sum_ += tie_group_sum(costs);
}

FriedmanResult FriedmanAccumulator::result() const {
  FriedmanResult result;
  if (rows_ == 0) return result;
  const size_t k = rank_sums_.size();
  result.rank_sums = rank_sums_;
  result.sum_sq_ranks = sum_sq_ranks_;
  result.statistic = std::numeric_limits<double>::quiet_NaN();
  if (k == 0) return result;
  for (size_t j = 1; j < k; ++j)
    if (result.rank_sums[j] < result.rank_sums[static_cast<size_t>(result.best)]) result.best = static_cast<int>(j);
  if (k < 2) return result;

  const double n = static_cast<double>(rows_);
  const double kd = static_cast<double>(k);
  double spread = 0;
  for (double r : result.rank_sums) {
    const double d = r - n * (kd + 1) / 2;
    spread += d * d;
  }
  // every term is an integer or a half-integer, so an all-tied design gives exactly 0 here
  const double denominator = n * kd * (kd + 1) - tie_sum_ / (kd - 1);
  if (!(denominator > 0)) return result;  // 0/0: p undefined, nothing may be eliminated
  result.statistic = 12 * spread / denominator;
  result.p_value = chi_squared_survival(result.statistic, kd - 1);
  result.defined = !std::isnan(result.p_value);
  if (!result.defined) result.p_value = 1;
  return result;
}

FriedmanResult friedman_test(const std::vector<std::vector<double>>& rows) {
  if (rows.empty()) return {};
  FriedmanAccumulator accumulator(rows.front().size());
  for (const std::vector<double>& row : rows) accumulator.add_row(row);
  return accumulator.result();
}

ConoverResult conover_keep(const FriedmanResult& f, int n_rows, double alpha) {
  ConoverResult result;
  const size_t k = f.rank_sums.size();
  result.keep.assign(k, true);
  // with one row the t quantile has 0 degrees of freedom; irace never tests that early
  if (n_rows < 2 || k < 2) {
    result.critical_difference = std::numeric_limits<double>::infinity();
    return result;
  }
  const double n = n_rows;
  const double df = (n - 1) * static_cast<double>(k - 1);
  double sum_sq_rank_sums = 0;
  for (double r : f.rank_sums) sum_sq_rank_sums += r * r;
  // rounding must not turn a zero spread into a NaN square root
  const double spread = std::max(0.0, n * f.sum_sq_ranks - sum_sq_rank_sums);
  result.critical_difference = student_t_quantile(1 - alpha / 2, df) * std::sqrt(2 * spread / df);
  const double best = f.rank_sums[static_cast<size_t>(f.best)];
  for (size_t j = 0; j < k; ++j) result.keep[j] = (f.rank_sums[j] - best) <= result.critical_difference;
  result.keep[static_cast<size_t>(f.best)] = true;
  return result;
}

std::vector<bool> friedman_survivors(const std::vector<std::vector<double>>& rows, double alpha) {
  const FriedmanResult f = friedman_test(rows);
  if (!f.defined || !(f.p_value < alpha)) return std::vector<bool>(f.rank_sums.size(), true);
  return conover_keep(f, static_cast<int>(rows.size()), alpha).keep;
}

}  // namespace automode
