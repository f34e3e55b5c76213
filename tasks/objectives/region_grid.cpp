#include "tasks/objectives/region_grid.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/util/number_format.h"

namespace automode {

Bounds region_bounds(const Region& region, const Dodecagon& arena) {
  const double R = arena.circumradius();
  Bounds b{-R, -R, R, R};
  Bounds r = b;
  if (const auto* c = std::get_if<Circle>(&region)) {
    r = {c->center.x - c->radius, c->center.y - c->radius, c->center.x + c->radius, c->center.y + c->radius};
  } else if (const auto* o = std::get_if<OrientedBox>(&region)) {
    const double cs = std::fabs(std::cos(o->yaw)), sn = std::fabs(std::sin(o->yaw));
    const double hx = (cs * o->size.x + sn * o->size.y) / 2, hy = (sn * o->size.x + cs * o->size.y) / 2;
    r = {o->center.x - hx, o->center.y - hy, o->center.x + hx, o->center.y + hy};
  } else if (const auto* p = std::get_if<Polygon>(&region)) {
    r = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (Vec2 v : p->vertices) {
      r.min_x = std::min(r.min_x, v.x);
      r.min_y = std::min(r.min_y, v.y);
      r.max_x = std::max(r.max_x, v.x);
      r.max_y = std::max(r.max_y, v.y);
    }
  } else if (const auto* h = std::get_if<HalfPlane>(&region)) {
    if (h->below) r.max_y = h->y;
    else r.min_y = h->y;
  }
  return {std::max(b.min_x, r.min_x), std::max(b.min_y, r.min_y), std::min(b.max_x, r.max_x), std::min(b.max_y, r.max_y)};
}

PointSet grid_points(const Dodecagon& arena, const Region* domain, double h) {
  const double R = arena.circumradius();
  Bounds b = domain ? region_bounds(*domain, arena) : Bounds{-R, -R, R, R};
  PointSet out;
  if (b.min_x > b.max_x || b.min_y > b.max_y) return out;
  // one cell of margin on each side; membership decides
  const long i0 = static_cast<long>(std::floor(b.min_x / h)) - 1, i1 = static_cast<long>(std::ceil(b.max_x / h)) + 1;
  const long j0 = static_cast<long>(std::floor(b.min_y / h)) - 1, j1 = static_cast<long>(std::ceil(b.max_y / h)) + 1;
  for (long j = j0; j <= j1; ++j) {
    const double y = (static_cast<double>(j) + 0.5) * h;
    for (long i = i0; i <= i1; ++i) {
      const Vec2 p{(static_cast<double>(i) + 0.5) * h, y};
      if (!arena.contains(p)) continue;
      if (domain && !region_contains(*domain, p)) continue;
      out.x.push_back(p.x);
      out.y.push_back(p.y);
    }
  }
  return out;
}

std::string describe_region(const Region& region) {
  auto f = [](double v) { return format_stream_default(v); };
  auto pt = [&](Vec2 v) { return "(" + f(v.x) + ", " + f(v.y) + ")"; };
  if (const auto* c = std::get_if<Circle>(&region)) return "circle r " + f(c->radius) + " @ " + pt(c->center);
  if (const auto* o = std::get_if<OrientedBox>(&region)) {
    std::string s = "rectangle " + f(o->size.x) + " x " + f(o->size.y) + " @ " + pt(o->center);
    if (o->yaw != 0) s += " yaw " + f(o->yaw * 180 / std::numbers::pi) + " deg";
    return s;
  }
  if (const auto* h = std::get_if<HalfPlane>(&region)) return std::string("half-plane y ") + (h->below ? "< " : "> ") + f(h->y);
  const auto& p = std::get<Polygon>(region);
  std::string s = "polygon";
  for (Vec2 v : p.vertices) s += " " + pt(v);
  return s;
}

}  // namespace automode
