#pragma once
/// Exact planar shapes: floor patches, objective regions, obstacle footprints.
#include <variant>
#include <vector>

#include "core/geometry/vec2.h"

namespace automode {

/// Disc of a centre and radius.
struct Circle {
  Vec2 center;
  double radius = 0;
  bool contains(Vec2 p) const { return length_squared(p - center) <= radius * radius; }
};

/// Rectangle centred at `center`, sides `size` before a counter-clockwise rotation by `yaw` (rad).
/// Containment is of the open rectangle, as the paper's regions are.
struct OrientedBox {
  Vec2 center;
  Vec2 size;
  double yaw = 0;

  /// point in the box frame
  Vec2 to_local(Vec2 p) const {
    Vec2 d = p - center;
    if (yaw == 0) return d;  // most boxes are axis-aligned: no trigonometry per query
    double c = std::cos(yaw), s = std::sin(yaw);
    return {c * d.x + s * d.y, -s * d.x + c * d.y};
  }
  bool contains(Vec2 p) const {
    Vec2 l = to_local(p);
    return std::fabs(l.x) < size.x / 2 && std::fabs(l.y) < size.y / 2;
  }
  /// distance from p to the box (0 inside)
  double distance(Vec2 p) const {
    Vec2 l = to_local(p);
    double dx = std::fmax(std::fabs(l.x) - size.x / 2, 0.0);
    double dy = std::fmax(std::fabs(l.y) - size.y / 2, 0.0);
    return std::sqrt(dx * dx + dy * dy);
  }
};

/// Legacy half-plane `y < c` (below) or `y > c` (above), used by Vanilla foraging's nest.
struct HalfPlane {
  double y = 0;
  bool below = true;
  bool contains(Vec2 p) const { return below ? p.y < y : p.y > y; }
};

/// Simple polygon (vertices counter-clockwise or not; even-odd rule).
struct Polygon {
  std::vector<Vec2> vertices;
  bool contains(Vec2 p) const {
    bool inside = false;
    for (size_t i = 0, j = vertices.size() - 1; i < vertices.size(); j = i++) {
      const Vec2 a = vertices[i], b = vertices[j];
      if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
  }
};

/// Any region a patch or an objective can name.
using Region = std::variant<Circle, OrientedBox, HalfPlane, Polygon>;

inline bool region_contains(const Region& r, Vec2 p) {
  return std::visit([p](const auto& shape) { return shape.contains(p); }, r);
}

}  // namespace automode
