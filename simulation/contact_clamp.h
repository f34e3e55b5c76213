#pragma once
/// Our speculative contact (shared/toolchain.md §7): before the tick's motion, remove from the
/// commanded velocities the normal components that would close a robot–robot or robot–static gap
/// within the tick, in Gauss–Seidel passes. Box2D 2.4 creates contacts only after overlap; this
/// keeps overlaps within the bound at one step per tick.
#include <span>
#include <vector>

#include "core/geometry/pose.h"
#include "core/geometry/vec2.h"
#include "simulation/static_geometry.h"

namespace automode {

/// A pair of robots close enough to touch within one tick.
struct ContactPair {
  int i = 0;
  int j = 0;
};

/// Clamps `velocity` in place (world frame, m/s).
void clamp_velocities(const StaticGeometry& geometry, std::span<const Pose> poses, std::span<Vec2> velocity,
                      std::span<const ContactPair> pairs, double dt, int passes);

/// Largest overlap after moving every robot by velocity·dt (robot–robot, robot–static), m.
double predicted_overlap(const StaticGeometry& geometry, std::span<const Pose> poses, std::span<const Vec2> velocity,
                         std::span<const ContactPair> pairs, double dt);

/// Closest point of a static box to p and the distance to it (0 inside).
double closest_on_box(const StaticBox& box, Vec2 p, Vec2* closest);

}  // namespace automode
