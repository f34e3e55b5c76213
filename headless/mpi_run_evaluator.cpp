#include "headless/mpi_run_evaluator.h"

#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "headless/mpi_wire.h"
#include "simulation/run_evaluator_threads.h"
#include "tasks/task_file.h"

namespace automode::cli {

namespace {

using std::chrono::microseconds;
using clock = std::chrono::steady_clock;

constexpr size_t kQueueDepth = 2;  // a worker's current run and the next one
// the dispatcher's pauses (every wake-up costs 10-30 µs of CPU on a virtual machine): a short spin
// then up to 100 µs while a worker has no run queued; while every worker holds a queued run, a
// quarter of the mean run but at most half of a short one (the queued run may be short), at most
// 10 ms; 20 ms while only rank 0's thread simulates (it wakes the dispatcher after each run)
constexpr microseconds kPromptCap(100), kQueuedCapMax(10000), kLocalOnlyCap(20000);
// a worker idle between batches answers within this
constexpr microseconds kWorkerCap(200);

double seconds_since(clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); }

}  // namespace

MpiRunEvaluator::MpiRunEvaluator(const World& world, int ranks, std::function<void(const BatchRecord&)> on_batch)
    : world_(world),
      ranks_(ranks),
      on_batch_(std::move(on_batch)),
      epoch_(clock::now()),
      in_flight_(static_cast<size_t>(ranks)),
      slot_end_s_(static_cast<size_t>(ranks), 0.0) {
  tighten_timer_slack();
  local_ = std::thread([this] { local_loop(); });
}

MpiRunEvaluator::~MpiRunEvaluator() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  work_cv_.notify_one();
  local_.join();
}

double MpiRunEvaluator::now_s() const { return seconds_since(epoch_); }

void MpiRunEvaluator::local_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    work_cv_.wait(lock, [&] { return stop_ || (have_batch_ && next_ < batch_.size()); });
    if (stop_) return;
    const size_t k = next_++;
    const std::string design = batch_[k].design;
    const uint64_t seed = batch_[k].seed;
    lock.unlock();
    const auto start = clock::now();
    RunOutcome o = run_design_text(world_, design, seed);
    const double wall = seconds_since(start);
    const double end = now_s();
    lock.lock();
    local_done_.push_back({k, std::move(o), wall, end});
    done_cv_.notify_one();
  }
}

void MpiRunEvaluator::refill(int w, std::span<const RunRequest> batch) {
  auto& queue = in_flight_[static_cast<size_t>(w)];
  while (queue.size() < kQueueDepth) {
    size_t k;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= batch.size()) return;
      // a second run only while every slot can still get one more after it
      if (!queue.empty() && batch.size() - next_ <= static_cast<size_t>(ranks_)) return;
      k = next_++;
    }
    auto buf = pack_request(batch[k]);
    bytes_sent_ += static_cast<long>(buf.size());
    sends_.send(std::move(buf), w, kWork);
    queue.push_back(k);
  }
}

microseconds MpiRunEvaluator::next_pause(PollPause& prompt) const {
  bool any_queued = false;
  for (int w = 1; w < ranks_; ++w) {
    const size_t n = in_flight_[static_cast<size_t>(w)].size();
    if (n == 1) return prompt.next(kPromptCap);  // its result must be answered at once
    any_queued |= n > 1;
  }
  if (!any_queued) return kLocalOnlyCap;  // rank 0's thread wakes the dispatcher itself
  // every worker has a run queued: its result can wait, but not past the end of that run
  const double pause_s = std::min(mean_wall_s_ / 4, short_wall_s_ / 2);
  return std::clamp(microseconds(static_cast<long>(pause_s * 1e6)), kPromptCap, kQueuedCapMax);
}

void MpiRunEvaluator::account(int slot, double end_s, double wall_s, double waited_s, BatchRecord& record) {
  double& previous = slot_end_s_[static_cast<size_t>(slot)];
  record.busy_s += wall_s;
  // the gap since the slot's last run, seen from rank 0 (a worker's start is its result's arrival
  // less its wall time, which the dispatcher's pauses blur); a worker's own wait bounds it
  record.handover_s += std::min(waited_s, std::max(0.0, end_s - wall_s - previous));
  previous = end_s;
  mean_wall_s_ = mean_wall_s_ == 0 ? wall_s : 0.9 * mean_wall_s_ + 0.1 * wall_s;
  // a short run of late: the shortest, forgotten by 1 % a run
  short_wall_s_ = short_wall_s_ == 0 ? wall_s : std::min(1.01 * short_wall_s_, wall_s);
}

