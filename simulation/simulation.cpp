#include "simulation/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/modules/sensor_needs.h"
#include "simulation/epuck_geometry.h"
#include "simulation/placement.h"
#include "simulation/sensor_models.h"

namespace automode {

namespace {
constexpr double kR = epuck::kRadius;
// pairs closer than this may touch within the next tick (two robots at 0.16 m/s, noise margin)
constexpr double kContactReach = 2 * kR + 2 * 0.16 * 1.3 * 0.1;
constexpr double kCloseReach = epuck::kProxReach + kR;
// |N(0,1)| from RandomStream::normal never exceeds sqrt(−2 ln 2^−53) = 8.572
constexpr double kMaxNormal = 8.6;
constexpr unsigned kNeedPackets = kNeedNeighbours | kNeedRabVector;

Vec2 position(const Pose& p) { return {p.x, p.y}; }

double clip01(double v) { return std::clamp(v, 0.0, 1.0); }

// squared distance from c to the segment a–b
double point_segment_distance_squared(Vec2 c, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = length_squared(ab);
  double t = l2 > 0 ? dot(c - a, ab) / l2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return length_squared(c - (a + ab * t));
}

uint64_t mix(uint64_t h, uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}
uint64_t bits(double d) {
  uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}
}  // namespace

RobotStreams::RobotStreams(uint64_t seed, uint64_t i)
    : wheels(seed, StreamKind::Wheels, i),
      prox(seed, StreamKind::Prox, i),
      light(seed, StreamKind::Light, i),
      ground(seed, StreamKind::Ground, i),
      rab_loss(seed, StreamKind::RabLoss, i),
      rab_noise(seed, StreamKind::RabNoise, i),
      control(seed, StreamKind::Control, i),
      evo_ground(seed, StreamKind::EvoGround, i) {}

Expected<std::unique_ptr<Simulation>> Simulation::create(const World& world, const Design& design, uint64_t seed,
                                                         const SimulationOptions& options) {
  if (!options.initial_poses.empty()) {
    if (static_cast<int>(options.initial_poses.size()) != world.task.robot_count)
      return Error{"initial poses: expected " + std::to_string(world.task.robot_count) + " robots, got " +
                   std::to_string(options.initial_poses.size())};
  }
  const ModelPerturbation& perturbation = options.perturbation;
  if (perturbation.warmup_ticks > 0 && !perturbation.warmup_design)
    return Error{"pre-run of " + std::to_string(perturbation.warmup_ticks) + " ticks without a pre-run design"};
  std::unique_ptr<Simulation> sim;
  if (!options.initial_poses.empty()) {
    sim.reset(new Simulation(world, design, seed, options, options.initial_poses));
  } else {
    RandomStream placement(seed, StreamKind::Placement, 0);
    auto poses = place_robots(world.geometry, world.task.robot_count, placement);
    if (!poses) return poses.error();
    sim.reset(new Simulation(world, design, seed, options, std::move(*poses)));
  }
  if (design.kind == Design::Kind::External) {
    auto process = ControllerProcess::start(*design.external, sim->n_, sim->dt_);
    if (!process) return process.error();
    sim->process_ = std::move(*process);
    sim->restart_controllers(design);
  }
  if (perturbation.warmup_ticks > 0) sim->warm_up(*perturbation.warmup_design, perturbation.warmup_ticks);
  if (!sim->failure_.empty()) return Error{sim->failure_};
  return sim;
}

Simulation::Simulation(const World& world, const Design& design, uint64_t seed, const SimulationOptions& options,
                       std::vector<Pose> poses)
    : world_(world),
      design_(design),
      controller_(&design),
      options_(options),
      seed_(seed),
      n_(static_cast<int>(poses.size())),
      total_ticks_(world.task.ticks()),
      dt_(world.task.tick_s),
      poses_(std::move(poses)) {
  states_.assign(n_, 0);
  streams_.reserve(n_);
  for (int i = 0; i < n_; ++i) streams_.emplace_back(seed, static_cast<uint64_t>(i + 1));
  // the perturbation's per-robot parameters, always drawn in this order from PSEUDO so that each
  // one is the same whichever others are on; U(a, a) = a exactly, so the design model is untouched
  const ModelPerturbation& pert = options.perturbation;
  draws_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    RandomStream pseudo(seed, StreamKind::Pseudo, static_cast<uint64_t>(i + 1));
    RobotDraws& d = draws_[i];
    for (double& g : d.wheel_gain) g = pseudo.uniform(pert.wheel_gain_min, pert.wheel_gain_max);
    for (double& g : d.prox_gain) g = pseudo.uniform(pert.proximity_gain_min, pert.proximity_gain_max);
    d.rab_bias_cm = pseudo.uniform(pert.rab_range_bias_min_cm, pert.rab_range_bias_max_cm);
    // ±0 × a non-negative factor is the same ±0, and 1 + σ·n > 0 when σ·|n|max < 1
    d.zero_stays_zero = !std::signbit(d.wheel_gain[0]) && !std::signbit(d.wheel_gain[1]) &&
                        std::abs(options.wheel_noise_sd) * kMaxNormal < 1;
  }
  const SensorDirections& labelled = sensor_directions();
  for (int k = 0; k < 8; ++k) {
    if (pert.proximity_cast_angles) {
      ray_angle_[k] = wrap_signed((11.25 + 45.0 * k) * std::numbers::pi / 180.0);
      ray_c_[k] = std::cos(ray_angle_[k]);
      ray_s_[k] = std::sin(ray_angle_[k]);
    } else {
      ray_angle_[k] = kSensorAngles[k];
      ray_c_[k] = labelled.c[k];
      ray_s_[k] = labelled.s[k];
    }
  }
  rab_loss_ = pert.rab_loss_probability.value_or(world.task.rab.loss_probability);
  prox_noise_ = pert.proximity_noise.value_or(options.sensor_noise);
  light_noise_ = pert.light_noise.value_or(options.sensor_noise);
  ground_noise_ = pert.ground_noise.value_or(options.sensor_noise);
  rm_.resize(n_);
  executors_.resize(n_);
  restart_controllers(design);
  readings_.assign(n_, {});
  packets_.resize(n_);
  close_.resize(n_);
  shade_.resize(n_);
  x_.resize(n_);
  y_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    packets_[i].reserve(n_);
    close_[i].reserve(n_);
    shade_[i].reserve(n_);
  }
  // a robot occludes a light only where the ray is still below its top, near the sensing robot
  for (const LightSource& l : world.task.lights) {
    const double farthest = length(Vec2{l.x, l.y}) + world.geometry.arena().circumradius();
    const double reach = l.z > epuck::kHeight ? epuck::kHeight / l.z * farthest + kR : farthest + kR;
    shade_reach_ = std::max(shade_reach_, reach);
  }
  contact_pairs_.reserve(static_cast<size_t>(n_) * (n_ - 1) / 2);
  velocity_.assign(n_, {});
  heading_.resize(n_);
  for (int i = 0; i < n_; ++i) heading_[i] = unit(poses_[i].theta);
  omega_.assign(n_, 0);
  contact_ = {epuck::kRadius - options.contact_overlap_m / 2, options.robot_friction, options.static_friction};
  physics_ = std::make_unique<PhysicsWorld>(world.geometry, poses_, contact_.radius, options.velocity_iterations,
                                            options.position_iterations);
  measure_ = world.task.objective.definition->start(n_, total_ticks_);
  penetration_.reset(total_ticks_);
  // tick 1 commands are zero, so its act phase needs no contact pairs
}

