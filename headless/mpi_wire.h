#pragma once
/// The messages between rank 0 and the worker ranks, and waiting for them without a busy core:
/// Open MPI's blocking calls (MPI_Recv, MPI_Probe, MPI_Wait*) poll in a loop even with
/// `mpi_yield_when_idle`, which would take a core from the simulations. Every wait here probes,
/// spins a few microseconds, then sleeps with a doubling pause.
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/design/run_request.h"

namespace automode::cli {

enum MpiTag : int { kWork = 1, kResult = 2, kStop = 3, kStats = 4, kPing = 5, kPong = 6 };

/// seed and design of a request
std::vector<char> pack_request(const RunRequest& r);
RunRequest unpack_request(const std::vector<char>& buf);
/// an outcome, the wall seconds the run took on its worker and how long the worker had waited for it
std::vector<char> pack_outcome(const RunOutcome& o, double wall_s, double waited_s);
RunOutcome unpack_outcome(const std::vector<char>& buf, double* wall_s, double* waited_s);

/// Receives a message whose size is not known in advance (probed first).
std::vector<char> receive_bytes(int source, int tag, MPI_Status* status);

/// Sends that return at once. A blocking MPI_Send of even a small message can wait (polling) until
/// the receiver probes — for a worker, until its current run ends — so every run message goes out
/// with MPI_Isend and its buffer is kept until MPI reports it sent.
class PendingSends {
 public:
  PendingSends() = default;
  PendingSends(const PendingSends&) = delete;
  PendingSends& operator=(const PendingSends&) = delete;
  void send(std::vector<char> buf, int dest, int tag);
  /// frees the sends MPI has completed
  void reap();
  /// waits (sleeping between tests) until every send is complete
  void drain();
  size_t size() const { return sends_.size(); }

 private:
  struct Send {
    MPI_Request request;
    std::vector<char> buf;
  };
  std::deque<Send> sends_;
};

/// The pauses of a polling wait: `spin` probes without sleeping, then sleeps from `first` doubling up
/// to the cap given at each call.
class PollPause {
 public:
  explicit PollPause(int spin = 64, std::chrono::microseconds first = std::chrono::microseconds(10))
      : spin_(spin), first_(first) {}
  void reset() { polls_ = 0; next_ = first_; }
  /// the pause before the next probe (zero while spinning)
  std::chrono::microseconds next(std::chrono::microseconds cap);

 private:
  int spin_;
  std::chrono::microseconds first_;
  int polls_ = 0;
  std::chrono::microseconds next_ = first_;
};

/// Short sleeps of this thread wake on time: the kernel's default timer slack (50 µs) would
/// stretch every pause.
void tighten_timer_slack();

/// Waits for a message from `source` with any tag, sleeping between probes (pauses up to `cap`).
MPI_Status wait_for_message(int source, std::chrono::microseconds cap);

double thread_cpu_seconds();

}  // namespace automode::cli
