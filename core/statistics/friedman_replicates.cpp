#include "core/statistics/friedman_replicates.h"

#include "core/statistics/distributions.h"
#include "core/statistics/ranks.h"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <limits>

namespace automode {

ReplicateFriedman friedman_replicates(const std::vector<ReplicateBlock>& blocks) {
  ReplicateFriedman out;
  FriedmanResult& f = out.test;
  f.statistic = std::numeric_limits<double>::quiet_NaN();
  size_t k = 0;
  for (const ReplicateBlock& b : blocks)
    if (!b.empty()) k = b.front().size();
  f.rank_sums.assign(k, 0.0);
  if (k == 0) return out;
  const double kd = static_cast<double>(k);

  // Under H0 each block's c·k ranks are a random permutation, so candidate j's mean rank has
  // variance v = σ²(k−1)/(kc−1) (sampling c of kc without replacement), σ² the population variance
  // of the block's ranks (ties included). Cov(m_i·) = v·k/(k−1)·(I − J/k), whose generalised
  // inverse gives T = (k−1)/(k·V) Σ_j (R_j − E_j)², V = Σ_blocks v (scaled by 1/c²).
  // Without ties this is 12/(k(N+n)) Σ S_j² − 3(N+n) (Hollander & Wolfe §7.9); c = 1 gives Friedman.
  double variance = 0, expected = 0;
  size_t used_blocks = 0;
  for (const ReplicateBlock& block : blocks) {
    ReplicateBlock scaled(block.size(), std::vector<double>(k, 0.0));
    if (block.empty()) {
      out.scaled_ranks.push_back(std::move(scaled));
      continue;
    }
    const size_t c = block.size();
    std::vector<double> pooled;
    pooled.reserve(c * k);
    for (const std::vector<double>& row : block) {
      assert(row.size() == k);
      pooled.insert(pooled.end(), row.begin(), row.end());
    }
    const std::vector<double> ranks = rank_row(pooled);
    const double cd = static_cast<double>(c), nk = cd * kd;
    std::vector<double> mean(k, 0.0);
    for (size_t r = 0; r < c; ++r)
      for (size_t j = 0; j < k; ++j) {
        scaled[r][j] = (ranks[r * k + j] + (cd - 1) / 2) / cd;
        mean[j] += scaled[r][j] / cd;
      }
    for (size_t j = 0; j < k; ++j) {
      f.rank_sums[j] += mean[j];
      f.sum_sq_ranks += mean[j] * mean[j];
    }
    const double sigma2 = (nk * nk - 1) / 12 - tie_group_sum(pooled) / (12 * nk);
    variance += nk > 1 ? sigma2 * (kd - 1) / ((nk - 1) * cd * cd) : 0;
    expected += (kd + 1) / 2;
    ++used_blocks;
    out.scaled_ranks.push_back(std::move(scaled));
  }
  for (size_t j = 1; j < k; ++j)
    if (f.rank_sums[j] < f.rank_sums[static_cast<size_t>(f.best)]) f.best = static_cast<int>(j);
  if (k < 2 || used_blocks == 0) return out;
  double spread = 0;
  for (double r : f.rank_sums) spread += (r - expected) * (r - expected);
  // all results of every block tied: 0/0, as friedman_test
  if (!(variance > 1e-12 * static_cast<double>(used_blocks))) return out;
  f.statistic = (kd - 1) / (kd * variance) * spread;
  f.p_value = chi_squared_survival(f.statistic, kd - 1);
  f.defined = !std::isnan(f.p_value);
  if (!f.defined) f.p_value = 1;
  return out;
}

}  // namespace automode
