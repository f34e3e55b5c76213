#pragma once
/// The designs tested in this window, newest last: each test's design (name and text), task, seeds
/// and scores. Up to kMaxTicked of them are ticked for the side-by-side comparison; a new test is
/// ticked, and the oldest ticked one makes room for it.
#include <QString>
#include <vector>

#include "app/seed_test_result.h"
#include "views/boxplot.h"

namespace automode::studio {

struct TestHistoryEntry {
  int number = 0;  ///< 1, 2, … in the order the tests finished
  SeedTestResult result;
  bool ticked = false;
};

class TestHistory {
 public:
  static constexpr int kMaxTicked = 6;
  static constexpr size_t kMaxEntries = 200;  ///< the oldest unticked entries go beyond this

  /// appends a finished test, ticked; returns its index
  size_t add(SeedTestResult result);
  /// false (nothing changed) when ticking one more than kMaxTicked
  bool setTicked(size_t index, bool ticked);
  void clear();

  const std::vector<TestHistoryEntry>& entries() const { return entries_; }
  size_t size() const { return entries_.size(); }
  std::vector<size_t> tickedIndices() const;
  /// "#3 fig2.fsm": short and unique, for the boxplot's group labels
  QString label(size_t index) const;

  /// the ticked tests as boxes with their scores as points, in history order
  std::vector<views::BoxSeries> comparisonSeries() const;
  /// the comparison's axis: lower is better when every ticked test is of a minimised task
  views::BoxplotOptions comparisonOptions() const;

 private:
  std::vector<TestHistoryEntry> entries_;
  int next_number_ = 1;
};

}  // namespace automode::studio
