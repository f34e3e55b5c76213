#pragma once
/// EvoStick's controller (design-methods.md §8.1–8.2): a perceptron from 25 RM1.1 inputs
/// (24 sensory + bias) to 2 wheel outputs, 50 weights w[o·25 + i] in [−5, 5].
#include <array>
#include <vector>

#include "core/random/random_stream.h"
#include "core/rm1/reference_model_1_2.h"

namespace automode {

inline constexpr int kEvoInputs = 25;
inline constexpr int kEvoWeights = 50;
inline constexpr double kEvoWeightLimit = 5.0;

using EvoWeights = std::array<double, kEvoWeights>;

/// Builds the 25 inputs from RM1.1 (same window decision and RAB as RM1.2); gray ground readings
/// are redrawn from the per-sensor normal model using the EVO_GROUND stream.
std::array<double, kEvoInputs> evostick_inputs(const ReferenceModel12& rm, RandomStream& evo_ground);

/// Wheel command for given inputs: v = 0.12·(2·sigmoid(4.924273·s) − 1).
WheelCommand evostick_outputs(const EvoWeights& weights, const std::array<double, kEvoInputs>& inputs);

}  // namespace automode
