#pragma once
/// Runs a design on a task for several seeds and prints the scores as a table, CSV or JSON.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "simulation/evaluation.h"
#include "simulation/simulation_options.h"

namespace automode::cli {

struct EvaluationRequest {
  std::string task_name;
  int runs = 10;
  uint64_t seed = 1;
  int jobs = 0;  ///< 0: one per core
  std::string format = "table";
  bool progress = true;
  std::string environment = "simulation";  ///< or "pseudo-reality" (protocol-and-analysis.md §4)
  std::string profile;                     ///< pseudo-reality profile file ("" or "default": built in)
};

/// Evaluates seeds seed, seed+1, …; throws UsageError when a run fails (e.g. placement).
std::vector<EvaluationResult> run_seeds(const World& world, const Design& design, uint64_t first_seed, int runs,
                                        int jobs, bool progress, const std::string& label,
                                        const SimulationOptions& options = {});

/// Prints the results; JSON has task, direction, environment, runs (seed, score, flags), mean,
/// median, and the pseudo-reality profile when `profile_json` is not empty.
std::string format_evaluation(const TaskDefinition& task, const std::string& design_text, uint64_t first_seed,
                              const std::vector<EvaluationResult>& results, const std::string& format,
                              const std::string& environment = "simulation", const std::string& profile_json = "");

double median_of(std::vector<double> values);

/// The physics settings recorded with every result (engine, steps per tick, clamp, iterations).
nlohmann::json physics_settings_json(const SimulationOptions& options);

}  // namespace automode::cli
