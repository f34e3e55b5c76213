#pragma once
/// A U-Human controller library running in its own host process for one run.
///
/// Why out of process: the library is arbitrary user code. In a separate process a segfault, an
/// abort or an endless loop is observed (EOF, signal, timeout) and turned into a run failure that
/// names the seed, while the studio, the CLI and a study keep running; a guard inside our process
/// could not survive a wild write or a stuck thread. The cost is one socket round trip per tick for
/// the whole swarm (docs/performance.md).
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/random/random_stream.h"
#include "core/rm1/reference_model_1_2.h"
#include "core/util/expected.h"

namespace automode {

namespace wire {
class Writer;
}

/// What a U-Human design is: a shared library built against automode/controller.h.
struct ExternalController {
  std::string library;          ///< path of the .so
  double step_timeout_s = 2.0;  ///< a tick (all robots' step) that takes longer is a hang
  double load_timeout_s = 20.0; ///< loading the library and init() of every robot
};

/// Path of automode-controller-host: $AUTOMODE_CONTROLLER_HOST, else beside the running
/// executable, else the build tree's.
std::string controller_host_path();

class ControllerProcess {
 public:
  /// Starts the host, loads the library and creates `robots` controllers. Fails with a message
  /// naming the library when it has no entry point, another ABI version, or init fails.
  static Expected<std::unique_ptr<ControllerProcess>> start(const ExternalController& spec, int robots,
                                                            double control_step_s);
  ~ControllerProcess();
  ControllerProcess(const ControllerProcess&) = delete;
  ControllerProcess& operator=(const ControllerProcess&) = delete;

  /// The name the library gives its controller class.
  const std::string& name() const { return name_; }
  /// Start of a run: each robot's controller continues its CONTROL stream from these states.
  Expected<Status> reset(std::span<const std::array<uint64_t, 4>> control_states);
  /// One control step of the whole swarm; checks every speed (finite, within ±0.16 m/s).
  Expected<Status> step(int tick, std::span<const ReferenceModel12> rm, std::span<WheelCommand> commands);

 private:
  ControllerProcess(const ExternalController& spec, int robots, int fd, int pid);
  Expected<std::vector<unsigned char>> call(uint32_t op, const std::vector<unsigned char>& payload, double timeout_s,
                                            const std::string& what);
  std::string death_note();

  ExternalController spec_;
  int robots_;
  int fd_;
  int pid_;
  bool dead_ = false;
  bool reaped_ = false;
  std::string name_;
  std::vector<unsigned char> buffer_;
  std::unique_ptr<wire::Writer> request_;  ///< the step message, reused tick after tick
};

/// Loads the library once in a host and reports what is wrong with it, if anything (the CLI's
/// check before a batch of runs). Returns the controller's name.
Expected<std::string> check_controller_library(const ExternalController& spec);

}  // namespace automode
