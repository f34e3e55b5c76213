#include "simulation/penetration_stats.h"

#include <algorithm>
#include <cmath>

namespace automode {

void PenetrationMonitor::reset(int ticks) {
  robot_robot_.clear();
  robot_static_.clear();
  robot_robot_.reserve(ticks);
  robot_static_.reserve(ticks);
  stats_ = {};
}

void PenetrationMonitor::record_tick(double rr, double rs) {
  if (rr > 0) {
    robot_robot_.push_back(rr);
    stats_.max_robot_robot = std::max(stats_.max_robot_robot, rr);
    if (rr > kRobotRobotBound) ++stats_.ticks_above_robot_robot;
  }
  if (rs > 0) {
    robot_static_.push_back(rs);
    stats_.max_robot_static = std::max(stats_.max_robot_static, rs);
    if (rs > kRobotStaticBound) ++stats_.ticks_above_robot_static;
  }
}

PenetrationStats PenetrationMonitor::summary() const {
  PenetrationStats s = stats_;
  s.contact_ticks_robot_robot = static_cast<int>(robot_robot_.size());
  s.contact_ticks_robot_static = static_cast<int>(robot_static_.size());
  s.p99_robot_robot = quantile(robot_robot_, 0.99);
  s.p99_robot_static = quantile(robot_static_, 0.99);
  return s;
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace automode
