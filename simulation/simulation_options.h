#pragma once
/// World options of a run that are not part of the task (robot-model.md §6, §8, §11).
#include <vector>

#include "core/geometry/pose.h"

namespace automode {

struct SimulationOptions {
  bool light_occluded_by_robots = true;  ///< `light.occludedByRobots`
  double rab_range_noise_cm = 0;         ///< optional Gaussian RAB noise of our own (default off, as ARGoS)
  double rab_bearing_noise_rad = 0;
  double sensor_noise = 0.05;            ///< U(−ν, ν) on proximity, light, ground (0 = noise-free, for tests)
  double wheel_noise_sd = 0.05;          ///< multiplicative wheel noise (0 = noise-free, for tests)
  // physics: one Box2D step per tick after our speculative contact clamp (docs/performance.md)
  int clamp_passes = 8;
  int velocity_iterations = 4;
  int position_iterations = 2;
  /// predicted overlaps below this (m) are left to the clamp alone; above it Box2D resolves the tick
  double box2d_overlap_threshold = 1e-4;
  /// start from these poses (robot i at index i) instead of the task's random placement
  std::vector<Pose> initial_poses;
};

}  // namespace automode
