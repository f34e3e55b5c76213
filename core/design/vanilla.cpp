#include "core/design/vanilla.h"

#include <algorithm>

namespace automode {

int vanilla_candidates(const VanillaSettings& s) {
  return static_cast<int>(std::min<long>(s.max_candidates, s.budget / (s.mu + s.each_test)));
}

long vanilla_minimum_budget(const VanillaSettings& s) { return 2L * (s.mu + s.each_test); }

DesignResult run_vanilla(const VanillaSettings& s, const ParameterSpace& space, InstanceList& instances,
                         RunEvaluator& evaluator, DesignObserver* observer) {
  RandomStream rng(s.seed, StreamKind::Design, 1);
  const int n = vanilla_candidates(s);
  std::vector<RaceCandidate> candidates;
  for (int i = 0; i < n; ++i) candidates.push_back({i + 1, space.to_fsm_string(space.sample_uniform(rng)), {}});
  if (observer) observer->on_iteration(1, n, s.budget, 0);
  RaceSettings rs;
  rs.min_survival = s.min_survival;
  rs.first_test = s.mu;
  rs.each_test = s.each_test;
  rs.budget = s.budget;
  rs.iteration = 1;
  const RaceResult race = run_race(candidates, rs, instances, evaluator, [&](const RaceStep& step) {
    if (observer) observer->on_race_step(step);
  });
  if (observer) observer->on_race_end(1, race);
  DesignResult r;
  r.iterations = 1;
  r.runs_used = race.runs_used;
  r.stop_reason = race.stop_reason;
  if (!race.ranking.empty()) {
    r.best = candidates[race.ranking.front() - 1].design;
    r.best_mean_cost = race.mean_costs.front();
    r.best_instances = race.tasks;
  }
  return r;
}

}  // namespace automode
