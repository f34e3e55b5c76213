#pragma once
/// Grid quadrature points shared by the coverage measures (tasks.md §4.3, §4.4, §8).
#include <cstddef>
#include <string>
#include <vector>

#include "core/geometry/dodecagon.h"
#include "core/geometry/shapes.h"

namespace automode {

/// Axis-aligned bounds.
struct Bounds {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

/// Bounds of a region intersected with the arena's bounding square (half-planes are unbounded).
Bounds region_bounds(const Region& region, const Dodecagon& arena);

/// Quadrature points in structure-of-arrays form, so per-robot loops vectorise.
struct PointSet {
  std::vector<double> x, y;
  size_t size() const { return x.size(); }
};

/// Cell centres ((i+½)h, (j+½)h), i, j ∈ ℤ, inside the arena and inside `domain` (whole arena when
/// null), in row-major order (y, then x).
PointSet grid_points(const Dodecagon& arena, const Region* domain, double h);

/// The short text form of a region for summaries, e.g. "circle r 0.3 @ (0, 0.6)".
std::string describe_region(const Region& region);

}  // namespace automode
