// The --mpi path of `automode design`.
#include <mpi.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "headless/cli_error.h"
#include "headless/design_cli.h"
#include "headless/mpi_run_evaluator.h"

namespace automode::cli {

int run_design_mpi(const DesignArgs& args) {
  MPI_Init(nullptr, nullptr);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank != 0) {
    const int code = mpi_worker_loop();
    MPI_Finalize();
    return code;
  }
  int code = kExitOk;
  bool workers_started = false;
  std::unique_ptr<MpiRunEvaluator> evaluator;
  try {
    if (size < 2) throw UsageError("--mpi needs at least 2 ranks (rank 0 optimises, the others simulate): mpirun -np K");
    DesignJob job = open_design_job(args);
    mpi_broadcast_task(job.settings().task_text);
    workers_started = true;
    evaluator = std::make_unique<MpiRunEvaluator>(size);
    code = run_design_job(job, 0, args.quiet, evaluator.get());
    workers_started = false;
    const auto stats = evaluator->stop_workers();
    double idle = 0, busy = 0;
    for (const auto& [i, b] : stats) {
      idle += i;
      busy += b;
    }
    std::printf("mpi: %d worker ranks, idle %.1f s of %.1f s (%.1f %%)\n", size - 1, idle, idle + busy,
                idle + busy > 0 ? 100 * idle / (idle + busy) : 0.0);
  } catch (const UsageError& e) {
    if (workers_started) evaluator->stop_workers();
    else mpi_broadcast_task("");  // workers stop without work
    std::cerr << "automode: " << e.what() << "\n";
    code = kExitBadInput;
  }
  MPI_Finalize();
  return code;
}

}  // namespace automode::cli
