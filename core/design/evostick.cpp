#include "core/design/evostick.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/util/number_format.h"

namespace automode {

int evostick_generations(const EvoStickSettings& s) {
  const long per_generation = static_cast<long>(s.population) * s.runs_per_individual;
  const long post = static_cast<long>(s.population) * s.post_runs;
  return per_generation > 0 ? static_cast<int>(std::max(0L, (s.budget - post) / per_generation)) : 0;
}

long evostick_minimum_budget(const EvoStickSettings& s) {
  return static_cast<long>(s.population) * (s.runs_per_individual + s.post_runs);
}

std::string weights_design(const EvoWeights& w) {
  std::string out(kWeightsPrefix);
  for (int i = 0; i < kEvoWeights; ++i) out += (i ? " " : "") + format_shortest(w[i]);
  return out;
}

namespace {

// mean −cost per individual over `runs` shared seeds, all in one batch
std::vector<double> evaluate_population(const std::vector<EvoWeights>& population, int runs, int generation,
                                        const char* phase, int64_t id_base, InstanceList& instances,
                                        RunEvaluator& evaluator, long& runs_used) {
  std::vector<RunRequest> batch;
  std::vector<int> instance_ids;
  for (int r = 0; r < runs; ++r) instance_ids.push_back(instances.take());
  for (size_t i = 0; i < population.size(); ++i) {
    const std::string design = weights_design(population[i]);
    for (int r = 0; r < runs; ++r)
      batch.push_back({id_base + static_cast<int64_t>(i), design, instances.seed(instance_ids[r]), generation,
                       instance_ids[r], r + 1, phase});
  }
  const auto outcomes = evaluator.run(batch);
  runs_used += static_cast<long>(batch.size());
  std::vector<double> fitness(population.size(), 0);
  for (size_t i = 0; i < population.size(); ++i) {
    double sum = 0;
    for (int r = 0; r < runs; ++r) {
      const RunOutcome& o = outcomes[i * runs + r];
      sum += o.failed ? -std::numeric_limits<double>::infinity() : -o.cost;
    }
    fitness[i] = sum / runs;
  }
  return fitness;
}

// indices sorted by fitness, best first; stable so equal fitness keeps the lower index
std::vector<int> order_by_fitness(const std::vector<double>& fitness) {
  std::vector<int> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return fitness[a] > fitness[b]; });
  return order;
}

}  // namespace

EvoStickResult run_evostick(const EvoStickSettings& s, InstanceList& instances, RunEvaluator& evaluator,
                            const std::function<void(const EvoStickGeneration&)>& on_generation) {
  RandomStream rng(s.seed, StreamKind::Design, 2);
  const int generations = evostick_generations(s);
  std::vector<EvoWeights> population(s.population);
  for (auto& genome : population)
    for (double& w : genome) w = std::clamp(rng.normal(), -kEvoWeightLimit, kEvoWeightLimit);

  EvoStickResult result;
  result.generations = generations;
  std::vector<double> fitness;
  for (int g = 1; g <= generations; ++g) {
    fitness = evaluate_population(population, s.runs_per_individual, g, "generation",
                                  static_cast<int64_t>(g - 1) * s.population, instances, evaluator, result.runs_used);
    const std::vector<int> order = order_by_fitness(fitness);
    if (on_generation) {
      const double mean = std::accumulate(fitness.begin(), fitness.end(), 0.0) / s.population;
      on_generation({g, false, fitness[order[0]], mean, order[0], result.runs_used});
    }
    if (g == generations) break;  // no breeding after the last evaluated generation
    std::vector<EvoWeights> next;
    for (int e = 0; e < s.elite; ++e) next.push_back(population[order[e]]);
    while (static_cast<int>(next.size()) < s.population) {
      EvoWeights child = population[order[rng.below(s.elite)]];
      for (double& w : child) {
        const double noise = s.uniform_mutation ? rng.uniform(-1.0, 1.0) : rng.normal();
        w = std::clamp(w + noise, -kEvoWeightLimit, kEvoWeightLimit);
      }
      next.push_back(child);
    }
    population = std::move(next);
  }

  // post-evaluation of generation G's population on fresh shared seeds
  const std::vector<double> post = evaluate_population(population, s.post_runs, generations + 1, "post-evaluation",
                                                       static_cast<int64_t>(generations) * s.population, instances,
                                                       evaluator, result.runs_used);
  int winner = 0;
  for (int i = 1; i < s.population; ++i) {
    const bool better = post[i] > post[winner] || (post[i] == post[winner] && fitness[i] > fitness[winner]);
    if (better) winner = i;
  }
  result.best = population[winner];
  result.best_post_fitness = post[winner];
  if (on_generation) {
    const double mean = std::accumulate(post.begin(), post.end(), 0.0) / s.population;
    on_generation({generations + 1, true, post[winner], mean, winner, result.runs_used});
  }
  return result;
}

}  // namespace automode
