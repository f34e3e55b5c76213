#pragma once
/// What `automode fidelity` prints and writes: the table on stdout, pairs.csv, tasks.csv, runs.csv
/// (the scores here, in the reference's own columns) and fidelity.json (version, seeds, settings,
/// the reference's files and every figure).
#include <string>
#include <vector>

#include "experiments/analysis/fidelity_analysis.h"
#include "headless/fidelity_reference.h"

namespace automode::cli {

struct FidelityRun {
  const ReferenceSet* reference = nullptr;
  const ReferenceInput* input = nullptr;
  std::vector<std::vector<double>> here;  ///< per pair, seeds 1…N
  FidelityAnalysis analysis;
  int jobs = 0;
};

std::string fidelity_table(const FidelityRun& run);
std::string fidelity_pairs_csv(const FidelityRun& run);
std::string fidelity_tasks_csv(const FidelityRun& run);
std::string fidelity_runs_csv(const FidelityRun& run);
std::string fidelity_json(const FidelityRun& run);

}  // namespace automode::cli
