#include "app/cancellable_evaluator.h"

#include <algorithm>

namespace automode::studio {

CancellableEvaluator::CancellableEvaluator(RunEvaluator& inner, const std::atomic<bool>& cancelled, size_t chunk)
    : inner_(inner), cancelled_(cancelled), chunk_(std::max<size_t>(1, chunk)) {}

std::vector<RunOutcome> CancellableEvaluator::run(std::span<const RunRequest> batch, const RunDone& on_done) {
  // every outcome depends only on its request, so chunking changes no result
  std::vector<RunOutcome> out;
  out.reserve(batch.size());
  for (size_t at = 0; at < batch.size(); at += chunk_) {
    if (cancelled_) throw RunsCancelled();
    const auto part = batch.subspan(at, std::min(chunk_, batch.size() - at));
    auto done = inner_.run(part, on_done ? RunDone([&](size_t k, const RunOutcome& o) { on_done(at + k, o); }) : RunDone());
    for (auto& o : done) out.push_back(std::move(o));
  }
  return out;
}

}  // namespace automode::studio