unsigned Simulation::needs_of(const Design& controller) const {
  if (options_.sense_unread || controller.kind != Design::Kind::Fsm) return kNeedAll;
  return controller.compiled.needs;
}

void Simulation::restart_controllers(const Design& controller) {
  controller_ = &controller;
  phase_needs_ = needs_of(controller);
  // a pre-run is always followed by the design
  future_needs_ = phase_needs_ | (&controller == &design_ ? 0u : needs_of(design_));
  needs_.assign(n_, phase_needs_);
  for (int i = 0; i < n_; ++i) rm_[i].reset(static_cast<uint8_t>(i + 1));
  if (controller.kind == Design::Kind::Fsm)
    for (auto& e : executors_) e.reset(&controller.compiled);
  commands_.assign(n_, {});
  states_.assign(n_, 0);
  if (controller.kind == Design::Kind::External && process_) {
    // the controller continues each robot's CONTROL stream from where the simulation has it
    std::vector<std::array<uint64_t, 4>> states;
    for (const RobotStreams& s : streams_) states.push_back(s.control.state());
    auto reset = process_->reset(states);
    if (!reset) failure_ = reset.error().message;
  }
}

void Simulation::warm_up(const Design& controller, int ticks) {
  // the world runs on (streams continue), but nothing is observed: no objective, hash or penetration
  restart_controllers(controller);
  for (int k = 0; k < ticks; ++k) {
    act_and_move();
    media();
    sense_and_control();
  }
  // the design starts as at the start of any run: fresh RM1.2 layers, initial states, zero command
  restart_controllers(design_);
}

