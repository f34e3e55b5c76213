#include "simulation/controller_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <thread>

#include "core/util/number_format.h"
#include "simulation/controller_wire.h"

extern char** environ;

namespace automode {

namespace {

using Clock = std::chrono::steady_clock;

enum class ReadResult { Ok, Closed, Timeout };

ReadResult read_all(int fd, void* data, size_t size, Clock::time_point deadline) {
  auto* p = static_cast<char*>(data);
  while (size > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return ReadResult::Timeout;
    pollfd pfd{fd, POLLIN, 0};
    const int r = ::poll(&pfd, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) return ReadResult::Timeout;
    if (r < 0) return ReadResult::Closed;
    const ssize_t n = ::recv(fd, p, size, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return ReadResult::Closed;
    p += n;
    size -= static_cast<size_t>(n);
  }
  return ReadResult::Ok;
}

std::string seconds_text(double s) { return format_stream_default(s) + " s"; }

}  // namespace

std::string controller_host_path() {
  if (const char* env = std::getenv("AUTOMODE_CONTROLLER_HOST"); env && *env) return env;
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = self.parent_path() / "automode-controller-host";
    if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  }
#ifdef AUTOMODE_CONTROLLER_HOST_BUILD
  return AUTOMODE_CONTROLLER_HOST_BUILD;
#else
  return "automode-controller-host";
#endif
}

ControllerProcess::ControllerProcess(const ExternalController& spec, int robots, int fd, int pid)
    : spec_(spec), robots_(robots), fd_(fd), pid_(pid), request_(std::make_unique<wire::Writer>()) {}

ControllerProcess::~ControllerProcess() {
  ::close(fd_);  // the host sees end of file, destroys its controllers and exits
  // the host leads its own process group: processes a controller forked end with its evaluation
  // (issue 14, F8); one that called setsid() has left the group and is beyond reach
  struct GroupEnd {
    int group;
    ~GroupEnd() { ::kill(-group, SIGKILL); }
  } group_end{pid_};
  if (reaped_) return;
  int status = 0;
  for (int k = 0; k < 50; ++k) {
    if (::waitpid(pid_, &status, WNOHANG) != 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(k < 10 ? 1 : 10));
  }
  ::kill(-pid_, SIGKILL);  // a destructor stuck in user code, and whatever it forked
  ::waitpid(pid_, &status, 0);
}

Expected<std::unique_ptr<ControllerProcess>> ControllerProcess::start(const ExternalController& spec, int robots,
                                                                      double control_step_s) {
  const std::string where = "controller " + spec.library;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec.library, ec))
    return Error{where + ": no such file (expected a shared library built against automode/controller.h)"};
  const std::string host = controller_host_path();
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    return Error{where + ": cannot create a socket: " + std::strerror(errno)};
  int child = sv[1];
  if (child == wire::kHostFd) {  // dup2(3, 3) would keep close-on-exec set
    child = ::fcntl(sv[1], F_DUPFD_CLOEXEC, 10);
    ::close(sv[1]);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);  // the controller's prints go to stderr, never into results
  posix_spawn_file_actions_adddup2(&actions, child, wire::kHostFd);
  std::string arg0 = host;
  char* argv[] = {arg0.data(), nullptr};
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);  // a group of its own, ended with the evaluation
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, host.c_str(), &actions, &attributes, argv, environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  ::close(child);
  if (rc != 0) {
    ::close(sv[0]);
    return Error{where + ": cannot start " + host + ": " + std::strerror(rc)};
  }
  std::unique_ptr<ControllerProcess> p(new ControllerProcess(spec, robots, sv[0], pid));
  wire::Writer w;
  w.put(wire::kMagic);
  w.put(wire::kProtocol);
  w.put(static_cast<uint32_t>(robots));
  w.put(control_step_s);
  w.put(kMaxWheelSpeed);
  w.put_string(std::filesystem::absolute(spec.library, ec).string());
  auto reply = p->call(static_cast<uint32_t>(wire::Op::Load), w.bytes(), spec.load_timeout_s, "loading");
  if (!reply) return reply.error();
  wire::Reader r(reply->data(), reply->size());
  p->name_ = r.get_string();
  return p;
}

std::string ControllerProcess::death_note() {
  int status = 0;
  for (int k = 0; k < 100; ++k) {
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        const char* name = ::strsignal(sig);
        return "crashed with signal " + std::to_string(sig) + " (" + (name ? name : "?") + ")";
      }
      if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
      break;
    }
    if (r < 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return "closed its connection";
}

