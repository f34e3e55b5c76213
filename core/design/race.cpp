#include "core/design/race.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <unordered_set>

#include "core/statistics/friedman.h"
#include "core/statistics/two_candidate_test.h"

namespace automode {

namespace {

struct Entry {
  RaceCandidate candidate;
  std::vector<double> costs;  ///< one per race task
  bool alive = true;
  int protected_until = 0;    ///< elitist: not eliminated before this race task
  // running sum of costs[0 .. summed), added in row order as std::accumulate would
  double cost_sum = 0;
  size_t summed = 0;
};

// the alive over rows 1..t and the Friedman test of their costs
struct Standing {
  std::vector<int> alive;  ///< indices into entries
  FriedmanResult friedman;
};

// The race's tests over rows 1..t (design-methods.md §3), kept from the last step and extended by
// the rows added since, instead of recomputed from all rows: the sums are the same, added in the
// same order, so every statistic and p-value is the same to the last bit. A change of the alive
// set starts them again from row 1.
class RaceStatistics {
 public:
  Standing standing(const std::vector<Entry>& entries, int rows) {
    Standing s;
    for (int i = 0; i < static_cast<int>(entries.size()); ++i)
      if (entries[i].alive) s.alive.push_back(i);
    if (s.alive != friedman_alive_ || static_cast<int>(friedman_.rows()) > rows) {
      friedman_alive_ = s.alive;
      friedman_ = FriedmanAccumulator(s.alive.size());
    }
    std::vector<double> row(s.alive.size());
    for (int r = static_cast<int>(friedman_.rows()); r < rows; ++r) {
      for (size_t c = 0; c < s.alive.size(); ++c) row[c] = entries[s.alive[c]].costs[static_cast<size_t>(r)];
      friedman_.add_row(row);
    }
    s.friedman = friedman_.result();
    return s;
  }

  // the two-candidate rule (design-methods.md §2.4) for alive entries `first` and `second`
  PairVerdict pair_verdict(const std::vector<Entry>& entries, int first, int second, int rows, double alpha,
                           double* p_value) {
    if (pair_ != std::pair{first, second} || static_cast<int>(pair_rows_.rows()) > rows) {
      pair_ = {first, second};
      pair_rows_ = TwoCandidateTracker();
    }
    const auto& a = entries[static_cast<size_t>(first)].costs;
    const auto& b = entries[static_cast<size_t>(second)].costs;
    for (size_t r = pair_rows_.rows(); r < static_cast<size_t>(rows); ++r) pair_rows_.add(a[r], b[r]);
    return pair_rows_.verdict(alpha, p_value);
  }

