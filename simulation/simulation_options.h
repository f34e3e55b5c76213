#pragma once
/// World options of a run that are not part of the task (robot-model.md §6, §8, §11).
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/pose.h"
#include "simulation/design.h"

namespace automode {

/// Departures of the world from the design model, for pseudo-reality (protocol-and-analysis.md
/// §4.1). Default-constructed it is the design model: every run stays bit-identical.
struct ModelPerturbation {
  /// each wheel's speed × a gain drawn once per robot and run from U(min, max) (PSEUDO stream)
  double wheel_gain_min = 1, wheel_gain_max = 1;
  /// cast the proximity rays at ARGoS's ring 11.25° + 45°k, readings keep the labelled angles
  bool proximity_cast_angles = false;
  std::optional<double> proximity_noise;  ///< replaces `sensor_noise` for proximity
  /// each proximity sensor's response × a gain drawn once per robot and run from U(min, max)
  double proximity_gain_min = 1, proximity_gain_max = 1;
  std::optional<double> light_noise;  ///< replaces `sensor_noise` for light
  double light_intensity_factor = 1;  ///< every light's intensity × this
  std::optional<double> ground_noise; ///< replaces `sensor_noise` for ground
  std::optional<double> ground_gray;  ///< luminance read on gray floor (design model 127/255)
  std::optional<double> rab_loss_probability;  ///< replaces the task's `rab.loss_probability`
  /// per receiving robot, drawn once per run from U(min, max), added to every range it receives
  double rab_range_bias_min_cm = 0, rab_range_bias_max_cm = 0;
  /// unscored ticks run before tick 1 with `warmup_design` controlling every robot; the design's
  /// controllers then start afresh on the poses reached (pseudo-reality's initial condition)
  int warmup_ticks = 0;
  std::shared_ptr<const Design> warmup_design;
};

struct SimulationOptions {
  bool light_occluded_by_robots = true;  ///< `light.occludedByRobots`
  double rab_range_noise_cm = 0;         ///< optional Gaussian RAB noise of our own (default off, as ARGoS)
  double rab_bearing_noise_rad = 0;
  double sensor_noise = 0.05;            ///< U(−ν, ν) on proximity, light, ground (0 = noise-free, for tests)
  double wheel_noise_sd = 0.05;          ///< multiplicative wheel noise (0 = noise-free, for tests)
  // contacts as ARGoS's dynamics2d (Chipmunk 6) makes them (docs/decisions.md, "Contacts as ARGoS
  // makes them"): it creates a contact only once two shapes overlap and never corrects an overlap
  // below its 0.1 m collision slop, and multiplies the two shapes' friction coefficients
  double contact_overlap_m = 0.0012;  ///< robot–robot overlap at which contacts hold (robot–static: half)
  double robot_friction = 0.49;       ///< e-puck 0.7 × e-puck 0.7
  double static_friction = 0.07;      ///< e-puck 0.7 × a static box's 0.1
  // physics: one Box2D step per tick after our speculative contact clamp (docs/performance.md)
  int clamp_passes = 8;
  int velocity_iterations = 4;
  int position_iterations = 2;
  /// predicted overlaps below this (m) are left to the clamp alone; above it Box2D resolves the tick
  double box2d_overlap_threshold = 1e-4;
  /// start from these poses (robot i at index i) instead of the task's random placement
  std::vector<Pose> initial_poses;
  ModelPerturbation perturbation;
  /// compute every sensor on every tick, also those the controller does not read then (for
  /// displays of the raw readings); scores and poses are the same either way
  bool sense_unread = false;
};

}  // namespace automode