bool Simulation::step() {
  if (tick_ >= total_ticks_ || !failure_.empty()) return false;
  ++tick_;
  act_and_move();
  media();
  sense_and_control();
  observe();
  return tick_ < total_ticks_ && failure_.empty();
}

void Simulation::act_and_move() {
  for (int i = 0; i < n_; ++i) {
    RandomStream& rng = streams_[i].wheels;
    double l = std::clamp(commands_[i].left, -kMaxWheelSpeed, kMaxWheelSpeed);
    double r = std::clamp(commands_[i].right, -kMaxWheelSpeed, kMaxWheelSpeed);
    if (l == 0 && r == 0 && draws_[i].zero_stays_zero) {
      rng.discard(4);  // the two normals (2 uniforms each), without their log and cos
    } else {
      const double nl = rng.normal(), nr = rng.normal();  // drawn every tick, so streams stay aligned
      l *= draws_[i].wheel_gain[0] * (1 + options_.wheel_noise_sd * nl);
      r *= draws_[i].wheel_gain[1] * (1 + options_.wheel_noise_sd * nr);
    }
    const double v = (l + r) / 2;
    omega_[i] = (r - l) / epuck::kWheelDistance;
    velocity_[i] = heading_[i] * v;
  }
  const StaticGeometry& g = world_.geometry;
  clamp_velocities(g, poses_, velocity_, contact_pairs_, dt_, options_.clamp_passes, contact_);
  if (predicted_overlap(g, poses_, velocity_, contact_pairs_, dt_, contact_.radius) > options_.box2d_overlap_threshold) {
    physics_->step_box2d(poses_, velocity_, omega_, dt_);
  } else {
    // no contact to resolve: Box2D would only integrate, x += v·dt, θ += ω·dt
    for (int i = 0; i < n_; ++i) {
      poses_[i].x += velocity_[i].x * dt_;
      poses_[i].y += velocity_[i].y * dt_;
      poses_[i].theta += omega_[i] * dt_;
    }
  }
  for (int i = 0; i < n_; ++i) {
    poses_[i].theta = wrap_signed(poses_[i].theta);
    heading_[i] = unit(poses_[i].theta);
  }
}

