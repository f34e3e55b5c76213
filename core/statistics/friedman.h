#pragma once
/// Friedman test with ties and Conover's post-hoc against the best, as irace's aux2.friedman
/// computes them (design-methods.md §2.2–2.3).
#include <cstddef>
#include <span>
#include <vector>

namespace automode {

/// Friedman test over a block design: one row per task (seed), one column per alive candidate.
struct FriedmanResult {
  std::vector<double> rank_sums;  ///< R_j, one per candidate
  double statistic = 0;           ///< T, corrected for ties; NaN when undefined
  double p_value = 1;             ///< P(χ²_{k−1} > T); 1 when undefined
  bool defined = false;           ///< false when every row is all tied (T = 0/0) or the design is empty
  int best = 0;                   ///< column with the smallest rank sum, the first one on ties
  double sum_sq_ranks = 0;        ///< A = Σ_ij r_ij²
};

/// Friedman statistic with ties and its χ² p-value for `rows` (rows = blocks, columns = candidates, all rows equally long).
FriedmanResult friedman_test(const std::vector<std::vector<double>>& rows);

/// The Friedman test of a block design that grows by one row at a time: the rank sums, Σ r² and
/// the tie term are running sums, extended per added row in the order friedman_test sums them, so
/// result() equals friedman_test of the same rows bit for bit.
class FriedmanAccumulator {
 public:
  explicit FriedmanAccumulator(size_t k = 0);
  /// Appends one row of k costs.
  void add_row(std::span<const double> costs);
  size_t rows() const { return rows_; }
  size_t columns() const { return rank_sums_.size(); }
  FriedmanResult result() const;

 private:
  std::vector<double> rank_sums_;
  double sum_sq_ranks_ = 0;
  double tie_sum_ = 0;
  size_t rows_ = 0;
};

/// Conover's critical difference and which candidates it keeps.
struct ConoverResult {
  double critical_difference = 0;  ///< CD = t_{1−α/2,(n−1)(k−1)} · sqrt(2(nA − ΣR_j²)/((n−1)(k−1)))
  std::vector<bool> keep;          ///< the best and every candidate with R_j − R_best ≤ CD
};

/// Conover's post-hoc comparison of every candidate with the best of `f` over `n_rows` rows (keeps all when n_rows < 2).
ConoverResult conover_keep(const FriedmanResult& f, int n_rows, double alpha = 0.05);

/// One race test for k ≥ 3: Friedman, then Conover only when p < α; returns which candidates stay alive.
std::vector<bool> friedman_survivors(const std::vector<std::vector<double>>& rows, double alpha = 0.05);

}  // namespace automode
