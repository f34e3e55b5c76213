#pragma once
/// What the arena view paints of one tick: a copy of a Simulation's visible state, taken on the
/// simulation's thread and handed to the GUI thread by value, so painting never touches a live run.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/pose.h"
#include "core/geometry/vec2.h"
#include "core/rm1/rm1_io.h"

namespace automode {
class Simulation;
}

namespace automode::views {

/// A received RAB packet, for the links overlay: the sender's 0-based index.
struct RabLink {
  int sender = 0;
};

/// What the robot inspector shows besides the proximity readings. Copied only when a snapshot is
/// taken (a few hundred bytes per robot), never per tick; a snapshot rebuilt from the history
/// (a scrubbed tick) has none, and says so with `recorded`.
struct RobotReadings {
  bool recorded = false;
  std::array<double, 8> light{};   ///< raw light readings in [0, 1]
  std::array<double, 3> ground{};  ///< raw ground readings: left, centre, right
  double ground_decision = 0.5;    ///< RM1.2's ground: 0 black, 0.5 grey, 1 white
  int neighbours = 0;              ///< distinct senders heard this tick (RM1.2's n)
  Vec2 attraction;                 ///< RM1.2's RAB vector at α = 1, robot frame (attraction = α · this)
  WheelCommand wheels;             ///< the wheel speeds commanded this tick, m/s
};

struct RobotSnapshot {
  Pose pose;
  int state = 0;                      ///< active PFSM state (0 for networks and controllers)
  std::array<double, 8> proximity{};  ///< raw proximity readings in [0, 1], for the rays overlay
  std::vector<RabLink> links;         ///< packets received this tick
  RobotReadings readings;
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
