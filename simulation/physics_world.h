#pragma once
/// The Box2D 2.4.1 world of one run (robot-model.md §11): walls and obstacles as static boxes,
/// robots as velocity-driven circles, 10 Box2D units per metre. Box2D is stepped only on ticks
/// where the speculative clamp leaves a contact to resolve; other ticks integrate kinematically.
#include <memory>
#include <span>
#include <vector>

#include "core/geometry/pose.h"
#include "core/geometry/vec2.h"
#include "simulation/static_geometry.h"

class b2World;
class b2Body;

namespace automode {

class PhysicsWorld {
 public:
  static constexpr double kScale = 10.0;  ///< Box2D units per metre

  /// Robots are circles of `contact_radius` (the body's radius less half the contact overlap).
  PhysicsWorld(const StaticGeometry& geometry, std::span<const Pose> poses, double contact_radius,
               int velocity_iterations, int position_iterations);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Advances by dt with the given world-frame linear and angular velocities, updating poses.
  void step_box2d(std::span<Pose> poses, std::span<const Vec2> velocity, std::span<const double> omega, double dt);
  int box2d_steps() const { return box2d_steps_; }

 private:
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> robots_;
  int velocity_iterations_;
  int position_iterations_;
  int box2d_steps_ = 0;
};

}  // namespace automode
