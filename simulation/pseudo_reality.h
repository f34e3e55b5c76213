#pragma once
/// Pseudo-reality (protocol-and-analysis.md §4.1): a second, documented robot model used only to
/// assess designs, never to make them. The controllers' RM1.2 processing is untouched; only the
/// world, sensors and actuators differ, and the scored ticks follow an unscored Exploration
/// pre-run. Every value is a field of a profile file (JSON), stored with a study.
#include <cstdint>
#include <string>

#include "core/util/expected.h"
#include "simulation/evaluation.h"
#include "simulation/simulation_options.h"
#include "simulation/world.h"

namespace automode {

/// Every row of §4.1's table. Default member values are the studio's default profile.
struct PseudoRealityProfile {
  std::string name = "default";
  std::string description =
      "The studio's own pseudo-reality profile (protocol-and-analysis.md 4.1); UNCERTAIN how close it is to "
      "Ligot and Birattari's published models.";
  // wheels: v_k ← v_k · g_k · (1 + N(0, σ²)), g_k ~ U(min, max) per robot, wheel and run
  double wheel_noise_sd = 0.10;
  double wheel_gain_min = 0.95, wheel_gain_max = 1.05;
  // proximity: rays at ARGoS's cast angles 11.25° + 45°k (true) or at the labelled angles (false)
  bool proximity_cast_angles = true;
  double proximity_noise = 0.10;
  double proximity_gain_min = 0.8, proximity_gain_max = 1.2;  ///< per sensor, robot and run
  // light
  double light_noise = 0.10;
  double light_intensity_factor = 0.9;
  // ground
  double ground_noise = 0.08;
  double ground_gray = 0.45;
  // range and bearing
  double rab_loss_probability = 0.90;
  double rab_range_noise_cm = 5;
  double rab_bearing_noise_rad = 0.15;
  double rab_range_bias_min_cm = -5, rab_range_bias_max_cm = 5;  ///< per receiving robot and run
  // initial condition: uniform placement, then this unscored pre-run
  double prerun_s = 20;
  std::string prerun_fsm = "--nstates 1 --s0 0 --rwm0 50";

  bool operator==(const PseudoRealityProfile&) const = default;
};

/// The studio's default profile (resources/pseudo-reality/default.json holds the same values).
const PseudoRealityProfile& default_pseudo_reality();

/// Reads a profile (format "automode-studio-pseudo-reality/1"); every field is required, unknown
/// fields are refused, and each error names `source` and the field (e.g. "wheels.gain").
Expected<PseudoRealityProfile> parse_pseudo_reality_profile(const std::string& json_text, const std::string& source);

/// The profile as JSON text that parse_pseudo_reality_profile reads back to an equal profile.
std::string pseudo_reality_profile_json(const PseudoRealityProfile& profile);

/// "default" (the built-in profile) or a path to a profile file.
Expected<PseudoRealityProfile> load_pseudo_reality_profile(const std::string& name_or_path);

/// The simulation options realising `profile` on `task` (pre-run ticks = prerun_s / tick_s).
/// Usable with evaluate_seeds to assess many seeds in parallel.
Expected<SimulationOptions> pseudo_reality_options(const PseudoRealityProfile& profile, const TaskDefinition& task);

/// One pseudo-reality run: placement from the seed, the pre-run, then the task's T scored ticks.
Expected<EvaluationResult> evaluate_pseudo_reality(const World& world, const Design& design, uint64_t seed,
                                                   const PseudoRealityProfile& profile,
                                                   const TickCallback& on_tick = {});

}  // namespace automode