void Simulation::media() {
  const double range = world_.task.rab.range_m;
  const double loss = rab_loss_;
  const double far = std::max(range, kCloseReach);
  const ModelPerturbation& pert = options_.perturbation;
  const bool noisy = options_.rab_range_noise_cm > 0 || options_.rab_bearing_noise_rad > 0 ||
                     pert.rab_range_bias_min_cm != 0 || pert.rab_range_bias_max_cm != 0;
  // a noised range is a gap the receiver estimates: never below 0 cm (keeps 1 + range ≥ 1 in RM1.2)
  auto perturb = [&](RabPacket& p, int receiver) {
    RandomStream& rng = streams_[receiver].rab_noise;
    p.range_cm = std::max(0.0, p.range_cm + draws_[receiver].rab_bias_cm + options_.rab_range_noise_cm * rng.normal());
    p.bearing = wrap_signed(p.bearing + options_.rab_bearing_noise_rad * rng.normal());
  };
  const bool rab_read = (future_needs_ & kNeedPackets) != 0;
  const bool per_state = controller_->kind == Design::Kind::Fsm && !options_.sense_unread;
  const unsigned history = phase_needs_ & kNeedsWithHistory;
  for (int i = 0; i < n_; ++i) {
    needs_[i] = per_state ? executors_[i].needs() | history : kNeedAll;
    packets_[i].clear();
    close_[i].clear();
    shade_[i].clear();
    x_[i] = poses_[i].x;
    y_[i] = poses_[i].y;
  }
  const unsigned* const need = needs_.data();
  const unsigned delivered = noisy ? kNeedPackets : 0u;  // every delivery draws RAB noise
  const bool shade_lists = shade_reach_ <= far;
  contact_pairs_.clear();
  tick_max_robot_robot_ = 0;
  for (int i = 0; i < n_; ++i) {
    const Vec2 pi{x_[i], y_[i]};
    for (int j = i + 1; j < n_; ++j) {
      const Vec2 pj{x_[j], y_[j]};
      const Vec2 delta = pj - pi;
      const double d2 = length_squared(delta);
      if (d2 > far * far) continue;
      const double d = std::sqrt(d2);
      tick_max_robot_robot_ = std::max(tick_max_robot_robot_, 2 * kR - d);
      if (d < kContactReach) contact_pairs_.push_back({i, j});
      if (d < kCloseReach) {
        close_[i].push_back(j);
        close_[j].push_back(i);
      }
      if (shade_lists && d < shade_reach_) {
        shade_[i].push_back(j);
        shade_[j].push_back(i);
      }
      if (d > range || !rab_read) continue;
      // one loss draw per in-range (sender, receiver) pair, in sender-id order per receiver
      bool to_j = !(streams_[j].rab_loss.uniform() < loss);
      bool to_i = !(streams_[i].rab_loss.uniform() < loss);
      // a packet its receiver does not read this tick is not built (unless noise draws depend on it)
      to_j = to_j && ((need[j] | delivered) & kNeedPackets);
      to_i = to_i && ((need[i] | delivered) & kNeedPackets);
      if (!to_i && !to_j) continue;
      bool blocked = world_.geometry.blocks_horizontal(pi, pj, epuck::kRabHeight);
      const double lo_x = std::min(pi.x, pj.x) - kR, hi_x = std::max(pi.x, pj.x) + kR;
      const double lo_y = std::min(pi.y, pj.y) - kR, hi_y = std::max(pi.y, pj.y) + kR;
      for (int k = 0; k < n_ && !blocked; ++k) {
        // the box test first: it rejects nearly every robot, the pair's own two included
        if (x_[k] < lo_x || x_[k] > hi_x || y_[k] < lo_y || y_[k] > hi_y) continue;
        if (k == i || k == j) continue;
        if (point_segment_distance_squared({x_[k], y_[k]}, pi, pj) < kR * kR) blocked = true;
      }
      if (blocked) continue;
      const double range_cm = 100 * d - 7;
      const double heading = angle_of(delta);
      if (to_j) {
        RabPacket p{static_cast<uint8_t>(i + 1), range_cm, wrap_signed(heading + std::numbers::pi - poses_[j].theta)};
        if (noisy) perturb(p, j);
        packets_[j].push_back(p);
      }
      if (to_i) {
        RabPacket p{static_cast<uint8_t>(j + 1), range_cm, wrap_signed(heading - poses_[i].theta)};
        if (noisy) perturb(p, i);
        packets_[i].push_back(p);
      }
    }
  }
}

