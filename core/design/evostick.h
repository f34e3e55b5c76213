#pragma once
/// EvoStick (design-methods.md §8.3): a (20 + 80) evolution of the 50 weights of the RM1.1
/// perceptron, 10 runs per individual on seeds shared by the generation, then a post-evaluation.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/design/instance_list.h"
#include "core/design/run_request.h"
#include "core/neural/evostick_network.h"

namespace automode {

struct EvoStickSettings {
  int population = 100;
  int elite = 20;
  int runs_per_individual = 10;
  int post_runs = 10;
  bool uniform_mutation = false;  ///< U(−1, 1) as the reference code, instead of the paper's N(0, 1)
  long budget = 200000;
  uint64_t seed = 1;
};

/// Generations that fit the budget with the post-evaluation: floor((B − P·R_post) / (P·R)).
int evostick_generations(const EvoStickSettings& s);
/// Smallest budget with one generation: P·R + P·R_post (2 000 by default).
long evostick_minimum_budget(const EvoStickSettings& s);

struct EvoStickGeneration {
  int generation = 0;           ///< 1..G, or G + 1 for the post-evaluation
  bool post_evaluation = false;
  double best_fitness = 0;      ///< mean −cost of the best individual this generation
  double mean_fitness = 0;
  int best_index = 0;
  long runs_used = 0;
};

struct EvoStickResult {
  EvoWeights best{};
  double best_post_fitness = 0;  ///< mean −cost over the post-evaluation runs
  long runs_used = 0;
  int generations = 0;
};

/// "weights:" followed by the 50 weights in shortest round-trip form.
std::string weights_design(const EvoWeights& w);

EvoStickResult run_evostick(const EvoStickSettings& settings, InstanceList& instances, RunEvaluator& evaluator,
                            const std::function<void(const EvoStickGeneration&)>& on_generation = {});

}  // namespace automode
