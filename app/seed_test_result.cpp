#include "app/seed_test_result.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace automode::studio {

std::vector<double> SeedTestResult::valid_scores() const {
  std::vector<double> out;
  for (double s : scores)
    if (!std::isnan(s)) out.push_back(s);
  return out;
}

double mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double median_of(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

}  // namespace automode::studio
