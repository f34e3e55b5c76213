#include "simulation/evaluation.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "core/util/parallel_for.h"

namespace automode {

Expected<EvaluationResult> evaluate_run(const World& world, const Design& design, uint64_t seed,
                                        const SimulationOptions& options, const TickCallback& on_tick) {
  const auto start = std::chrono::steady_clock::now();
  auto sim = Simulation::create(world, design, seed, options);
  if (!sim) return Error{"seed " + std::to_string(seed) + ": " + sim.error().message};
  Simulation& s = **sim;
  while (s.tick() < s.total_ticks()) {
    s.step();
    if (!s.failure().empty()) return Error{"seed " + std::to_string(seed) + ": " + s.failure()};
    if (on_tick) on_tick(s);
  }
  ObjectiveResult objective = s.finish_objective();
  EvaluationResult r;
  r.seed = seed;
  r.score = objective.value;
  r.flags = std::move(objective.flags);
  r.penetration = s.penetration();
  r.state_hash = s.state_hash();
  r.ticks = s.tick();
  r.box2d_steps = s.box2d_steps();
  r.cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<Expected<EvaluationResult>> evaluate_seeds(const World& world, const Design& design,
                                                       const std::vector<uint64_t>& seeds, int jobs,
                                                       const SimulationOptions& options,
                                                       const std::function<void(int)>& on_done) {
  std::vector<Expected<EvaluationResult>> results(seeds.size(), Error{"not run"});
  std::atomic<int> done{0};
  std::mutex report;
  parallel_for(seeds.size(), jobs, [&](size_t k) {
    results[k] = evaluate_run(world, design, seeds[k], options);
    const int count = ++done;
    if (on_done) {
      std::lock_guard<std::mutex> lock(report);
      on_done(count);
    }
    return true;
  });
  return results;
}

int default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace automode
