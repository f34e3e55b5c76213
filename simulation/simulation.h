#pragma once
/// The mutable state of one run and its tick (robot-model.md §3): act → physics → media →
/// sense + control → observe. Reads a World and a Design it does not own; one run per thread.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/fsm/pfsm_executor.h"
#include "core/random/random_stream.h"
#include "core/rm1/reference_model_1_2.h"
#include "core/util/expected.h"
#include "simulation/contact_clamp.h"
#include "simulation/design.h"
#include "simulation/penetration_stats.h"
#include "simulation/physics_world.h"
#include "simulation/simulation_options.h"
#include "simulation/world.h"

namespace automode {

/// Per-robot random streams (robot-model.md §12).
struct RobotStreams {
  RandomStream wheels, prox, light, ground, rab_loss, rab_noise, control, evo_ground;
  RobotStreams(uint64_t seed, uint64_t robot_index);
};

class Simulation {
 public:
  /// Places the swarm from the seed; fails if placement fails.
  static Expected<std::unique_ptr<Simulation>> create(const World& world, const Design& design, uint64_t seed,
                                                      const SimulationOptions& options = {});

  /// Runs one tick; returns false once the task's T ticks are done or the run has failed.
  bool step();
  /// Why the run stopped early (a U-Human controller crashed, hung or gave a bad speed); empty if not.
  const std::string& failure() const { return failure_; }
  /// Ticks done so far (0 before the first step).
  int tick() const { return tick_; }
  int total_ticks() const { return total_ticks_; }
  uint64_t seed() const { return seed_; }

  std::span<const Pose> poses() const { return poses_; }
  /// current PFSM state per robot (0 for networks)
  std::span<const int> states() const { return states_; }
  const ReferenceModel12& processing(int robot) const { return rm_[robot]; }
  /// this tick's raw readings; a sensor the controller did not read this tick keeps an older value
  /// unless SimulationOptions::sense_unread
  const RawReadings& readings(int robot) const { return readings_[robot]; }
  WheelCommand command(int robot) const { return commands_[robot]; }
  /// hash of every pose and state so far: a fingerprint for determinism tests
  uint64_t state_hash() const { return hash_; }
  const PenetrationStats penetration() const { return penetration_.summary(); }
  int box2d_steps() const { return physics_->box2d_steps(); }
  ObjectiveResult finish_objective() { return measure_->finish(); }
  /// F if the run ended now (after tick()), for live display
  ObjectiveResult objective_now() const { return measure_->current(); }
  /// proximity ray directions cast, in the robot frame (labelled angles, or ARGoS's ring)
  const std::array<double, 8>& proximity_ray_angles() const { return ray_angle_; }

 private:
  Simulation(const World& world, const Design& design, uint64_t seed, const SimulationOptions& options,
             std::vector<Pose> poses);
  void act_and_move();
  void media();
  void sense_and_control();
  void observe();
  void sense(int i);
  void sense_proximity(int i);
  void sense_light(int i);
  void sense_ground(int i);
  double static_overlap(int i) const;
  void warm_up(const Design& controller, int ticks);
  void restart_controllers(const Design& controller);
  unsigned needs_of(const Design& controller) const;

  const World& world_;
  const Design& design_;
  const Design* controller_;  ///< design_, or the warm-up design during the pre-run
  SimulationOptions options_;
  uint64_t seed_;
  int n_;
  int tick_ = 0;
  int total_ticks_;
  double dt_;

  std::vector<Pose> poses_;
  std::vector<int> states_;
  std::vector<RobotStreams> streams_;
  /// per-robot, per-run draws of the perturbation (all exactly 1 or 0 in the design model)
  struct RobotDraws {
    double wheel_gain[2] = {1, 1};
    std::array<double, 8> prox_gain{};
    double rab_bias_cm = 0;
    bool zero_stays_zero = false;  ///< a (±0, ±0) command stays (±0, ±0) through the wheel noise
  };
  std::vector<RobotDraws> draws_;
  std::array<double, 8> ray_angle_{}, ray_c_{}, ray_s_{};
  double rab_loss_ = 0;
  double prox_noise_ = 0, light_noise_ = 0, ground_noise_ = 0;
  std::vector<ReferenceModel12> rm_;
  std::vector<PfsmExecutor> executors_;
  std::vector<WheelCommand> commands_;
  // sensors nobody reads are not computed; their streams still advance while a later tick of the
  // run may read them, so every reading that is taken is the one a full sensing would give
  unsigned phase_needs_ = 0;   ///< SensorNeed bits the current controller may read
  unsigned future_needs_ = 0;  ///< ... this or any later phase of the run may read
  std::vector<unsigned> needs_;  ///< per robot, what its controller reads this tick
  std::vector<RawReadings> readings_;
  std::vector<std::vector<RabPacket>> packets_;
  std::vector<std::vector<int>> close_;  ///< robots within proximity reach, per robot
  std::vector<std::vector<int>> shade_;  ///< robots near enough to occlude a light, per robot
  std::vector<double> x_, y_;            ///< positions as arrays, for the pair loops
  double shade_reach_ = 0;               ///< farthest distance at which a robot can occlude a light
  std::vector<ContactPair> contact_pairs_;
  std::vector<Vec2> heading_;  ///< u(θ) of every robot at its current pose
  std::vector<Vec2> velocity_;
  std::vector<double> omega_;
  ContactModel contact_;
  std::unique_ptr<PhysicsWorld> physics_;
  std::unique_ptr<ObjectiveMeasure> measure_;
  PenetrationMonitor penetration_;
  double tick_max_robot_robot_ = 0;
  uint64_t hash_ = 1469598103934665603ULL;
  std::unique_ptr<ControllerProcess> process_;  ///< the U-Human controller's host, for External designs
  std::string failure_;
};

}  // namespace automode
