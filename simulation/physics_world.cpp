#include "simulation/physics_world.h"

#include <box2d/box2d.h>

#include "simulation/epuck_geometry.h"

namespace automode {

namespace {
constexpr double k = PhysicsWorld::kScale;
b2Vec2 to_b2(Vec2 v) { return b2Vec2(static_cast<float>(v.x * k), static_cast<float>(v.y * k)); }
}  // namespace

PhysicsWorld::PhysicsWorld(const StaticGeometry& geometry, std::span<const Pose> poses, double contact_radius,
                           int velocity_iterations, int position_iterations)
    : world_(std::make_unique<b2World>(b2Vec2(0, 0))),
      velocity_iterations_(velocity_iterations),
      position_iterations_(position_iterations) {
  world_->SetAllowSleeping(false);
  // fixed creation order: walls, obstacles, robots by index
  b2BodyDef static_def;
  b2Body* statics = world_->CreateBody(&static_def);
  for (const StaticBox& b : geometry.boxes()) {
    b2PolygonShape shape;
    shape.SetAsBox(static_cast<float>(b.box.size.x / 2 * k), static_cast<float>(b.box.size.y / 2 * k),
                   to_b2(b.box.center), static_cast<float>(b.box.yaw));
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = static_cast<float>(epuck::kFriction);
    fd.restitution = 0;
    statics->CreateFixture(&fd);
  }
  const double r = contact_radius * k;
  const double area = std::numbers::pi * r * r;  // the mass stays the e-puck's
  for (const Pose& p : poses) {
    b2BodyDef bd;
    bd.type = b2_dynamicBody;
    bd.position = to_b2({p.x, p.y});
    bd.angle = static_cast<float>(p.theta);
    bd.linearDamping = 0;
    bd.angularDamping = 0;
    b2Body* body = world_->CreateBody(&bd);
    b2CircleShape circle;
    circle.m_radius = static_cast<float>(r);
    b2FixtureDef fd;
    fd.shape = &circle;
    fd.density = static_cast<float>(epuck::kMass / area);
    fd.friction = static_cast<float>(epuck::kFriction);
    fd.restitution = 0;
    body->CreateFixture(&fd);
    robots_.push_back(body);
  }
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::step_box2d(std::span<Pose> poses, std::span<const Vec2> velocity, std::span<const double> omega,
                              double dt) {
  // bodies are synchronised from the run's poses, which kinematic ticks have advanced meanwhile
  for (size_t i = 0; i < robots_.size(); ++i) {
    b2Body* b = robots_[i];
    b->SetTransform(to_b2({poses[i].x, poses[i].y}), static_cast<float>(poses[i].theta));
    b->SetLinearVelocity(to_b2(velocity[i]));
    b->SetAngularVelocity(static_cast<float>(omega[i]));
  }
  world_->Step(static_cast<float>(dt), velocity_iterations_, position_iterations_);
  ++box2d_steps_;
  for (size_t i = 0; i < robots_.size(); ++i) {
    const b2Vec2 p = robots_[i]->GetPosition();
    poses[i].x = p.x / k;
    poses[i].y = p.y / k;
    poses[i].theta = robots_[i]->GetAngle();
  }
}

}  // namespace automode
