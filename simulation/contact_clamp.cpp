#include "simulation/contact_clamp.h"

#include <algorithm>
#include <cmath>

#include "simulation/epuck_geometry.h"

namespace automode {

namespace {
constexpr double kR = epuck::kRadius;

Vec2 position(const Pose& p) { return {p.x, p.y}; }

// the statics a robot can reach within a tick; walls by their face, obstacles by their box
template <class F>
void for_each_near_static(const StaticGeometry& g, Vec2 p, double reach, F&& f) {
  const double a = g.arena().apothem();
  // well inside the inscribed circle no wall is within reach
  const double wall_free = a - kR - reach;
  const bool walls_far = wall_free > 0 && length_squared(p) < wall_free * wall_free;
  if (!walls_far) {
    for (int side = 0; side < StaticGeometry::kWallCount; ++side)
      if (a - dot(p, g.arena().normal(side)) - kR <= reach) f(g.boxes()[side]);
  }
  for (const StaticBox& b : g.obstacle_boxes())
    if (b.box.distance(p) - kR <= reach) f(b);
}
// removes up to `limit` of the tangential speed `along` (signed), Coulomb's bound on a contact
double friction_cut(double along, double limit) { return std::copysign(std::min(std::abs(along), limit), along); }
}  // namespace

double closest_on_box(const StaticBox& b, Vec2 p, Vec2* closest) {
  Vec2 d = p - b.box.center;
  Vec2 l{b.cos_yaw * d.x + b.sin_yaw * d.y, -b.sin_yaw * d.x + b.cos_yaw * d.y};
  Vec2 q{std::clamp(l.x, -b.box.size.x / 2, b.box.size.x / 2), std::clamp(l.y, -b.box.size.y / 2, b.box.size.y / 2)};
  Vec2 w{b.cos_yaw * q.x - b.sin_yaw * q.y, b.sin_yaw * q.x + b.cos_yaw * q.y};
  *closest = b.box.center + w;
  return length(l - q);
}

void clamp_velocities(const StaticGeometry& g, std::span<const Pose> poses, std::span<Vec2> v,
                      std::span<const ContactPair> pairs, double dt, int passes, const ContactModel& model) {
  const double reach = 2 * 0.16 * 1.3 * dt;  // fastest noised approach per tick, with margin
  const double r = model.radius;
  for (int pass = 0; pass < passes; ++pass) {
    bool changed = false;
    for (const ContactPair& c : pairs) {
      const Vec2 pi = position(poses[c.i]), pj = position(poses[c.j]);
      const Vec2 delta = pj - pi;
      const double d = length(delta);
      if (d <= 0) continue;
      const Vec2 n = delta * (1.0 / d);
      const double gap = d - 2 * r;
      const double ai = dot(v[c.i], n), aj = -dot(v[c.j], n);
      const double allowed = std::max(gap, 0.0) / dt;
      const double excess = ai + aj - allowed;
      if (excess <= 0) continue;
      // equal masses behind equal force-limited drives: the normal excess is shared equally, so a
      // robot driving into a stopped one pushes it at half its speed, as in ARGoS
      v[c.i] -= n * (excess / 2);
      v[c.j] += n * (excess / 2);
      // friction bounded by the normal impulse: the pair slides less, or sticks
      const Vec2 t{-n.y, n.x};
      const double cut = friction_cut(dot(v[c.i] - v[c.j], t), model.robot_friction * excess);
      v[c.i] -= t * (cut / 2);
      v[c.j] += t * (cut / 2);
      changed = true;
    }
    for (size_t i = 0; i < poses.size(); ++i) {
      const Vec2 p = position(poses[i]);
      for_each_near_static(g, p, reach, [&](const StaticBox& b) {
        Vec2 q;
        const double dist = closest_on_box(b, p, &q);
        if (dist <= 0) return;
        const Vec2 n = (q - p) * (1.0 / dist);
        const double approach = dot(v[i], n);
        const double allowed = std::max(dist - r, 0.0) / dt;
        if (approach > allowed) {
          const double excess = approach - allowed;
          v[i] -= n * excess;
          const Vec2 t{-n.y, n.x};
          v[i] -= t * friction_cut(dot(v[i], t), model.static_friction * excess);
          changed = true;
        }
      });
    }
    if (!changed) break;
  }
}

double predicted_overlap(const StaticGeometry& g, std::span<const Pose> poses, std::span<const Vec2> v,
                         std::span<const ContactPair> pairs, double dt, double r) {
  double worst = 0;
  for (const ContactPair& c : pairs) {
    const Vec2 pi = position(poses[c.i]) + v[c.i] * dt, pj = position(poses[c.j]) + v[c.j] * dt;
    worst = std::max(worst, 2 * r - length(pj - pi));
  }
  const double reach = 0.16 * 1.3 * dt;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Vec2 p = position(poses[i]) + v[i] * dt;
    for_each_near_static(g, p, reach, [&](const StaticBox& b) { worst = std::max(worst, r - b.box.distance(p)); });
  }
  return worst;
}

}  // namespace automode
