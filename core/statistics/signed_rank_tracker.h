#pragma once
/// The Wilcoxon signed-rank test of a growing list of differences, updated per added difference in
/// O(log n) instead of re-ranking all of them (the race adds one row per step, design-methods.md §3).
#include <cstdint>
#include <vector>

#include "core/statistics/wilcoxon.h"

namespace automode {

class SignedRankTracker {
 public:
  /// Appends one difference δ (zeros count as zeros, as in wilcoxon_signed_rank).
  void add(double difference);
  /// Equal, bit for bit, to wilcoxon_signed_rank of every difference added so far.
  WilcoxonResult result() const;
  int non_zero() const { return root_ < 0 ? 0 : nodes_[static_cast<size_t>(root_)].subtree_count; }

 private:
  // a treap of the distinct |δ|, each with how many differences have it and how many of those are
  // positive, and the same two counts over its subtree
  struct Node {
    double magnitude = 0;
    int count = 0, positive = 0;
    int subtree_count = 0, subtree_positive = 0;
    int left = -1, right = -1;
    uint64_t priority = 0;
  };
  int insert(int node, double magnitude, bool positive);
  void update(int node);
  int rotate_right(int node);
  int rotate_left(int node);

  std::vector<Node> nodes_;
  int root_ = -1;
  // 2V and Σ (g³ − g) are integers: kept exactly, converted to double only in result()
  int64_t twice_statistic_ = 0;
  int64_t tie_sum_ = 0;
  bool zeros_ = false;
};

}  // namespace automode
