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
                      std::span<const ContactPair> pairs, double dt, int passes) {
  const double reach = 2 * 0.16 * 1.3 * dt;  // fastest noised approach per tick, with margin
  for (int pass = 0; pass < passes; ++pass) {
    bool changed = false;
    for (const ContactPair& c : pairs) {
      const Vec2 pi = position(poses[c.i]), pj = position(poses[c.j]);
      const Vec2 delta = pj - pi;
      const double d = length(delta);
      if (d <= 0) continue;
      const Vec2 n = delta * (1.0 / d);
      const double gap = d - 2 * kR;
      const double ai = dot(v[c.i], n), aj = -dot(v[c.j], n);
      const double allowed = std::max(gap, 0.0) / dt;
      const double excess = ai + aj - allowed;
      if (excess <= 0) continue;
      // split the excess in proportion to each robot's own approach
      const double wi = std::max(ai, 0.0), wj = std::max(aj, 0.0);
      const double sum = wi + wj;
      if (sum <= 0) continue;
      v[c.i] -= n * (excess * wi / sum);
      v[c.j] += n * (excess * wj / sum);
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
        const double allowed = std::max(dist - kR, 0.0) / dt;
        if (approach > allowed) {
          v[i] -= n * (approach - allowed);
          changed = true;
        }
      });
    }
    if (!changed) break;
  }
}

double predicted_overlap(const StaticGeometry& g, std::span<const Pose> poses, std::span<const Vec2> v,
                         std::span<const ContactPair> pairs, double dt) {
  double worst = 0;
  for (const ContactPair& c : pairs) {
    const Vec2 pi = position(poses[c.i]) + v[c.i] * dt, pj = position(poses[c.j]) + v[c.j] * dt;
    worst = std::max(worst, 2 * kR - length(pj - pi));
  }
  const double reach = 0.16 * 1.3 * dt;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Vec2 p = position(poses[i]) + v[i] * dt;
    for_each_near_static(g, p, reach, [&](const StaticBox& b) { worst = std::max(worst, kR - b.box.distance(p)); });
  }
  return worst;
}

}  // namespace automode
