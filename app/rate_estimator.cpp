#include "app/rate_estimator.h"

namespace automode::studio {

void RateEstimator::add(double t, long count) {
  samples_.emplace_back(t, count);
  // keep one sample older than the window so the rate always spans the whole window
  while (samples_.size() > 2 && samples_[1].first <= t - window_s_) samples_.pop_front();
}

double RateEstimator::rate() const {
  if (samples_.size() < 2) return 0;
  const double dt = samples_.back().first - samples_.front().first;
  if (dt <= 0) return 0;
  return static_cast<double>(samples_.back().second - samples_.front().second) / dt;
}

std::optional<double> RateEstimator::eta(long remaining) const {
  const double r = rate();
  if (r <= 0) return std::nullopt;
  return remaining <= 0 ? 0.0 : static_cast<double>(remaining) / r;
}

}  // namespace automode::studio
