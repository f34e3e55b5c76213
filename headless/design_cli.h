#pragma once
/// The `design` command's pieces shared by the threaded and the MPI paths.
#include <cstdint>
#include <string>

#include "experiments/design/design_job.h"

namespace automode::cli {

struct DesignArgs {
  std::string method, task, out, resume;
  long budget = 0;
  uint64_t seed = 1;
  int jobs = 0;
  bool mpi = false;
  int min_survival = 0;
  bool post_selection = false;
  bool elitist = false;
  bool uniform_mutation = false;
  bool quiet = false;
};

/// Creates the job (new directory) or reopens it (--resume); throws UsageError.
DesignJob open_design_job(const DesignArgs& args);

/// Runs the job with the given evaluator (nullptr: threads in this process) and prints the result.
int run_design_job(DesignJob& job, int jobs, bool quiet, RunEvaluator* evaluator);

/// The --mpi path: rank 0 optimises and dispatches runs, the other ranks simulate.
int run_design_mpi(const DesignArgs& args);

}  // namespace automode::cli
