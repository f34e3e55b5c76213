#include "core/statistics/signed_rank_tracker.h"

#include <cmath>
#include <cstddef>

namespace automode {
namespace {

// fixed priorities (splitmix64 of the node's index): the tree's shape, never a result, depends on them
uint64_t priority_of(size_t index) {
  uint64_t z = static_cast<uint64_t>(index) + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace

void SignedRankTracker::add(double difference) {
  if (difference == 0) {
    zeros_ = true;
    return;
  }
  const double m = std::fabs(difference);
  const bool positive = difference > 0;
  // before inserting m: how many |δ| are below it, how many equal it (and are positive), how many
  // positive ones are above it
  int64_t below = 0, equal = 0, equal_positive = 0, positive_above = 0;
  for (int i = root_; i >= 0;) {
    const Node& n = nodes_[static_cast<size_t>(i)];
    const int left_count = n.left >= 0 ? nodes_[static_cast<size_t>(n.left)].subtree_count : 0;
    const int right_positive = n.right >= 0 ? nodes_[static_cast<size_t>(n.right)].subtree_positive : 0;
    if (m < n.magnitude) {
      positive_above += n.positive + right_positive;
      i = n.left;
    } else if (m > n.magnitude) {
      below += left_count + n.count;
      i = n.right;
    } else {
      below += left_count;
      positive_above += right_positive;
      equal = n.count;
      equal_positive = n.positive;
      break;
    }
  }
  // every rank above m moves up by 1, the group equal to m (now g + 1 long) by 1/2, and the new
  // difference takes the group's mean rank below + (g + 2)/2
  twice_statistic_ += 2 * positive_above + equal_positive + (positive ? 2 * below + equal + 2 : 0);
  tie_sum_ += 3 * equal * equal + 3 * equal;  // (g + 1)³ − (g + 1) − (g³ − g)
  root_ = insert(root_, m, positive);
}

WilcoxonResult SignedRankTracker::result() const {
  // the from-scratch sums of half-integer ranks and of integer g³ − g are exact in double below
  // 2^53 (n < 208 000 non-zero differences), so they equal these integers
  return wilcoxon_from_summary(static_cast<double>(twice_statistic_) / 2, non_zero(), zeros_,
                               static_cast<double>(tie_sum_));
}

void SignedRankTracker::update(int node) {
  Node& n = nodes_[static_cast<size_t>(node)];
  n.subtree_count = n.count;
  n.subtree_positive = n.positive;
  for (int child : {n.left, n.right})
    if (child >= 0) {
      n.subtree_count += nodes_[static_cast<size_t>(child)].subtree_count;
      n.subtree_positive += nodes_[static_cast<size_t>(child)].subtree_positive;
    }
}

int SignedRankTracker::rotate_right(int node) {
  const int top = nodes_[static_cast<size_t>(node)].left;
  nodes_[static_cast<size_t>(node)].left = nodes_[static_cast<size_t>(top)].right;
  nodes_[static_cast<size_t>(top)].right = node;
  update(node);
  update(top);
  return top;
}

int SignedRankTracker::rotate_left(int node) {
  const int top = nodes_[static_cast<size_t>(node)].right;
  nodes_[static_cast<size_t>(node)].right = nodes_[static_cast<size_t>(top)].left;
  nodes_[static_cast<size_t>(top)].left = node;
  update(node);
  update(top);
  return top;
}

int SignedRankTracker::insert(int node, double magnitude, bool positive) {
  if (node < 0) {
    Node n;
    n.magnitude = magnitude;
    n.count = n.subtree_count = 1;
    n.positive = n.subtree_positive = positive ? 1 : 0;
    n.priority = priority_of(nodes_.size());
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }
  const size_t s = static_cast<size_t>(node);
  if (magnitude == nodes_[s].magnitude) {
    ++nodes_[s].count;
    nodes_[s].positive += positive ? 1 : 0;
  } else if (magnitude < nodes_[s].magnitude) {
    const int child = insert(nodes_[s].left, magnitude, positive);  // may reallocate nodes_
    nodes_[s].left = child;
    if (nodes_[static_cast<size_t>(child)].priority > nodes_[s].priority) return rotate_right(node);
  } else {
    const int child = insert(nodes_[s].right, magnitude, positive);
    nodes_[s].right = child;
    if (nodes_[static_cast<size_t>(child)].priority > nodes_[s].priority) return rotate_left(node);
  }
  update(node);
  return node;
}

}  // namespace automode
