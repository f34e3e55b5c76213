#include "tasks/task_validator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/util/number_format.h"
#include "tasks/objectives/objective_factory.h"

namespace automode {

namespace {

constexpr double kEps = 1e-9;

std::string fmt(double v) { return format_stream_default(v); }
std::string at(const char* list, size_t i) { return std::string(list) + "[" + std::to_string(i) + "]"; }
bool near(double a, double b) { return std::fabs(a - b) <= kEps; }

std::array<Vec2, 4> corners(const OrientedBox& b) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const Vec2 hx = Vec2{c, s} * (b.size.x / 2), hy = Vec2{-s, c} * (b.size.y / 2);
  return {b.center + hx + hy, b.center - hx + hy, b.center - hx - hy, b.center + hx - hy};
}

// positive-area overlap of two boxes by separating axes
bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  const auto ca = corners(a), cb = corners(b);
  for (const OrientedBox* box : {&a, &b}) {
    for (Vec2 axis : {unit(box->yaw), unit(box->yaw + std::numbers::pi / 2)}) {
      double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
      for (Vec2 p : ca) amin = std::min(amin, dot(p, axis)), amax = std::max(amax, dot(p, axis));
      for (Vec2 p : cb) bmin = std::min(bmin, dot(p, axis)), bmax = std::max(bmax, dot(p, axis));
      if (amax <= bmin + kEps || bmax <= amin + kEps) return false;
    }
  }
  return true;
}

// positive-area overlap of two patch shapes; half-planes and polygons are not compared
bool overlap(const Region& a, const Region& b) {
  const auto* ca = std::get_if<Circle>(&a);
  const auto* cb = std::get_if<Circle>(&b);
  const auto* ba = std::get_if<OrientedBox>(&a);
  const auto* bb = std::get_if<OrientedBox>(&b);
  if (ca && cb) return length(ca->center - cb->center) < ca->radius + cb->radius - kEps;
  if (ca && bb) return bb->distance(ca->center) < ca->radius - kEps;
  if (ba && cb) return ba->distance(cb->center) < cb->radius - kEps;
  if (ba && bb) return boxes_overlap(*ba, *bb);
  return false;
}

bool leaves_arena(const Region& r, const Dodecagon& arena) {
  if (const auto* c = std::get_if<Circle>(&r)) return arena.inner_distance(c->center) < c->radius - kEps;
  if (const auto* b = std::get_if<OrientedBox>(&r)) {
    for (Vec2 p : corners(*b))
      if (arena.inner_distance(p) < -kEps) return true;
  }
  return false;
}

const char* shape_name(const Region& r) {
  if (std::holds_alternative<Circle>(r)) return "circle";
  if (std::holds_alternative<OrientedBox>(r)) return "rectangle";
  if (std::holds_alternative<HalfPlane>(r)) return "halfplane";
  return "polygon";
}

}  // namespace

