#pragma once
/// Simulations per second over a sliding window, and the ETA they give. Time is passed in, so
/// the estimate is testable without a clock.
#include <deque>
#include <optional>
#include <utility>

namespace automode::studio {

class RateEstimator {
 public:
  explicit RateEstimator(double window_s = 10) : window_s_(window_s) {}
  void reset() { samples_.clear(); }
  /// `count` items done at time `t` (seconds, non-decreasing)
  void add(double t, long count);
  /// items per second over the window; 0 until two samples span some time
  double rate() const;
  /// seconds until `remaining` more items are done at the current rate
  std::optional<double> eta(long remaining) const;

 private:
  double window_s_;
  std::deque<std::pair<double, long>> samples_;
};

}  // namespace automode::studio