 private:
  std::vector<int> friedman_alive_;
  FriedmanAccumulator friedman_;
  std::pair<int, int> pair_{-1, -1};
  TwoCandidateTracker pair_rows_;
};

double mean_cost(Entry& e) {
  for (; e.summed < e.costs.size(); ++e.summed) e.cost_sum += e.costs[e.summed];
  return e.costs.empty() ? 0 : e.cost_sum / static_cast<double>(e.costs.size());
}

}  // namespace

std::vector<double> elite_weights(int e) {
  std::vector<double> w;
  const double total = e * (e + 1) / 2.0;
  for (int r = 1; r <= e; ++r) w.push_back((e - r + 1) / total);
  return w;
}

RaceResult run_race(const std::vector<RaceCandidate>& candidates, const RaceSettings& settings,
                    InstanceList& instances, RunEvaluator& evaluator,
                    const std::function<void(const RaceStep&)>& on_step) {
  std::vector<Entry> entries;
  for (const auto& c : candidates) {
    Entry e{c, {}, true, 0, 0, 0};
    // an elite is protected until the race has passed every old instance it knows
    for (size_t pos = 0; pos < settings.schedule.size(); ++pos)
      if (c.known.count(settings.schedule[pos])) e.protected_until = static_cast<int>(pos) + 1;
    entries.push_back(std::move(e));
  }
  RaceResult result;
  RaceStatistics statistics;
  int tests_without_elimination = 0;
  const int covered_after = static_cast<int>(settings.schedule.size());  // every old instance seen
  auto instance_at = [&](int task) { return task <= covered_after ? settings.schedule[task - 1] : instances.take(); };
  // runs task `task` would need: the alive candidates without a known cost there
  auto runs_needed = [&](int instance) {
    long n = 0;
    for (const Entry& e : entries) n += e.alive && !e.candidate.known.count(instance);
    return n;
  };
  auto alive_count = [&] {
    return static_cast<int>(std::count_if(entries.begin(), entries.end(), [](const Entry& e) { return e.alive; }));
  };

  int t = 0;
  while (true) {
    const int alive = alive_count();
    // stop checks before running task t + 1; the elitist race checks only once it has covered
    // every old instance
    const bool may_stop = !settings.elitist || t >= covered_after;
    if (may_stop && alive <= settings.min_survival) { result.stop_reason = "survivors"; break; }
    if (may_stop && t + 1 > settings.first_test) {
      const long next = settings.elitist && t + 1 <= covered_after ? runs_needed(settings.schedule[t]) : alive;
      if (result.runs_used + next > settings.budget) { result.stop_reason = "budget"; break; }
    }
    if (settings.elitist && may_stop && tests_without_elimination >= settings.elitist_limit) {
      result.stop_reason = "no elimination";
      break;
    }

    // the first tests' instances have no test between them: dispatch them as one batch
    const int tasks_now = t == 0 ? settings.first_test : 1;
    std::vector<RunRequest> batch;
    std::vector<std::pair<int, int>> where;  // (entry, task)
    std::vector<RaceStep> steps;
    for (int k = 0; k < tasks_now; ++k) {
      RaceStep step;
      step.iteration = settings.iteration;
      step.task = t + 1 + k;
      step.instance = instance_at(step.task);
      step.seed = instances.seed(step.instance);
      step.alive_before = alive;
      for (int i = 0; i < static_cast<int>(entries.size()); ++i) {
        Entry& e = entries[i];
        if (!e.alive) continue;
        e.costs.resize(static_cast<size_t>(step.task), 0.0);
        if (auto known = e.candidate.known.find(step.instance); known != e.candidate.known.end()) {
          e.costs[static_cast<size_t>(step.task - 1)] = known->second;  // elites are not re-run
          continue;
        }
        batch.push_back({e.candidate.id, e.candidate.design, step.seed, settings.iteration, step.instance, step.task,
                         "race"});
        where.emplace_back(i, step.task);
      }
      steps.push_back(step);
    }
    const std::vector<RunOutcome> outcomes = evaluator.run(batch);
    result.runs_used += static_cast<long>(batch.size());
    for (size_t b = 0; b < outcomes.size(); ++b) {
      Entry& e = entries[where[b].first];
      e.costs[static_cast<size_t>(where[b].second - 1)] =
          outcomes[b].failed ? std::numeric_limits<double>::infinity() : outcomes[b].cost;
    }
    for (size_t k = 0; k < steps.size(); ++k)
      for (Entry& e : entries)
        if (e.alive) result.costs[e.candidate.id][steps[k].instance] = e.costs[static_cast<size_t>(steps[k].task - 1)];
    // a failed run (cost +∞) removes its candidate, as irace does; the alive had none in earlier rows
    for (Entry& e : entries)
      if (e.alive && std::any_of(steps.begin(), steps.end(), [&](const RaceStep& st) {
            return std::isinf(e.costs[static_cast<size_t>(st.task - 1)]);
          }))
        e.alive = false;

    for (size_t k = 0; k < steps.size(); ++k) {
      RaceStep& step = steps[k];
      t = step.task;
      const bool last_of_batch = k + 1 == steps.size();
      std::optional<Standing> tested;  // the test's standing, reused when it eliminated nobody
      if (last_of_batch && t >= settings.first_test && t % settings.each_test == 0 && alive_count() > 1) {
        step.tested = true;
        // a protected elite keeps its place whatever the test says
        auto eliminate = [t](Entry& e, RaceStep& st) {
          if (e.protected_until > t) return;
          e.alive = false;
          st.eliminated.push_back(e.candidate.id);
        };
        tested = statistics.standing(entries, t);
        const Standing& s = *tested;
        if (s.alive.size() == 2) {
          double p = std::numeric_limits<double>::quiet_NaN();
          const PairVerdict v = statistics.pair_verdict(entries, s.alive[0], s.alive[1], t, settings.alpha, &p);
          step.test = std::isnan(p) ? "dominance" : "wilcoxon";
          step.p_value = p;
          if (v == PairVerdict::DropFirst) eliminate(entries[s.alive[0]], step);
          if (v == PairVerdict::DropSecond) eliminate(entries[s.alive[1]], step);
        } else {
          step.test = "friedman";
          step.statistic = s.friedman.statistic;
          step.p_value = s.friedman.p_value;
          if (s.friedman.defined && s.friedman.p_value < settings.alpha) {
            const ConoverResult keep = conover_keep(s.friedman, t, settings.alpha);
            for (size_t c = 0; c < s.alive.size(); ++c)
              if (!keep.keep[c]) eliminate(entries[s.alive[c]], step);
          }
        }
      }
      if (step.tested) tests_without_elimination = step.eliminated.empty() ? tests_without_elimination + 1 : 0;
      const Standing now = tested && step.eliminated.empty() ? std::move(*tested) : statistics.standing(entries, t);
      if (!now.alive.empty()) {
        const int best = now.alive[now.friedman.best];
        step.best = entries[best].candidate.id;
        step.best_mean_cost = mean_cost(entries[best]);
      }
      step.runs_used = result.runs_used;
      if (on_step) on_step(step);
    }
  }

  // final ranking: rank sums over the common rows (non-elitist: every alive has all rows)
  result.tasks = t;
  if (t > 0 && alive_count() > 0) {
    const Standing s = statistics.standing(entries, t);
    const std::vector<double>& rank_sums = s.friedman.rank_sums;
    std::vector<size_t> order(s.alive.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return rank_sums[a] < rank_sums[b]; });
    std::unordered_set<std::string> seen;
    for (size_t o : order) {
      Entry& e = entries[s.alive[o]];
      result.ranking.push_back(e.candidate.id);
      result.mean_costs.push_back(mean_cost(e));
      if (static_cast<int>(result.elites.size()) < settings.min_survival && seen.insert(e.candidate.design).second)
        result.elites.push_back(e.candidate.id);
    }
  }
  return result;
}

}  // namespace automode