Expected<std::vector<unsigned char>> ControllerProcess::call(uint32_t op, const std::vector<unsigned char>& payload,
                                                             double timeout_s, const std::string& what) {
  const std::string where = "controller " + spec_.library;
  if (dead_) return Error{where + ": stopped earlier in this run"};
  const wire::Header h{op, static_cast<uint32_t>(payload.size())};
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  wire::Header reply;
  ReadResult got = ReadResult::Closed;
  if (wire::send_all(fd_, &h, sizeof h) && wire::send_all(fd_, payload.data(), payload.size()))
    got = read_all(fd_, &reply, sizeof reply, deadline);
  // a library that writes to the host's socket (file descriptor 3) garbles the wire: a reply that
  // is not ours is said at once (issue 14 F10), rather than waited for until the timeout, and
  // its size is never allocated
  const bool ours = got != ReadResult::Ok || ((reply.code == static_cast<uint32_t>(wire::Reply::Ok) ||
                                               reply.code == static_cast<uint32_t>(wire::Reply::Failed)) &&
                                              reply.size <= wire::kMaxReplyBytes);
  if (!ours) {
    dead_ = true;
    ::kill(-pid_, SIGKILL);
    std::ostringstream m;
    m << where << ": " << what << ": the controller host's answer is not the wire protocol (code 0x" << std::hex << reply.code
      << ", " << std::dec << reply.size << " bytes): does the library write to file descriptor " << wire::kHostFd
      << "? The controller was stopped";
    return Error{m.str()};
  }
  if (got == ReadResult::Ok) {
    buffer_.resize(reply.size);
    got = read_all(fd_, buffer_.data(), buffer_.size(), deadline);
  }
  if (got == ReadResult::Timeout) {
    dead_ = true;
    ::kill(-pid_, SIGKILL);
    return Error{where + ": " + what + " took longer than " + seconds_text(timeout_s) +
                 " (an endless loop?); the controller was stopped"};
  }
  if (got == ReadResult::Closed) {
    dead_ = true;
    return Error{where + ": the controller " + death_note() + " while " + what};
  }
  if (reply.code != static_cast<uint32_t>(wire::Reply::Ok)) {
    wire::Reader r(buffer_.data(), buffer_.size());
    return Error{where + ": " + r.get_string()};
  }
  return buffer_;
}

Expected<Status> ControllerProcess::reset(std::span<const std::array<uint64_t, 4>> control_states) {
  wire::Writer w;
  for (const auto& s : control_states)
    for (uint64_t word : s) w.put(word);
  auto reply = call(static_cast<uint32_t>(wire::Op::Reset), w.bytes(), spec_.step_timeout_s, "resetting for a run");
  if (!reply) return reply.error();
  return Status{};
}

Expected<Status> ControllerProcess::step(int tick, std::span<const ReferenceModel12> rm,
                                         std::span<WheelCommand> commands) {
  wire::Writer& w = *request_;  // reused: the tick loop does not allocate once it has its size
  w.clear();
  w.put(static_cast<uint32_t>(tick));
  for (const ReferenceModel12& m : rm) {
    for (double v : m.raw_proximity()) w.put(v);
    for (double v : m.raw_light()) w.put(v);
    // RM1.1's ground decision for all three sensors (robot-model.md §10): 0 black, 1 gray, 2 white
    const int32_t g = m.ground() == 0.0 ? 0 : m.ground() == 1.0 ? 2 : 1;
    for (int k = 0; k < 3; ++k) w.put(g);
    const auto packets = m.current_packets();
    w.put(static_cast<int32_t>(packets.size()));
    for (const RabPacket& p : packets) {
      w.put(p.range_cm / 100.0);
      w.put(p.bearing < 0 ? p.bearing + 2 * std::numbers::pi : p.bearing);
    }
  }
  auto reply = call(static_cast<uint32_t>(wire::Op::Step), w.bytes(), spec_.step_timeout_s,
                    "computing tick " + std::to_string(tick));
  if (!reply) return reply.error();
  wire::Reader r(reply->data(), reply->size());
  for (int i = 0; i < robots_; ++i) {
    const double speeds[2] = {r.get<double>(), r.get<double>()};
    if (!r.ok()) return Error{"controller " + spec_.library + ": short answer at tick " + std::to_string(tick)};
    for (int k = 0; k < 2; ++k) {
      if (std::isfinite(speeds[k]) && std::abs(speeds[k]) <= kMaxWheelSpeed) continue;
      std::ostringstream m;
      m << "controller " << spec_.library << ": robot " << i + 1 << " returned " << (k == 0 ? "left" : "right")
        << " wheel speed " << speeds[k] << " m/s at tick " << tick
        << ": expected a finite number within [-0.16, 0.16]; the run was stopped";
      return Error{m.str()};
    }
    commands[i] = {speeds[0], speeds[1]};
  }
  return Status{};
}

Expected<std::string> check_controller_library(const ExternalController& spec) {
  auto p = ControllerProcess::start(spec, 1, 0.1);
  if (!p) return p.error();
  return (*p)->name();
}

}  // namespace automode