void Simulation::sense_proximity(int i) {
  const Vec2 c = position(poses_[i]);
  const double ct = heading_[i].x, st = heading_[i].y;
  const std::array<double, 8>& ray_c = ray_c_;
  const std::array<double, 8>& ray_s = ray_s_;
  std::array<double, 8> d;
  d.fill(epuck::kProxRayLength + 1);
  // neighbours: in the robot frame each ray k runs along u_k from 0.036 to 0.086 m. A ray that
  // starts inside a body does not see it (ARGoS's Chipmunk queries; docs/decisions.md)
  constexpr double r2 = kR * kR;
  for (int j : close_[i]) {
    const Vec2 m = position(poses_[j]) - c;
    const double mx = ct * m.x + st * m.y, my = -st * m.x + ct * m.y;
    for (int k = 0; k < 8; ++k) {
      const double along = ray_c[k] * mx + ray_s[k] * my;
      const double perp = ray_c[k] * my - ray_s[k] * mx;
      if (perp * perp >= r2) continue;
      const double half = std::sqrt(r2 - perp * perp);
      const double exit = along + half - epuck::kProxRingRadius;
      if (exit < 0) continue;
      const double entry = along - half - epuck::kProxRingRadius;
      if (entry < 0) continue;  // origin inside the neighbour: no hit, as Chipmunk's segment query
      d[k] = std::min(d[k], entry);
    }
  }
  // walls: the first wall hit from inside is where the ray leaves the dodecagon
  const Dodecagon& arena = world_.geometry.arena();
  const double wall_free = arena.apothem() - epuck::kProxReach;
  if (length_squared(c) >= wall_free * wall_free) {
    int sides[12];
    int side_count = 0;
    for (int side = 0; side < 12; ++side)
      if (arena.apothem() - dot(c, arena.normal(side)) < epuck::kProxReach) sides[side_count++] = side;
    for (int k = 0; k < 8 && side_count > 0; ++k) {
      const Vec2 dir = rotate({ray_c[k], ray_s[k]}, ct, st);
      const Vec2 origin = c + dir * epuck::kProxRingRadius;
      for (int q = 0; q < side_count; ++q) {
        const Vec2 n = arena.normal(sides[q]);
        const double dn = dot(dir, n);
        if (dn <= 0) continue;
        const double t = (arena.apothem() - dot(origin, n)) / dn;
        if (t < 0) continue;  // origin inside the wall: no hit
        d[k] = std::min(d[k], t);
      }
    }
  }
  // obstacles within reach, by their exact boxes
  for (const StaticBox& box : world_.geometry.obstacle_boxes()) {
    if (box.box.distance(c) >= epuck::kProxReach) continue;
    for (int k = 0; k < 8; ++k) {
      const Vec2 dir = rotate({ray_c[k], ray_s[k]}, ct, st);
      const Vec2 origin = c + dir * epuck::kProxRingRadius;
      if (box.box.distance(origin) <= 0) continue;  // origin inside the obstacle: no hit
      const double t = ray_hits_box(box, origin, dir, epuck::kProxRayLength);
      if (t >= 0) d[k] = std::min(d[k], t);
    }
  }
  const double nu = prox_noise_;
  RandomStream& rng = streams_[i].prox;
  const std::array<double, 8>& gain = draws_[i].prox_gain;
  for (int k = 0; k < 8; ++k)
    readings_[i].proximity[k] = clip01(gain[k] * proximity_response(d[k]) + nu * (2 * rng.uniform() - 1));
}

void Simulation::sense_light(int i) {
  const Pose& pose = poses_[i];
  const Vec2 c = position(pose);
  std::array<double, 8> values{};
  for (const LightSource& light : world_.task.lights) {
    const Vec2 lxy{light.x, light.y};
    bool blocked = world_.geometry.blocks_light(c, lxy, light.z);
    if (!blocked && options_.light_occluded_by_robots) {
      const Vec2 seg = lxy - c;
      const double seg_len = length(seg);
      const Vec2 dir = seg_len > 0 ? seg * (1.0 / seg_len) : Vec2{1, 0};
      // a robot blocks only if the ray enters it below its top: near the start of the segment
      const double reach = light.z > 0 ? epuck::kHeight / light.z * seg_len + kR : seg_len + kR;
      auto occludes = [&](int k) {
        const Vec2 m = position(poses_[k]) - c;
        if (length_squared(m) > reach * reach || dot(m, dir) < -kR) return false;
        const double t = ray_hits_circle(c, dir, position(poses_[k]), kR);
        // entered within the segment, below the robot's top
        return t >= 0 && t <= seg_len && seg_len > 0 && (t / seg_len) * light.z < epuck::kHeight;
      };
      if (shade_reach_ <= std::max(world_.task.rab.range_m, kCloseReach)) {
        for (int k : shade_[i])
          if (occludes(k)) { blocked = true; break; }
      } else {
        for (int k = 0; k < n_ && !blocked; ++k)
          if (k != i && occludes(k)) blocked = true;
      }
    }
    if (blocked) continue;
    const Vec2 seg = lxy - c;
    const double distance = std::sqrt(length_squared(seg) + light.z * light.z);
    const double f = light_factor(distance, light.intensity * options_.perturbation.light_intensity_factor);
    if (f > 0) add_light_contribution(values, wrap_signed(angle_of(seg) - pose.theta), f);
  }
  const double nu = light_noise_;
  RandomStream& rng = streams_[i].light;
  for (int k = 0; k < 8; ++k) readings_[i].light[k] = clip01(values[k] + nu * (2 * rng.uniform() - 1));
}

