#pragma once
// A deterministic stand-in for the simulator: cost = quality(design) + noise(design, seed), so
// design methods can be tested at the paper's budget in milliseconds.
#include <cstdint>
#include <functional>
#include <string>

#include "core/design/run_request.h"
#include "core/random/random_stream.h"

namespace automode::testing {

class FakeEvaluator : public RunEvaluator {
 public:
  explicit FakeEvaluator(double noise = 0.3) : noise_(noise) {}
  using RunEvaluator::run;
    std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override {
    std::vector<RunOutcome> out;
    ++batches;
    for (const auto& r : batch) {
      ++runs;
      if (fail_after >= 0 && runs > fail_after) throw std::runtime_error("killed");
      const uint64_t h = std::hash<std::string>{}(r.design);
      RandomStream n(h ^ r.seed, StreamKind::Measure, 7);
      RunOutcome o;
      o.cost = static_cast<double>(h % 1000) / 1000.0 + noise_ * n.uniform();
      o.score = -o.cost;
      out.push_back(o);
      if (on_done) on_done(out.size() - 1, o);
    }
    return out;
  }
  long runs = 0;
  long batches = 0;
  long fail_after = -1;  ///< throw once this many runs are done (a kill in the middle of a batch)

 private:
  double noise_;
};

}  // namespace automode::testing
