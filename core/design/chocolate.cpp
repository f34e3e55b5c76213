#include "core/design/chocolate.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_set>

#include "core/design/irace_model.h"

namespace automode {

int chocolate_default_count(const ParameterSpace& space) {
  return static_cast<int>(std::floor(2 + std::log2(static_cast<double>(space.d()))));
}

long chocolate_minimum_budget(const ChocolateSettings& s, const ParameterSpace& space) {
  const int n_iter = s.iterations > 0 ? s.iterations : chocolate_default_count(space);
  const int min_survival = s.min_survival > 0 ? s.min_survival : chocolate_default_count(space);
  if (!s.elitist) return static_cast<long>(min_survival + 1) * n_iter * (s.mu + 5 * s.each_test);
  const int t_new = s.elitist_new_instances;
  const long t = n_iter <= 5 ? s.mu + 1 + (n_iter - 1) * std::max(1, t_new)
                             : s.mu + 1 + (n_iter - 5) * t_new + 5 * std::max(1, t_new);
  return static_cast<long>(min_survival + 1) * n_iter * t;
}

namespace {

struct Known {
  Configuration values;
  std::string design;
  std::optional<int64_t> parent;
};

}  // namespace

DesignResult run_chocolate(const ChocolateSettings& s, const ParameterSpace& space, InstanceList& instances,
                           RunEvaluator& evaluator, DesignObserver* observer) {
  int n_iter = s.iterations > 0 ? s.iterations : chocolate_default_count(space);
  const int min_survival = s.min_survival > 0 ? s.min_survival : chocolate_default_count(space);
  RandomStream rng(s.seed, StreamKind::Design, 1);
  IraceModelOptions model_options;
  model_options.similarity_threshold = s.restart_threshold;
  model_options.elitist = s.elitist;
  IraceModel model(space, model_options);

  std::map<int64_t, Known> known;  // every candidate of the design by id
  std::vector<int64_t> elites;     // ranked, best first
  std::vector<int64_t> all_elites; // for post-selection
  std::map<int64_t, std::map<int, double>> history;  // elitist: every candidate's costs by instance
  std::vector<int> seen;           // instances used so far, in order of first use
  int64_t next_id = 1;
  long used = 0;
  int j = 1;
  DesignResult result;
  RaceResult last;

  auto add = [&](Configuration c, std::optional<int64_t> parent) {
    const int64_t id = next_id++;
    known[id] = {c, space.to_fsm_string(c), parent};
    return id;
  };

  while (true) {
    const long remaining = s.budget - used;
    if (remaining <= 0) { result.stop_reason = "budget"; break; }
    if (j > n_iter) n_iter = j;  // budget left after the planned iterations: keep going
    const long b_j = remaining / (n_iter - j + 1);
    const int e = static_cast<int>(elites.size());
    int n_j = 0;
    int t_new = s.elitist_new_instances;
    if (!s.elitist) {
      n_j = static_cast<int>(std::min<long>(s.max_candidates, b_j / (s.mu + s.each_test * std::min(5, j))));
      if (n_j <= min_survival || (j > 1 && n_j <= e) || static_cast<long>(n_j) * s.mu > b_j) {
        result.stop_reason = "iteration budget";
        break;
      }
    } else {
      // §7.1: elites keep their runs on the I_old seen instances, so they cost less
      const long i_old = static_cast<long>(seen.size());
      auto count = [&](int tn, int mu, int jj) {
        const long per = std::max<long>(mu + std::min(5, jj), i_old + tn);
        return static_cast<int>(std::min<long>(s.max_candidates, (b_j + e * i_old) / per));
      };
      n_j = count(t_new, s.mu, j);
      if (n_j <= min_survival) n_j = count(t_new = 0, s.mu, j);
      if (n_j <= min_survival) n_j = count(t_new, 1, 1);
      if (n_j <= min_survival || (j > 1 && n_j <= e) ||
          static_cast<long>(n_j - e) * s.mu + static_cast<long>(e) * std::min(t_new, s.mu) > b_j) {
        result.stop_reason = "iteration budget";
        break;
      }
    }

    std::vector<int64_t> fresh;
    if (j == 1) {
      for (int i = 0; i < n_j; ++i) fresh.push_back(add(space.sample_uniform(rng), std::nullopt));
    } else {
      const int n_new = n_j - e;
      model.update(j, n_iter, n_new);
      std::vector<ModelSample> samples = model.sample(n_new, rng);
      const std::vector<int64_t> restart = s.soft_restart ? model.restart_ids(samples) : std::vector<int64_t>{};
      if (!restart.empty()) {
        // similar candidates: widen the models involved and resample all new candidates once
        model.soft_restart(restart, n_new);
        samples = model.sample(n_new, rng);
        if (observer) observer->on_soft_restart(j, static_cast<int>(restart.size()));
      }
      for (auto& smp : samples) fresh.push_back(add(std::move(smp.values), smp.parent));
    }

    RaceSettings rs;
    std::vector<RaceCandidate> candidates;
    if (s.elitist && j > 1) {
      // T_new unseen instances first, then every seen one in a random order, then further new ones
      for (int k = 0; k < t_new; ++k) rs.schedule.push_back(instances.take());
      std::vector<int> old = seen;
      rng.shuffle(old.data(), static_cast<int>(old.size()));
      rs.schedule.insert(rs.schedule.end(), old.begin(), old.end());
      rs.old_instances = static_cast<int>(old.size());
    }
    for (int64_t id : elites) {
      RaceCandidate c{id, known[id].design, {}};
      if (s.elitist) c.known = history[id];  // not re-run on the instances it already has
      candidates.push_back(std::move(c));
    }
    for (int64_t id : fresh) candidates.push_back({id, known[id].design, {}});
    if (observer) observer->on_iteration(j, static_cast<int>(candidates.size()), b_j, e);

    rs.min_survival = min_survival;
    rs.first_test = s.mu;
    rs.each_test = s.each_test;
    rs.alpha = s.alpha;
    rs.budget = b_j;
    rs.iteration = j;
    rs.elitist = s.elitist;
    rs.elitist_limit = s.elitist_limit;
    last = run_race(candidates, rs, instances, evaluator, [&](const RaceStep& st) {
      if (observer) observer->on_race_step(st);
    });
    if (observer) observer->on_race_end(j, last);
    used += last.runs_used;
    result.runs_used = used;
    result.iterations = j;
    for (const auto& [id, costs] : last.costs) {
      for (const auto& [instance, cost] : costs) {
        history[id][instance] = cost;
        if (std::find(seen.begin(), seen.end(), instance) == seen.end()) seen.push_back(instance);
      }
    }

    elites = last.elites;
    std::vector<ModelElite> ranked;
    for (int64_t id : elites) {
      ranked.push_back({id, known[id].values, known[id].parent});
      all_elites.push_back(id);
    }
    model.set_elites(std::move(ranked));
    if (!last.ranking.empty()) {
      result.best = known[last.ranking.front()].design;
      result.best_mean_cost = last.mean_costs.front();
      result.best_instances = last.tasks;
    }
    ++j;
  }

  // post-selection (irace 4.x): race the distinct elites of all iterations with what is left
  const long remaining = s.budget - used;
  if (s.post_selection && remaining / s.each_test > 1) {
    std::vector<RaceCandidate> finalists;
    std::unordered_set<std::string> seen_designs;
    for (int64_t id : all_elites)
      if (seen_designs.insert(known[id].design).second) finalists.push_back({id, known[id].design, {}});
    if (finalists.size() > 1) {
      RaceSettings rs;
      rs.min_survival = 1;
      rs.first_test = s.mu;
      rs.each_test = s.each_test;
      rs.alpha = s.alpha;
      rs.budget = remaining;
      rs.iteration = j;
      if (observer) observer->on_iteration(j, static_cast<int>(finalists.size()), remaining, 0);
      const RaceResult post = run_race(finalists, rs, instances, evaluator, [&](const RaceStep& st) {
        if (observer) observer->on_race_step(st);
      });
      if (observer) observer->on_race_end(j, post);
      used += post.runs_used;
      result.runs_used = used;
      if (!post.ranking.empty()) {
        result.best = known[post.ranking.front()].design;
        result.best_mean_cost = post.mean_costs.front();
        result.best_instances = post.tasks;
      }
    }
  }
  return result;
}

}  // namespace automode
