#pragma once
/// Whether an AutoMoDe condition fires this step (modules-and-fsm.md §3). Draws from the robot's
/// CONTROL stream only when the outcome is random.
#include "core/random/random_stream.h"
#include "core/rm1/reference_model_1_2.h"

namespace automode {

enum ConditionId : int { kBlackFloor = 0, kGrayFloor = 1, kWhiteFloor = 2, kNeighborsCount = 3, kInvertedNeighborsCount = 4, kFixedProbability = 5 };

/// Effective parameters: β for conditions 0, 1, 2, 5; ξ (8-bit integer) and η for 3, 4.
struct ConditionParams {
  double beta = 0;
  int xi = 0;
  double eta = 0;
};

/// z(n) = 1 / (1 + exp(η (ξ − n))), ξ − n in signed integers.
double neighbour_logistic(int xi, double eta, int n);

bool condition_fires(int condition, const ConditionParams& params, const ReferenceModel12& rm, RandomStream& control);

}  // namespace automode
