#include "simulation/static_geometry.h"

#include <cmath>
#include <limits>

#include "tasks/objectives/region_grid.h"

namespace automode {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 to_local(const StaticBox& b, Vec2 p) {
  Vec2 d = p - b.box.center;
  return {b.cos_yaw * d.x + b.sin_yaw * d.y, -b.sin_yaw * d.x + b.cos_yaw * d.y};
}
Vec2 dir_to_local(const StaticBox& b, Vec2 d) { return {b.cos_yaw * d.x + b.sin_yaw * d.y, -b.sin_yaw * d.x + b.cos_yaw * d.y}; }

// slab test of the parametric line a + t·d, t ∈ [t0, t1], against the local box; entry t or −1
double slab_entry(Vec2 a, Vec2 d, Vec2 half, double t0, double t1) {
  const double ac[2] = {a.x, a.y}, dc[2] = {d.x, d.y}, hc[2] = {half.x, half.y};
  for (int k = 0; k < 2; ++k) {
    if (std::fabs(dc[k]) < 1e-15) {
      if (std::fabs(ac[k]) > hc[k]) return -1;
      continue;
    }
    double ta = (-hc[k] - ac[k]) / dc[k], tb = (hc[k] - ac[k]) / dc[k];
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) t0 = ta;
    if (tb < t1) t1 = tb;
    if (t0 > t1) return -1;
  }
  return t0;
}
}  // namespace

double segment_enters_box(const StaticBox& box, Vec2 a, Vec2 b) {
  const Vec2 la = to_local(box, a);
  const Vec2 ld = dir_to_local(box, b - a);
  return slab_entry(la, ld, box.box.size * 0.5, 0.0, 1.0);
}

double ray_hits_box(const StaticBox& box, Vec2 origin, Vec2 dir, double max_length) {
  return slab_entry(to_local(box, origin), dir_to_local(box, dir), box.box.size * 0.5, 0.0, max_length);
}

double ray_hits_circle(Vec2 a, Vec2 d, Vec2 c, double r) {
  const Vec2 m = a - c;
  const double cc = dot(m, m) - r * r;
  if (cc <= 0) return 0;  // origin inside (or on) the circle
  const double b = dot(m, d);
  if (b > 0) return -1;   // pointing away
  const double disc = b * b - cc;
  if (disc < 0) return -1;
  return -b - std::sqrt(disc);
}

StaticGeometry::StaticGeometry(const TaskDefinition& task) : task_(&task), arena_(task.arena.side_m) {
  const double a = arena_.apothem();
  const double t = task.arena.wall_thickness_m;
  // walls: inner face on the side, length of the outer side so the corners close
  const double wall_length = 2 * (a + t) * std::tan(std::numbers::pi / 12);
  for (int k = 0; k < kWallCount; ++k) {
    StaticBox w;
    const double yaw = k * std::numbers::pi / 6;
    w.box = {arena_.normal(k) * (a + t / 2), {t, wall_length}, yaw};
    w.height = task.arena.wall_height_m;
    w.cos_yaw = std::cos(yaw);
    w.sin_yaw = std::sin(yaw);
    w.is_wall = true;
    w.wall_side = k;
    boxes_.push_back(w);
  }
  // a box around each patch, a little larger than the shape so that rounding never excludes a
  // point (region_bounds clips to the arena's square, outside which the floor is the base anyway)
  constexpr double margin = 1e-9;
  for (auto it = task.patches.rbegin(); it != task.patches.rend(); ++it) {
    const Bounds r = region_bounds(it->shape, arena_);
    patches_top_down_.push_back({&*it, {r.min_x - margin, r.min_y - margin}, {r.max_x + margin, r.max_y + margin}});
  }
  for (const Obstacle& o : task.obstacles) {
    StaticBox b;
    b.box = o.footprint;
    b.height = o.height;
    b.cos_yaw = std::cos(o.footprint.yaw);
    b.sin_yaw = std::sin(o.footprint.yaw);
    boxes_.push_back(b);
  }
}

double StaticGeometry::static_distance(Vec2 p) const {
  double best = kInf;
  for (const StaticBox& b : boxes_) {
    const Vec2 l = to_local(b, p);
    const double dx = std::fmax(std::fabs(l.x) - b.box.size.x / 2, 0.0);
    const double dy = std::fmax(std::fabs(l.y) - b.box.size.y / 2, 0.0);
    best = std::fmin(best, std::sqrt(dx * dx + dy * dy));
  }
  return best;
}

double StaticGeometry::ray_static(Vec2 origin, Vec2 dir, double max_length) const {
  double best = kInf;
  const double a = arena_.apothem();
  for (const StaticBox& b : boxes_) {
    // a wall farther than the ray's reach along its normal cannot be hit
    if (b.is_wall && a - dot(origin, arena_.normal(b.wall_side)) > max_length) continue;
    const double t = ray_hits_box(b, origin, dir, max_length);
    if (t >= 0 && t < best) best = t;
  }
  return best;
}

bool StaticGeometry::blocks_light(Vec2 a, Vec2 b, double bz) const {
  // from an interior point the segment reaches a wall only where it leaves the dodecagon; if the
  // ray is already above the walls there, no wall can block it
  const Vec2 d = b - a;
  const double wall_h = task_->arena.wall_height_m;
  // the exit lies at least (apothem − |a|) away horizontally, where the ray is already that high
  const double seg = length(d);
  const double clearance = arena_.apothem() - length(a);
  bool walls_may_block = !(clearance > 0 && seg > 0 && clearance / seg * bz >= wall_h);
  if (walls_may_block) {
    double t_exit = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 12; ++k) {
      const double dn = dot(d, arena_.normal(k));
      if (dn > 0) t_exit = std::fmin(t_exit, (arena_.apothem() - dot(a, arena_.normal(k))) / dn);
    }
    walls_may_block = t_exit <= 1 && t_exit * bz < wall_h;
  }
  auto blocks = [&](const StaticBox& box) {
    const double t = segment_enters_box(box, a, b);
    return t >= 0 && t * bz < box.height;
  };
  if (walls_may_block) {
    for (const StaticBox& box : boxes_)
      if (blocks(box)) return true;
    return false;
  }
  for (const StaticBox& box : obstacle_boxes())
    if (blocks(box)) return true;
  return false;
}

bool StaticGeometry::blocks_horizontal(Vec2 a, Vec2 b, double h) const {
  // a segment between two interior points never crosses a wall of the convex arena
  for (const StaticBox& box : obstacle_boxes())
    if (box.height > h && segment_enters_box(box, a, b) >= 0) return true;
  return false;
}

double StaticGeometry::floor_luminance(Vec2 p) const {
  // Dodecagon::contains's own inscribed-circle test, inlined here: most of the three points per robot
  // and tick are well inside, and the call cost more than the test
  const double inscribed = arena_.apothem();
  if (length_squared(p) >= inscribed * inscribed && !arena_.contains(p)) return task_->floor_base;
  for (const PatchBounds& b : patches_top_down_) {
    if (p.x < b.lo.x || p.x > b.hi.x || p.y < b.lo.y || p.y > b.hi.y) continue;
    if (region_contains(b.patch->shape, p)) return b.patch->luminance();
  }
  return task_->floor_base;
}

}  // namespace automode
