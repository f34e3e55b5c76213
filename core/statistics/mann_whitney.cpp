#include "core/statistics/mann_whitney.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include "core/statistics/distributions.h"
#include "core/statistics/ranks.h"

namespace automode {

MannWhitneyResult mann_whitney(std::span<const double> x, std::span<const double> y) {
  assert(!x.empty() && !y.empty());
  std::vector<double> pooled(x.begin(), x.end());
  pooled.insert(pooled.end(), y.begin(), y.end());
  const std::vector<double> ranks = rank_row(pooled);
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size()), n = nx + ny;
  double rank_sum_x = 0;
  for (size_t i = 0; i < x.size(); ++i) rank_sum_x += ranks[i];
  MannWhitneyResult r;
  r.statistic = rank_sum_x - nx * (nx + 1) / 2;
  const double centred = r.statistic - nx * ny / 2;
  const double variance = nx * ny / 12 * ((n + 1) - tie_group_sum(pooled) / (n * (n - 1)));
  // one tie group holding everything: no evidence of a shift either way (R divides 0 by 0)
  if (!(variance > 0)) return r;
  const double correction = centred > 0 ? 0.5 : centred < 0 ? -0.5 : 0.0;
  r.z = (centred - correction) / std::sqrt(variance);
  // 2·min(Φ(z), 1 − Φ(z)) with the upper tail computed directly, as R's pnorm(lower.tail = FALSE)
  r.p_value = std::min(1.0, 2 * normal_survival(std::fabs(r.z)));
  return r;
}

}  // namespace automode
