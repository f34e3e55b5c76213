#pragma once
/// What the arena view paints of one tick: a copy of a Simulation's visible state, taken on the
/// simulation's thread and handed to the GUI thread by value, so painting never touches a live run.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/pose.h"

namespace automode {
class Simulation;
}

namespace automode::views {

/// A received RAB packet, for the links overlay: the sender's 0-based index.
struct RabLink {
  int sender = 0;
};

struct RobotSnapshot {
  Pose pose;
  int state = 0;                      ///< active PFSM state (0 for networks and controllers)
  std::array<double, 8> proximity{};  ///< raw proximity readings in [0, 1], for the rays overlay
  std::vector<RabLink> links;         ///< packets received this tick
};

struct ArenaSnapshot {
  int tick = 0;          ///< ticks done (0 = the initial placement)
  int total_ticks = 0;
  double time_s = 0;
  double objective = 0;  ///< F if the run ended at this tick
  std::vector<std::string> objective_flags;  ///< flags F would carry (e.g. "major_failure")
  uint64_t seed = 0;
  std::vector<RobotSnapshot> robots;
};

/// Copies the visible state of `simulation` (call on the thread that steps it).
ArenaSnapshot take_snapshot(const Simulation& simulation, double tick_s);

}  // namespace automode::views
