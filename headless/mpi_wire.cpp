#include "headless/mpi_wire.h"

#include <time.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

#include <algorithm>
#include <cstring>
#include <iterator>
#include <thread>

#include "core/util/csv.h"

namespace automode::cli {

std::vector<char> pack_request(const RunRequest& r) {
  std::vector<char> buf(sizeof(uint64_t) + r.design.size());
  std::memcpy(buf.data(), &r.seed, sizeof(uint64_t));
  std::memcpy(buf.data() + sizeof(uint64_t), r.design.data(), r.design.size());
  return buf;
}

RunRequest unpack_request(const std::vector<char>& buf) {
  RunRequest r;
  std::memcpy(&r.seed, buf.data(), sizeof r.seed);
  r.design.assign(buf.begin() + sizeof r.seed, buf.end());
  return r;
}

std::vector<char> pack_outcome(const RunOutcome& o, double wall_s, double waited_s) {
  const std::string text = join_flags(o.flags) + '\n' + o.error;
  const double nums[5] = {o.score, o.cost, o.wall_ms, wall_s, waited_s};
  std::vector<char> buf(sizeof nums + 1 + text.size());
  std::memcpy(buf.data(), nums, sizeof nums);
  buf[sizeof nums] = o.failed ? 1 : 0;
  std::memcpy(buf.data() + sizeof nums + 1, text.data(), text.size());
  return buf;
}

RunOutcome unpack_outcome(const std::vector<char>& buf, double* wall_s, double* waited_s) {
  RunOutcome o;
  double nums[5];
  std::memcpy(nums, buf.data(), sizeof nums);
  o.score = nums[0];
  o.cost = nums[1];
  o.wall_ms = nums[2];
  if (wall_s) *wall_s = nums[3];
  if (waited_s) *waited_s = nums[4];
  o.failed = buf[sizeof nums] != 0;
  const std::string text(buf.begin() + sizeof nums + 1, buf.end());
  const size_t nl = text.find('\n');
  const std::string flags = text.substr(0, nl);
  o.error = nl == std::string::npos ? "" : text.substr(nl + 1);
  o.flags = split_flags(flags);
  return o;
}

std::vector<char> receive_bytes(int source, int tag, MPI_Status* status) {
  MPI_Status probe;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &probe);  // the message is known to be there: no wait
  int count = 0;
  MPI_Get_count(&probe, MPI_BYTE, &count);
  std::vector<char> buf(static_cast<size_t>(count));
  MPI_Recv(buf.data(), count, MPI_BYTE, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, status);
  return buf;
}

void PendingSends::send(std::vector<char> buf, int dest, int tag) {
  sends_.push_back({MPI_REQUEST_NULL, std::move(buf)});
  Send& s = sends_.back();
  MPI_Isend(s.buf.data(), static_cast<int>(s.buf.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &s.request);
}

void PendingSends::reap() {
  for (auto it = sends_.begin(); it != sends_.end();) {
    int done = 0;
    MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    it = done ? sends_.erase(it) : std::next(it);
  }
}

void PendingSends::drain() {
  PollPause pause;
  for (reap(); !sends_.empty(); reap()) {
    const auto p = pause.next(std::chrono::microseconds(200));
    if (p.count() > 0) std::this_thread::sleep_for(p);
  }
}

std::chrono::microseconds PollPause::next(std::chrono::microseconds cap) {
  if (polls_ < spin_) {
    ++polls_;
    return std::chrono::microseconds(0);
  }
  const auto pause = std::min(next_, cap);
  next_ = std::min(next_ * 2, cap);
  return pause;
}

void tighten_timer_slack() {
#ifdef __linux__
  ::prctl(PR_SET_TIMERSLACK, 5000UL, 0, 0, 0);  // 5 µs
#endif
}

MPI_Status wait_for_message(int source, std::chrono::microseconds cap) {
  PollPause pause;
  while (true) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag) return status;
    const auto p = pause.next(cap);
    if (p.count() > 0) std::this_thread::sleep_for(p);
  }
}

double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace automode::cli
