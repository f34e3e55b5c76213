#include "core/statistics/spearman.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/statistics/ranks.h"

namespace automode {

double spearman(std::span<const double> x, std::span<const double> y) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto has_nan = [](std::span<const double> v) { return std::any_of(v.begin(), v.end(), [](double a) { return std::isnan(a); }); };
  if (x.size() != y.size() || x.size() < 2 || has_nan(x) || has_nan(y)) return kNaN;
  const std::vector<double> rx = rank_row(x), ry = rank_row(y);
  const double mean = 0.5 * static_cast<double>(x.size() + 1);  // the mean of ranks 1 … n, ties or not
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (sxx == 0 || syy == 0) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

}  // namespace automode