std::vector<TaskIssue> check_paper_constraints(const TaskDefinition& t) {
  std::vector<TaskIssue> out;
  auto error = [&](std::string field, std::string message) { out.push_back({true, std::move(field), std::move(message)}); };
  auto warning = [&](std::string field, std::string message) { out.push_back({false, std::move(field), std::move(message)}); };

  // row 1: T = 120 s in ticks of 0.1 s
  if (!near(t.duration_s, 120)) error("duration_s", "expected 120 s (paper §4.1.1 row 1), got " + fmt(t.duration_s));
  if (!near(t.tick_s, 0.1)) error("tick_s", "expected 0.1 s (paper §4.1.1 row 1), got " + fmt(t.tick_s));
  // row 2: 20 RM1 robots
  if (t.robot_count != 20) error("robots.count", "expected 20 robots (paper §4.1.1 row 2), got " + std::to_string(t.robot_count));
  if (!near(t.rab.range_m, 0.7)) warning("rab.range_m", "the standard robot model has a 0.7 m range, got " + fmt(t.rab.range_m));
  if (!near(t.rab.loss_probability, 0.85))
    warning("rab.loss_probability", "the standard robot model loses 0.85 of the packets, got " + fmt(t.rab.loss_probability));
  // row 3: dodecagon of side 0.66 with walls
  if (!near(t.arena.side_m, 0.66)) error("arena.side_m", "expected a dodecagon of side 0.66 m (paper §4.1.1 row 3), got " + fmt(t.arena.side_m));
  if (!(t.arena.wall_height_m > 0)) error("arena.wall_height_m", "expected walls around the arena (paper §4.1.1 row 3)");
  // row 4: gray floor
  if (!near(t.floor_base, kLuminanceGray)) error("floor_base", "expected \"gray\" (paper §4.1.1 row 4)");
  // rows 5-7: up to three circles or rectangles, black or white, at most 0.6 m across
  if (t.patches.size() > 3)
    error("patches", "expected at most 3 patches (paper §4.1.1 row 5), got " + std::to_string(t.patches.size()));
  for (size_t i = 0; i < t.patches.size(); ++i) {
    const FloorPatch& p = t.patches[i];
    if (p.color != PatchColor::Black && p.color != PatchColor::White)
      error(at("patches", i) + ".color", "expected black or white (paper §4.1.1 row 6)");
    if (const auto* c = std::get_if<Circle>(&p.shape)) {
      if (2 * c->radius > 0.6 + kEps)
        error(at("patches", i) + ".radius",
              "expected a diameter of at most 0.6 m (paper §4.1.1 row 7), got " + fmt(2 * c->radius));
    } else if (const auto* b = std::get_if<OrientedBox>(&p.shape)) {
      if (b->size.x > 0.6 + kEps || b->size.y > 0.6 + kEps)
        error(at("patches", i) + ".size",
              "expected sides of at most 0.6 m (paper §4.1.1 row 7), got " + fmt(b->size.x) + " x " + fmt(b->size.y));
    } else {
      error(at("patches", i) + ".shape",
            std::string("expected a circle or a rectangle (paper §4.1.1 row 5), got a ") + shape_name(p.shape));
    }
  }
  // row 8: at most one light, outside the south side
  const Dodecagon arena = t.dodecagon();
  if (t.lights.size() > 1) error("lights", "expected at most 1 light (paper §4.1.1 row 8), got " + std::to_string(t.lights.size()));
  const double south_face = arena.apothem() + t.arena.wall_thickness_m;
  for (size_t i = 0; i < t.lights.size(); ++i) {
    const LightSource& l = t.lights[i];
    if (l.y < south_face - 1e-6 || std::fabs(l.x) > arena.side() / 2 + kEps)
      error(at("lights", i) + ".position",
            "expected a light outside the south side: y >= " + fmt(south_face) + " and |x| <= " + fmt(arena.side() / 2) +
                " (paper §4.1.1 row 8), got (" + fmt(l.x) + ", " + fmt(l.y) + ")");
  }
  // row 9: up to five 0.05 x 0.05 x L cuboids, L in [0.05, 0.80], laid flat
  if (t.obstacles.size() > 5)
    error("obstacles", "expected at most 5 obstacles (paper §4.1.1 row 9), got " + std::to_string(t.obstacles.size()));
  for (size_t i = 0; i < t.obstacles.size(); ++i) {
    const Obstacle& o = t.obstacles[i];
    const std::string row = " (paper §4.1.1 row 9: cuboids 0.05 x 0.05 x L, L in [0.05, 0.80] m)";
    if (!near(o.height, 0.05)) {
      error(at("obstacles", i) + ".height", "expected 0.05 m, got " + fmt(o.height) + row);
      continue;
    }
    const double sx = o.footprint.size.x, sy = o.footprint.size.y;
    const double other = near(sx, 0.05) ? sy : near(sy, 0.05) ? sx : -1;
    if (other < 0)
      error(at("obstacles", i) + ".size", "expected one horizontal side of 0.05 m, got " + fmt(sx) + " x " + fmt(sy) + row);
    else if (other < 0.05 - kEps || other > 0.8 + kEps)
      error(at("obstacles", i) + ".size", "expected the length L in [0.05, 0.80] m, got " + fmt(other) + row);
  }
  // row 10: a library measure (or a user measure through the same pose interface)
  if (!t.objective.definition)
    error("objective.measure", "expected a measure computable from the robots' poses (paper §4.1.1 row 10)");

  // warnings
  for (size_t i = 0; i < t.patches.size(); ++i) {
    if (leaves_arena(t.patches[i].shape, arena)) warning(at("patches", i), "the patch leaves the arena");
    for (size_t j = i + 1; j < t.patches.size(); ++j)
      if (overlap(t.patches[i].shape, t.patches[j].shape))
        warning(at("patches", j), "the patch overlaps " + at("patches", i) + " (the later one covers it)");
  }
  for (size_t i = 0; i < t.obstacles.size(); ++i)
    for (size_t j = 0; j < t.patches.size(); ++j)
      if (overlap(t.obstacles[i].footprint, t.patches[j].shape))
        warning(at("obstacles", i), "the obstacle overlaps " + at("patches", j));
  if (t.objective.definition) {
    const auto natural = natural_direction(t.objective.measure);
    if (natural && *natural != t.objective.direction)
      warning("objective.direction", "the measure " + t.objective.measure + " is normally " +
                                         (*natural == Direction::Max ? "maximised" : "minimised"));
  }
  return out;
}

}  // namespace automode
