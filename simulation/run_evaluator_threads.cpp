#include "simulation/run_evaluator_threads.h"

#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "core/util/parallel_for.h"
#include "simulation/evaluation.h"

namespace automode {

namespace {
RunOutcome outcome_of(const World& world, const Expected<EvaluationResult>& r) {
  RunOutcome o;
  if (!r) {
    o.failed = true;
    o.error = r.error().message;
    o.cost = std::numeric_limits<double>::infinity();
    return o;
  }
  o.score = r->score;
  o.cost = cost_of_score(r->score, world.task.objective.direction);
  o.flags = r->flags;
  o.wall_ms = r->cpu_ms;
  return o;
}

RunOutcome failure(const std::string& message) {
  RunOutcome o;
  o.failed = true;
  o.error = message;
  o.cost = std::numeric_limits<double>::infinity();
  return o;
}
}  // namespace

ThreadedRunEvaluator::ThreadedRunEvaluator(const World& world, int jobs, SimulationOptions options)
    : world_(world), jobs_(std::max(1, jobs)), options_(std::move(options)) {}

std::vector<RunOutcome> ThreadedRunEvaluator::run(std::span<const RunRequest> batch, const RunDone& on_done) {
  // each distinct design is parsed and compiled once per batch, then shared read-only
  std::map<std::string, std::shared_ptr<const Expected<Design>>> designs;
  std::vector<const Expected<Design>*> per_request(batch.size());
  for (size_t k = 0; k < batch.size(); ++k) {
    auto& slot = designs[batch[k].design];
    if (!slot) slot = std::make_shared<const Expected<Design>>(parse_design(batch[k].design));
    per_request[k] = slot.get();
  }
  std::vector<RunOutcome> out(batch.size());
  std::mutex report;
  parallel_for(batch.size(), jobs_, [&](size_t k) {
    const Expected<Design>& d = *per_request[k];
    out[k] = d ? outcome_of(world_, evaluate_run(world_, *d, batch[k].seed, options_)) : failure("design: " + d.error().message);
    if (on_done) {
      std::lock_guard<std::mutex> lock(report);
      on_done(k, out[k]);
    }
    return true;
  });
  return out;
}

RunOutcome run_design_text(const World& world, const std::string& design, uint64_t seed,
                           const SimulationOptions& options) {
  auto d = parse_design(design);
  if (!d) return failure("design: " + d.error().message);
  return outcome_of(world, evaluate_run(world, *d, seed, options));
}

}  // namespace automode
