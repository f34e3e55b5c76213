#pragma once
/// AutoMoDe-Vanilla (design-methods.md §4): one F-Race over uniformly sampled PFSMs.
#include <cstdint>

#include "core/design/design_result.h"
#include "core/design/parameter_space.h"

namespace automode {

struct VanillaSettings {
  long budget = 200000;
  uint64_t seed = 1;
  int min_survival = 1;  ///< the paper's F-Race: until one survivor or the budget
  int max_candidates = 1024;
  int mu = 5;
  int each_test = 1;
};

/// N = min(1024, floor(B / (mu + eachTest))).
int vanilla_candidates(const VanillaSettings& s);
/// Two candidates on five instances: the smallest B with N ≥ 2.
long vanilla_minimum_budget(const VanillaSettings& s);

DesignResult run_vanilla(const VanillaSettings& settings, const ParameterSpace& space, InstanceList& instances,
                         RunEvaluator& evaluator, DesignObserver* observer = nullptr);

}  // namespace automode
