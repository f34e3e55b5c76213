#pragma once
/// Friedman's test with replicates (Mack–Skillings), the sensitivity check of
/// protocol-and-analysis.md §5.2 "rank_within_task": in each block (a task) all c·k results are
/// ranked together instead of pairing the methods by run index.
#include <vector>

#include "core/statistics/friedman.h"

namespace automode {

/// One block: `runs[r][j]` = cost of candidate j in replicate r (every row k long, c ≥ 1 rows).
using ReplicateBlock = std::vector<std::vector<double>>;

struct ReplicateFriedman {
  /// rank_sums R_j = Σ_blocks m_ij and sum_sq_ranks A = Σ m_ij², where m_ij is candidate j's mean
  /// scaled rank in block i; statistic and p-value: the Mack–Skillings χ²_{k−1}, tie-corrected.
  /// Feed it with the number of blocks to conover_keep for the critical difference on the m_ij.
  FriedmanResult test;
  /// scaled ranks, shaped like the input: r̃ = (r + (c−1)/2)/c with r the rank among the block's
  /// c·k results (1 = lowest, ties averaged); r̃ runs 1..k as the paired ranks do (c = 1: r̃ = r).
  std::vector<ReplicateBlock> scaled_ranks;
};

/// The test over `blocks` (each block may have its own c; all rows k long).
ReplicateFriedman friedman_replicates(const std::vector<ReplicateBlock>& blocks);

}  // namespace automode
