#pragma once
/// AutoMoDe-Chocolate (design-methods.md §5–§7): Iterated F-Race as irace 3.5 runs it in
/// non-elitist mode: budget split over N_iter races, candidates sampled from a model around the
/// elites, soft restart; post-selection as an option.
#include <cstdint>

#include "core/design/design_result.h"
#include "core/design/parameter_space.h"

namespace automode {

struct ChocolateSettings {
  long budget = 200000;
  uint64_t seed = 1;
  int min_survival = 0;  ///< 0: floor(2 + log2 d)
  int iterations = 0;    ///< N_iter; 0: floor(2 + log2 d)
  int mu = 5;
  int each_test = 1;
  double alpha = 0.05;
  int max_candidates = 1024;
  bool soft_restart = true;
  double restart_threshold = 0.01;  ///< 10^(−digits)
  bool post_selection = false;
  bool elitist = false;             ///< irace ≥ 2 elitist racing (design-methods.md §7.1)
  int elitist_new_instances = 1;    ///< T_new
  int elitist_limit = 2;
};

/// floor(2 + log2 d) for the space.
int chocolate_default_count(const ParameterSpace& space);
/// Non-elitist: (minSurvival + 1) · N_iter · (mu + 5·eachTest) = 900 for d = 133; elitist: §7.1's
/// formula, 1 350 for d = 133.
long chocolate_minimum_budget(const ChocolateSettings& s, const ParameterSpace& space);

DesignResult run_chocolate(const ChocolateSettings& settings, const ParameterSpace& space, InstanceList& instances,
                           RunEvaluator& evaluator, DesignObserver* observer = nullptr);

}  // namespace automode
