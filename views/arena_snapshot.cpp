#include "views/arena_snapshot.h"

#include "simulation/simulation.h"

namespace automode::views {

ArenaSnapshot take_snapshot(const Simulation& simulation, double tick_s) {
  ArenaSnapshot s;
  s.tick = simulation.tick();
  s.total_ticks = simulation.total_ticks();
  s.time_s = simulation.tick() * tick_s;
  ObjectiveResult f = simulation.objective_now();
  s.objective = f.value;
  s.objective_flags = std::move(f.flags);
  s.seed = simulation.seed();
  const std::span<const Pose> poses = simulation.poses();
  const std::span<const int> states = simulation.states();
  const int n = static_cast<int>(poses.size());
  s.robots.resize(poses.size());
  for (int i = 0; i < n; ++i) {
    RobotSnapshot& r = s.robots[static_cast<size_t>(i)];
    r.pose = poses[static_cast<size_t>(i)];
    r.state = static_cast<size_t>(i) < states.size() ? states[static_cast<size_t>(i)] : 0;
    const RawReadings& raw = simulation.readings(i);
    const ReferenceModel12& rm = simulation.processing(i);
    r.proximity = raw.proximity;
    r.readings.recorded = true;
    r.readings.light = raw.light;
    r.readings.ground = raw.ground;
    r.readings.ground_decision = rm.ground();
    r.readings.neighbours = rm.neighbours();
    r.readings.attraction = rm.rab_vector(1.0);
    r.readings.wheels = simulation.command(i);
    // senders are ids 1..N in the RAB layer; the snapshot indexes robots from 0
    for (const RabPacket& p : rm.current_packets())
      if (p.sender >= 1 && p.sender <= n) r.links.push_back({p.sender - 1});
  }
  return s;
}

}  // namespace automode::views
