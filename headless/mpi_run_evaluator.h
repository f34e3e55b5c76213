#pragma once
/// The MPI side of a design. Rank 0 dispatches runs and simulates too, on a thread of its own, so
/// `mpirun -np K` gives K simulating slots; its dispatching thread sleeps between messages instead
/// of polling on a core. Workers get their next run queued behind the current one while the batch
/// has more runs left than there are slots (the hand-over then costs nothing), single runs at the
/// batch's end (no slot holds two runs while another has none). Every batch's timing goes to a
/// BatchWaits.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/design/run_request.h"
#include "headless/mpi_batch_waits.h"
#include "headless/mpi_wire.h"
#include "simulation/world.h"

namespace automode::cli {

/// A ping-pong of the design's mean message sizes between rank 0 and one worker.
struct MpiMessageCost {
  int peer = 0;
  long request_bytes = 0, result_bytes = 0;
  int round_trips = 0;
  double rtt_min_us = 0, rtt_median_us = 0;
};

class MpiRunEvaluator : public RunEvaluator {
 public:
  /// `on_batch` sees every finished batch (on the calling thread)
  MpiRunEvaluator(const World& world, int ranks, std::function<void(const BatchRecord&)> on_batch);
  ~MpiRunEvaluator() override;
  using RunEvaluator::run;
  std::vector<RunOutcome> run(std::span<const RunRequest> batch, const RunDone& on_done) override;

  /// `round_trips` ping-pongs with worker 1 and with the last worker (none without workers)
  std::vector<MpiMessageCost> measure_messages(int round_trips);
  /// tells the workers to stop and collects (idle seconds, busy seconds) per worker
  std::vector<std::pair<double, double>> stop_workers();

 private:
  struct LocalDone {
    size_t index;
    RunOutcome outcome;
    double wall_s, end_s;
  };
  double now_s() const;
  void local_loop();
  /// hands worker `w` runs up to its queue depth
  void refill(int w, std::span<const RunRequest> batch);
  /// how long the dispatcher may sleep before probing again
  std::chrono::microseconds next_pause(PollPause& prompt) const;
  void account(int slot, double end_s, double wall_s, double waited_s, BatchRecord& record);

  const World& world_;
  int ranks_;
  std::function<void(const BatchRecord&)> on_batch_;
  std::chrono::steady_clock::time_point epoch_;
  PendingSends sends_;
  std::vector<std::deque<size_t>> in_flight_;  ///< per rank: request indices sent, oldest first
  std::vector<double> slot_end_s_;             ///< per slot (rank): when its last run ended
  double mean_wall_s_ = 0, short_wall_s_ = 0;
  long bytes_sent_ = 0, bytes_received_ = 0, messages_ = 0;

  // shared with the local thread
  std::mutex mutex_;
  std::condition_variable work_cv_, done_cv_;
  std::span<const RunRequest> batch_;
  bool have_batch_ = false, stop_ = false;
  size_t next_ = 0;  ///< next request of the batch not handed out
  std::vector<LocalDone> local_done_;
  std::thread local_;
};

/// The loop of a worker rank: receives the task text, then runs until told to stop.
int mpi_worker_loop();

/// Rank 0: sends the task text to every worker (empty: stop without work).
void mpi_send_task(int ranks, const std::string& task_text);

}  // namespace automode::cli