std::vector<RunOutcome> MpiRunEvaluator::run(std::span<const RunRequest> batch, const RunDone& on_done) {
  std::vector<RunOutcome> out(batch.size());
  if (batch.empty()) return out;
  const double cpu_start = thread_cpu_seconds();
  BatchRecord record;
  record.iteration = batch.front().iteration;
  record.phase = batch.front().phase;
  record.runs = static_cast<long>(batch.size());
  record.start_s = now_s();
  std::fill(slot_end_s_.begin(), slot_end_s_.end(), record.start_s);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    batch_ = batch;
    next_ = 0;
    have_batch_ = true;
  }
  // the local thread must never see the batch after this call, even when on_done throws
  struct Release {
    MpiRunEvaluator* self;
    ~Release() {
      std::lock_guard<std::mutex> lock(self->mutex_);
      self->have_batch_ = false;
      self->batch_ = {};
    }
  } release{this};
  work_cv_.notify_one();
  for (int w = 1; w < ranks_; ++w) refill(w, batch);

  size_t done = 0;
  PollPause prompt(32, microseconds(10));
  std::vector<LocalDone> local;
  while (done < batch.size()) {
    bool progress = false;
    while (true) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kResult, MPI_COMM_WORLD, &flag, &status);
      if (!flag) break;
      const auto buf = receive_bytes(status.MPI_SOURCE, kResult, &status);
      const int w = status.MPI_SOURCE;
      const size_t k = in_flight_[static_cast<size_t>(w)].front();
      in_flight_[static_cast<size_t>(w)].pop_front();
      double wall = 0, waited = 0;
      out[k] = unpack_outcome(buf, &wall, &waited);
      bytes_received_ += static_cast<long>(buf.size());
      ++messages_;
      account(w, now_s(), wall, waited, record);
      refill(w, batch);  // before the ledger and the display: the worker waits for nothing else
      ++done;
      if (on_done) on_done(k, out[k]);
      progress = true;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      local.swap(local_done_);
    }
    for (auto& d : local) {
      account(0, d.end_s, d.wall_s, std::numeric_limits<double>::infinity(), record);
      out[d.index] = std::move(d.outcome);
      ++done;
      if (on_done) on_done(d.index, out[d.index]);
      progress = true;
    }
    local.clear();
    sends_.reap();
    if (progress) {
      prompt.reset();
      continue;
    }
    const auto p = next_pause(prompt);
    if (p.count() > 0) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_cv_.wait_for(lock, p, [&] { return !local_done_.empty(); });
    }
  }
  record.end_s = now_s();
  record.dispatcher_cpu_s = thread_cpu_seconds() - cpu_start;
  if (on_batch_) on_batch_(record);
  return out;
}

std::vector<MpiMessageCost> MpiRunEvaluator::measure_messages(int round_trips) {
  std::vector<MpiMessageCost> costs;
  if (ranks_ < 2 || round_trips <= 0) return costs;
  const long request = std::max<long>(sizeof(long), messages_ > 0 ? bytes_sent_ / messages_ : 256);
  const long result = messages_ > 0 ? bytes_received_ / messages_ : 64;
  std::vector<int> peers{1};
  if (ranks_ > 2) peers.push_back(ranks_ - 1);
  for (const int peer : peers) {
    // the ping carries the size of the pong it asks for
    std::vector<char> ping(static_cast<size_t>(request)), pong(static_cast<size_t>(result));
    std::memcpy(ping.data(), &result, sizeof result);
    std::vector<double> rtt;
    for (int i = -10; i < round_trips; ++i) {  // 10 warm-up round trips
      const auto start = clock::now();
      MPI_Send(ping.data(), static_cast<int>(ping.size()), MPI_BYTE, peer, kPing, MPI_COMM_WORLD);
      MPI_Recv(pong.data(), static_cast<int>(pong.size()), MPI_BYTE, peer, kPong, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (i >= 0) rtt.push_back(1e6 * seconds_since(start));
    }
    std::sort(rtt.begin(), rtt.end());
    costs.push_back({peer, request, result, round_trips, rtt.front(), rtt[rtt.size() / 2]});
  }
  return costs;
}

std::vector<std::pair<double, double>> MpiRunEvaluator::stop_workers() {
  std::vector<std::pair<double, double>> stats;
  for (int w = 1; w < ranks_; ++w) sends_.send({}, w, kStop);
  sends_.drain();
  for (int w = 1; w < ranks_; ++w) {
    wait_for_message(w, kWorkerCap);
    double s[2];
    MPI_Recv(s, 2, MPI_DOUBLE, w, kStats, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    stats.emplace_back(s[0], s[1]);
  }
  return stats;
}

void mpi_send_task(int ranks, const std::string& task_text) {
  for (int w = 1; w < ranks; ++w)
    MPI_Send(task_text.data(), static_cast<int>(task_text.size()), MPI_CHAR, w, kWork, MPI_COMM_WORLD);
}

int mpi_worker_loop() {
  tighten_timer_slack();
  MPI_Status status = wait_for_message(0, kWorkerCap);  // rank 0 may take a while to open the job
  const auto task_buf = receive_bytes(0, status.MPI_TAG, &status);
  if (task_buf.empty()) return 0;  // rank 0 could not start the design
  auto task = parse_task_json(std::string(task_buf.begin(), task_buf.end()), "task from rank 0");
  if (!task) return 2;
  const World world(*task);
  double idle = 0, busy = 0;
  PendingSends results;  // the next run starts while rank 0 has not yet taken the last result
  auto idle_since = clock::now();
  while (true) {
    status = wait_for_message(0, kWorkerCap);
    const double waited = seconds_since(idle_since);
    idle += waited;
    if (status.MPI_TAG == kStop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      break;
    }
    const auto buf = receive_bytes(0, status.MPI_TAG, &status);
    if (status.MPI_TAG == kPing) {
      long size = 0;
      std::memcpy(&size, buf.data(), std::min(sizeof size, buf.size()));
      const std::vector<char> pong(static_cast<size_t>(std::max(0L, size)));
      MPI_Send(pong.data(), static_cast<int>(pong.size()), MPI_BYTE, 0, kPong, MPI_COMM_WORLD);
      idle_since = clock::now();
      continue;
    }
    const RunRequest r = unpack_request(buf);
    const auto start = clock::now();
    const RunOutcome o = run_design_text(world, r.design, r.seed);
    const double wall = seconds_since(start);
    busy += wall;
    results.send(pack_outcome(o, wall, waited), 0, kResult);
    results.reap();
    idle_since = clock::now();
  }
  results.drain();
  const double stats[2] = {idle, busy};
  MPI_Send(stats, 2, MPI_DOUBLE, 0, kStats, MPI_COMM_WORLD);
  return 0;
}

}  // namespace automode::cli
