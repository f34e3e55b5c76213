#pragma once
/// A 2-D similarity transform (uniform scale, rotation, translation): how a tracking camera's
/// frame maps onto the arena frame (protocol-and-analysis.md §4.2).
#include <cmath>

#include "core/geometry/pose.h"
#include "core/geometry/vec2.h"

namespace automode {

struct SimilarityTransform {
  double scale = 1;     ///< arena metres per camera unit (e.g. m/pixel)
  double rotation = 0;  ///< rad, counter-clockwise from the camera axes to the arena axes
  double tx = 0, ty = 0;  ///< m: where the camera origin lands in the arena frame

  bool is_identity() const { return scale == 1 && rotation == 0 && tx == 0 && ty == 0; }
  bool operator==(const SimilarityTransform&) const = default;

  /// (x, y) ↦ scale·R(rotation)·(x, y) + (tx, ty); θ ↦ θ + rotation, wrapped to (−π, π].
  /// The identity returns the pose untouched, so recorded runs rescore bit for bit.
  Pose apply(const Pose& p) const {
    if (is_identity()) return p;
    const double c = std::cos(rotation), s = std::sin(rotation);
    const Vec2 q = rotate({p.x, p.y}, c, s);
    return {scale * q.x + tx, scale * q.y + ty, wrap_signed(p.theta + rotation)};
  }
  /// the transform that undoes this one (arena → camera)
  SimilarityTransform inverse() const {
    const double c = std::cos(-rotation), s = std::sin(-rotation);
    const Vec2 t = rotate({-tx, -ty}, c, s);
    return {1 / scale, -rotation, t.x / scale, t.y / scale};
  }
};

}  // namespace automode
