#include "core/statistics/box_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace automode {

namespace {

std::vector<double> without_nan(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  return v;
}

}  // namespace

std::vector<double> fivenum(std::vector<double> values) {
  std::vector<double> x = without_nan(std::move(values));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.empty()) return {nan, nan, nan, nan, nan};
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  const double n4 = std::floor((n + 3) / 2) / 2;
  const double d[5] = {1, n4, (n + 1) / 2, n + 1 - n4, n};
  std::vector<double> out(5);
  // 1-based depths, averaged between floor and ceiling as R does
  for (int i = 0; i < 5; ++i)
    out[static_cast<size_t>(i)] = 0.5 * (x[static_cast<size_t>(std::floor(d[i])) - 1] + x[static_cast<size_t>(std::ceil(d[i])) - 1]);
  return out;
}

BoxStats box_stats(std::vector<double> values) {
  const std::vector<double> x = without_nan(std::move(values));
  BoxStats s;
  s.n = static_cast<int>(x.size());
  const std::vector<double> f = fivenum(x);
  s.lower_whisker = f[0];
  s.lower_hinge = f[1];
  s.median = f[2];
  s.upper_hinge = f[3];
  s.upper_whisker = f[4];
  if (x.empty()) {
    s.notch_low = s.notch_high = f[2];
    return s;
  }
  const double iqr = f[3] - f[1];
  constexpr double coef = 1.5;
  std::vector<char> out(x.size(), 0);
  bool any = false;
  for (size_t i = 0; i < x.size(); ++i) {
    // R: with a NaN spread (infinite hinges) the non-finite values are the outliers
    out[i] = std::isnan(iqr) ? !std::isfinite(x[i]) : (x[i] < f[1] - coef * iqr || x[i] > f[3] + coef * iqr);
    any = any || out[i];
  }
  if (any) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t i = 0; i < x.size(); ++i)
      if (!out[i]) {
        lo = std::min(lo, x[i]);
        hi = std::max(hi, x[i]);
      } else {
        s.outliers.push_back(x[i]);
      }
    s.lower_whisker = lo;
    s.upper_whisker = hi;
  }
  const double half = 1.58 * iqr / std::sqrt(static_cast<double>(s.n));
  s.notch_low = s.median - half;
  s.notch_high = s.median + half;
  return s;
}

}  // namespace automode
