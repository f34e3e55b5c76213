#include "headless/mpi_run_evaluator.h"

#include <mpi.h>

#include <chrono>
#include <cstring>
#include <limits>

#include "core/util/number_format.h"
#include "simulation/run_evaluator_threads.h"
#include "tasks/task_file.h"

namespace automode::cli {

namespace {

enum Tag : int { kWork = 1, kResult = 2, kStop = 3, kStats = 4 };

std::vector<char> pack_request(const RunRequest& r) {
  std::vector<char> buf(sizeof(uint64_t) + r.design.size());
  std::memcpy(buf.data(), &r.seed, sizeof(uint64_t));
  std::memcpy(buf.data() + sizeof(uint64_t), r.design.data(), r.design.size());
  return buf;
}

std::vector<char> pack_outcome(const RunOutcome& o) {
  std::string flags;
  for (const auto& f : o.flags) flags += (flags.empty() ? "" : ";") + f;
  const std::string text = flags + '\n' + o.error;
  std::vector<char> buf(3 * sizeof(double) + 1 + text.size());
  const double nums[3] = {o.score, o.cost, o.wall_ms};
  std::memcpy(buf.data(), nums, sizeof nums);
  buf[sizeof nums] = o.failed ? 1 : 0;
  std::memcpy(buf.data() + sizeof nums + 1, text.data(), text.size());
  return buf;
}

RunOutcome unpack_outcome(const std::vector<char>& buf) {
  RunOutcome o;
  double nums[3];
  std::memcpy(nums, buf.data(), sizeof nums);
  o.score = nums[0];
  o.cost = nums[1];
  o.wall_ms = nums[2];
  o.failed = buf[sizeof nums] != 0;
  const std::string text(buf.begin() + sizeof nums + 1, buf.end());
  const size_t nl = text.find('\n');
  const std::string flags = text.substr(0, nl);
  o.error = nl == std::string::npos ? "" : text.substr(nl + 1);
  size_t start = 0;
  while (start < flags.size()) {
    size_t end = flags.find(';', start);
    if (end == std::string::npos) end = flags.size();
    o.flags.push_back(flags.substr(start, end - start));
    start = end + 1;
  }
  return o;
}

std::vector<char> receive_bytes(int source, int tag, MPI_Status* status) {
  MPI_Status probe;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &probe);
  int count = 0;
  MPI_Get_count(&probe, MPI_BYTE, &count);
  std::vector<char> buf(static_cast<size_t>(count));
  MPI_Recv(buf.data(), count, MPI_BYTE, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, status);
  return buf;
}

}  // namespace

MpiRunEvaluator::MpiRunEvaluator(int ranks) : ranks_(ranks) {}

std::vector<RunOutcome> MpiRunEvaluator::run(std::span<const RunRequest> batch, const RunDone& on_done) {
  std::vector<RunOutcome> out(batch.size());
  std::vector<long> assigned(ranks_, -1);  // request index held by each worker
  size_t next = 0, done = 0;
  auto send = [&](int worker) {
    const auto buf = pack_request(batch[next]);
    MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, worker, kWork, MPI_COMM_WORLD);
    assigned[worker] = static_cast<long>(next++);
  };
  for (int w = 1; w < ranks_ && next < batch.size(); ++w) send(w);
  while (done < batch.size()) {
    MPI_Status status;
    const auto buf = receive_bytes(MPI_ANY_SOURCE, kResult, &status);
    const int worker = status.MPI_SOURCE;
    const size_t k = static_cast<size_t>(assigned[worker]);
    out[k] = unpack_outcome(buf);
    ++done;
    if (on_done) on_done(k, out[k]);
    if (next < batch.size()) send(worker);
  }
  return out;
}

std::vector<std::pair<double, double>> MpiRunEvaluator::stop_workers() {
  std::vector<std::pair<double, double>> stats;
  for (int w = 1; w < ranks_; ++w) MPI_Send(nullptr, 0, MPI_BYTE, w, kStop, MPI_COMM_WORLD);
  for (int w = 1; w < ranks_; ++w) {
    double s[2];
    MPI_Recv(s, 2, MPI_DOUBLE, w, kStats, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    stats.emplace_back(s[0], s[1]);
  }
  return stats;
}

void mpi_broadcast_task(const std::string& task_text) {
  long length = static_cast<long>(task_text.size());
  MPI_Bcast(&length, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  if (length > 0) MPI_Bcast(const_cast<char*>(task_text.data()), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
}

int mpi_worker_loop() {
  long length = 0;
  MPI_Bcast(&length, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  if (length <= 0) return 0;  // rank 0 could not start the design
  std::string text(static_cast<size_t>(length), '\0');
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
  auto task = parse_task_json(text, "task from rank 0");
  if (!task) return 2;
  const World world(*task);
  using clock = std::chrono::steady_clock;
  double idle = 0, busy = 0;
  while (true) {
    const auto wait_start = clock::now();
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kStop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      idle += std::chrono::duration<double>(clock::now() - wait_start).count();
      break;
    }
    const auto buf = receive_bytes(0, kWork, &status);
    const auto work_start = clock::now();
    idle += std::chrono::duration<double>(work_start - wait_start).count();
    uint64_t seed;
    std::memcpy(&seed, buf.data(), sizeof seed);
    const std::string design(buf.begin() + sizeof seed, buf.end());
    const auto reply = pack_outcome(run_design_text(world, design, seed));
    busy += std::chrono::duration<double>(clock::now() - work_start).count();
    MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD);
  }
  const double stats[2] = {idle, busy};
  MPI_Send(stats, 2, MPI_DOUBLE, 0, kStats, MPI_COMM_WORLD);
  return 0;
}

}  // namespace automode::cli
