#pragma once
/// Contact accuracy of a run (robot-model.md §11): overlaps of the exact shapes after every tick.
#include <vector>

namespace automode {

inline constexpr double kRobotRobotBound = 0.005;   ///< m
inline constexpr double kRobotStaticBound = 0.002;  ///< m

struct PenetrationStats {
  double max_robot_robot = 0;
  double max_robot_static = 0;
  double p99_robot_robot = 0;   ///< 99th percentile over ticks with robot–robot contact
  double p99_robot_static = 0;
  int ticks_above_robot_robot = 0;
  int ticks_above_robot_static = 0;
  int contact_ticks_robot_robot = 0;
  int contact_ticks_robot_static = 0;
};

/// Collects the per-tick maxima and summarises them.
class PenetrationMonitor {
 public:
  void reset(int ticks);
  void record_tick(double max_robot_robot, double max_robot_static);
  PenetrationStats summary() const;

 private:
  std::vector<double> robot_robot_;
  std::vector<double> robot_static_;
  PenetrationStats stats_;
};

/// p-quantile (type 7, as R's default) of unsorted values; 0 if empty.
double quantile(std::vector<double> values, double p);

}  // namespace automode