void Simulation::sense_ground(int i) {
  const Pose& pose = poses_[i];
  const double c = heading_[i].x, s = heading_[i].y;
  const double offsets[3] = {epuck::kGroundSensorY, 0.0, -epuck::kGroundSensorY};
  const double nu = ground_noise_;
  const std::optional<double>& gray = options_.perturbation.ground_gray;
  RandomStream& rng = streams_[i].ground;
  for (int k = 0; k < 3; ++k) {
    const Vec2 local{epuck::kGroundSensorX, offsets[k]};
    const Vec2 p = position(pose) + rotate(local, c, s);
    double luminance = world_.geometry.floor_luminance(p);
    if (gray && luminance == kLuminanceGray) luminance = *gray;
    readings_[i].ground[k] = clip01(luminance + nu * (2 * rng.uniform() - 1));
  }
}

void Simulation::sense(int i) {
  const unsigned m = needs_[i];
  // an unread sensor's noise draws are dropped while a later tick may read its stream
  if (m & kNeedProximity) sense_proximity(i);
  else if (future_needs_ & kNeedProximity) streams_[i].prox.discard(8);
  if (m & kNeedLight) sense_light(i);
  else if (future_needs_ & kNeedLight) streams_[i].light.discard(8);
  if (m & kNeedGround) sense_ground(i);
  else if (future_needs_ & kNeedGround) streams_[i].ground.discard(3);
  readings_[i].packets = packets_[i];
  rm_[i].update(readings_[i]);
}

void Simulation::sense_and_control() {
  if (controller_->kind == Design::Kind::External) {
    // the whole swarm in one round trip to the controller's process
    for (int i = 0; i < n_; ++i) sense(i);
    if (!failure_.empty() || !process_) return;
    auto done = process_->step(tick_, rm_, commands_);
    if (!done) {
      failure_ = done.error().message;
      commands_.assign(n_, {});
    }
    return;
  }
  for (int i = 0; i < n_; ++i) {
    sense(i);
    switch (controller_->kind) {
      case Design::Kind::Fsm:
        commands_[i] = executors_[i].step(rm_[i], streams_[i].control);
        states_[i] = executors_[i].state();
        break;
      case Design::Kind::Network:
        commands_[i] = evostick_outputs(controller_->weights, evostick_inputs(rm_[i], streams_[i].evo_ground));
        break;
      case Design::Kind::Function: commands_[i] = (*controller_->function)(i, rm_[i], streams_[i].control); break;
      case Design::Kind::External: break;  // handled above
    }
  }
}

double Simulation::static_overlap(int i) const {
  const Vec2 c = position(poses_[i]);
  const double wall_free = world_.geometry.arena().apothem() - kR;
  if (world_.task.obstacles.empty() && length_squared(c) < wall_free * wall_free) return 0;
  return std::max(0.0, kR - world_.geometry.static_distance(c));
}

void Simulation::observe() {
  double worst_static = 0;
  for (int i = 0; i < n_; ++i) worst_static = std::max(worst_static, static_overlap(i));
  penetration_.record_tick(std::max(0.0, tick_max_robot_robot_), worst_static);
  measure_->observe(tick_, poses_);
  for (int i = 0; i < n_; ++i) {
    hash_ = mix(hash_, bits(poses_[i].x));
    hash_ = mix(hash_, bits(poses_[i].y));
    hash_ = mix(hash_, bits(poses_[i].theta));
    hash_ = mix(hash_, static_cast<uint64_t>(states_[i]));
  }
}

}  // namespace automode
