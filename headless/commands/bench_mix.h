#pragma once
/// `automode bench --mix`: throughput on the PFSMs a design evaluates (resources/bench/mix.csv:
/// 200 uniform samples of the PFSM space and 200 candidates of late Chocolate iterations), and
/// `--mix-generate`, which makes that resource again (tools/make_bench_mix.sh).
#include <cstdint>
#include <string>
#include <vector>

namespace automode::cli {

/// Default --runs of --mix: each PFSM of the sample once.
inline constexpr int kMixDefaultRuns = 400;

/// Runs `runs` evaluations per task on `jobs` threads, run k being PFSM k mod 400 on seed
/// 1 + k / 400, and prints ms/eval and evaluations per second per core (JSON with `json`).
int run_mix(const std::vector<std::string>& tasks, int runs, int jobs, bool json);

struct MixGenerateOptions {
  std::string out_dir;               ///< writes OUT_DIR/mix.csv and OUT_DIR/mix.json
  uint64_t seed = 1;                 ///< the sampler's seed (Chocolate --seed S draws the same first iteration)
  int sampled = 200;                 ///< uniform samples
  int designed = 200;                ///< late-iteration candidates, split evenly over the ledgers
  std::vector<std::string> ledgers;  ///< DIR/evaluations.csv of finished Chocolate designs
};

/// Writes the sample and its provenance; throws UsageError on a bad ledger.
int generate_mix(const MixGenerateOptions& options);

}  // namespace automode::cli
