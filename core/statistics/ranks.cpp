#include "core/statistics/ranks.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <numeric>

namespace automode {
namespace {

// positions of `values` in ascending order; equal values keep their input order
std::vector<size_t> ascending_order(std::span<const double> values) {
  std::vector<size_t> order(values.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  return order;
}

}  // namespace

std::vector<double> rank_row(std::span<const double> costs) {
  assert(std::none_of(costs.begin(), costs.end(), [](double c) { return std::isnan(c); }));
  const std::vector<size_t> order = ascending_order(costs);
  std::vector<double> ranks(costs.size());
  // each run [a, b) of equal values shares the mean of the ranks a+1 … b
  for (size_t a = 0; a < order.size();) {
    size_t b = a + 1;
    while (b < order.size() && costs[order[b]] == costs[order[a]]) ++b;
    const double mean_rank = 0.5 * static_cast<double>(a + 1 + b);
    for (size_t i = a; i < b; ++i) ranks[order[i]] = mean_rank;
    a = b;
  }
  return ranks;
}

double tie_group_sum(std::span<const double> costs) {
  const std::vector<size_t> order = ascending_order(costs);
  double sum = 0;
  for (size_t a = 0; a < order.size();) {
    size_t b = a + 1;
    while (b < order.size() && costs[order[b]] == costs[order[a]]) ++b;
    const double g = static_cast<double>(b - a);
    sum += g * g * g - g;
    a = b;
  }
  return sum;
}

}  // namespace automode
