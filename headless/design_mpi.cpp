// The --mpi path of `automode design`: rank 0 optimises, dispatches and simulates; the other ranks
// simulate. Besides the job's files, rank 0 writes where the slots' time went (mpi_batch_waits.h):
// DIR/mpi_waits.csv per iteration, DIR/mpi_batches.csv per batch and DIR/mpi_messages.csv (a
// ping-pong of the design's message sizes); a resumed design appends a new session to each.
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "headless/atomic_file.h"
#include "headless/cli_error.h"
#include "headless/design_cli.h"
#include "headless/mpi_batch_waits.h"
#include "headless/mpi_run_evaluator.h"
#include "tasks/task_file.h"

namespace automode::cli {

namespace {

constexpr const char* kMessagesHeader = "session,peer,ranks,request_bytes,result_bytes,round_trips,rtt_min_us,rtt_median_us";

// an earlier session's rows, kept when the file is one of ours
std::string earlier_rows(const std::string& path, const char* header, int* session) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "";
  const std::string text = read_file(path);
  const auto next = next_session(text, header);
  if (!next) {
    std::cerr << "automode: " << path << ": not written by this version (header differs): replaced\n";
    return "";
  }
  *session = std::max(*session, *next);
  const size_t nl = text.find('\n');
  return nl == std::string::npos ? "" : text.substr(nl + 1);
}

// the three timing files of a design directory
class WaitsFiles {
 public:
  WaitsFiles(const std::string& dir, int ranks)
      : waits_path_(dir + "/mpi_waits.csv"), batches_path_(dir + "/mpi_batches.csv"), messages_path_(dir + "/mpi_messages.csv") {
    int session = 1;
    old_waits_ = earlier_rows(waits_path_, BatchWaits::waits_header(), &session);
    old_batches_ = earlier_rows(batches_path_, BatchWaits::batches_header(), &session);
    old_messages_ = earlier_rows(messages_path_, kMessagesHeader, &session);
    waits_ = std::make_unique<BatchWaits>(ranks, ranks, session);
    ranks_ = ranks;
  }
  BatchWaits& waits() { return *waits_; }
  void write() {
    write_file_atomically(waits_path_, std::string(BatchWaits::waits_header()) + "\n" + old_waits_ + waits_->waits_rows());
    write_file_atomically(batches_path_, std::string(BatchWaits::batches_header()) + "\n" + old_batches_ + waits_->batches_rows());
  }
  void write_messages(const std::vector<MpiMessageCost>& costs) {
    std::string rows;
    for (const auto& c : costs) {
      char line[200];
      std::snprintf(line, sizeof line, "%d,%d,%d,%ld,%ld,%d,%.2f,%.2f\n", waits_->session(), c.peer, ranks_, c.request_bytes, c.result_bytes, c.round_trips, c.rtt_min_us, c.rtt_median_us);
      rows += line;
    }
    write_file_atomically(messages_path_, std::string(kMessagesHeader) + "\n" + old_messages_ + rows);
  }

 private:
  std::string waits_path_, batches_path_, messages_path_;
  std::string old_waits_, old_batches_, old_messages_;
  std::unique_ptr<BatchWaits> waits_;
  int ranks_ = 1;
};

// a line between the progress display's redraws (it redraws itself on a terminal)
void print_line(const std::string& line) {
  if (::isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K%s\n", line.c_str());
  else std::fprintf(stderr, "%s\n", line.c_str());
}


}  // namespace

int run_design_mpi(const DesignArgs& args) {
  int provided = 0;
  // only the main thread calls MPI; rank 0's simulating thread never does
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (rank != 0) {
    const int code = mpi_worker_loop();
    MPI_Finalize();
    return code;
  }
  int code = kExitOk;
  bool task_sent = false;
  // declared before the evaluator: its simulating thread may still be in a run when an error unwinds
  std::unique_ptr<World> world;
  std::unique_ptr<WaitsFiles> files;
  std::unique_ptr<MpiRunEvaluator> evaluator;
  try {
    DesignJob job = open_design_job(args);
    auto task = parse_task_json(job.settings().task_text, job.dir() + "/settings.json task_file");
    if (!task) throw UsageError(task.error().message);
    if (job.finished()) {
      mpi_send_task(size, "");  // nothing to simulate
      task_sent = true;
      code = run_design_job(job, 0, args.quiet, nullptr);
    } else {
      world = std::make_unique<World>(*task);
      files = std::make_unique<WaitsFiles>(job.dir(), size);
      const std::string label = job.settings().method == "evostick" ? "generation" : "iteration";
      auto report = [&](const IterationWaits& w) {
        if (!args.quiet) print_line(files->waits().summary(w, label));
        files->write();
      };
      mpi_send_task(size, job.settings().task_text);
      task_sent = true;
      evaluator = std::make_unique<MpiRunEvaluator>(*world, size, [&](const BatchRecord& b) {
        if (auto closed = files->waits().add(b)) report(*closed);
      });
      code = run_design_job(job, 0, args.quiet, evaluator.get());
      if (auto closed = files->waits().finish()) report(*closed);  // report() writes the files
      else files->write();
      const auto costs = evaluator->measure_messages(200);
      files->write_messages(costs);
      const auto stats = evaluator->stop_workers();
      evaluator.reset();
      const IterationWaits t = files->waits().totals();
      const double slot_time = size * t.wall_s;
      std::printf("mpi: %d ranks, all simulating (rank 0 on a thread beside its dispatcher): slots busy %.1f %%, "
                  "waiting at the race's synchronisation points %.1f %%, for hand-over %.1f %%, for the optimiser %.1f %%; "
                  "rank 0 dispatcher CPU %.2f s (%.2f %% of %.1f s)",
                  size, percent(t.busy_s, slot_time), percent(t.sync_wait_s, slot_time), percent(t.handover_s, slot_time),
                  percent(t.optimiser_wait_s, slot_time), t.dispatcher_cpu_s, percent(t.dispatcher_cpu_s, t.wall_s), t.wall_s);
      for (const auto& c : costs)
        std::printf("; ping-pong with rank %d (%ld/%ld bytes) %.1f us median", c.peer, c.request_bytes, c.result_bytes,
                    c.rtt_median_us);
      double idle = 0, busy = 0;
      for (const auto& [i, b] : stats) {
        idle += i;
        busy += b;
      }
      std::printf("; workers idle %.1f %%; %s/mpi_waits.csv\n", percent(idle, idle + busy), job.dir().c_str());
    }
  } catch (const UsageError& e) {
    if (!task_sent) mpi_send_task(size, "");  // workers stop without work
    else if (evaluator) evaluator->stop_workers();
    std::cerr << "automode: " << e.what() << "\n";
    code = kExitBadInput;
  }
  evaluator.reset();
  MPI_Finalize();
  return code;
}

}  // namespace automode::cli
