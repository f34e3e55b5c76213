#pragma once
/// Our speculative contact (shared/toolchain.md §7): before the tick's motion, remove from the
/// commanded velocities the normal components that would close a robot–robot or robot–static gap
/// within the tick, in Gauss–Seidel passes. Box2D 2.4 creates contacts only after overlap; this
/// keeps overlaps within the bound at one step per tick.
///
/// The contact is the one ARGoS's dynamics2d (Chipmunk 6) makes between e-pucks driven by equal
/// force-limited wheels (docs/decisions.md, "Contacts as ARGoS makes them"): two robots that
/// press on each other share the excess equally (a moving robot pushes a stopped one), Coulomb
/// friction acts along the contact, and contacts hold at a small overlap.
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

/// How bodies meet (SimulationOptions holds the values and their sources).
struct ContactModel {
  double radius = 0;           ///< a robot's radius for contacts, m: the body's less half the overlap
  double robot_friction = 0;   ///< Coulomb coefficient between two robots
  double static_friction = 0;  ///< between a robot and a wall or obstacle
};

/// Clamps `velocity` in place (world frame, m/s).
void clamp_velocities(const StaticGeometry& geometry, std::span<const Pose> poses, std::span<Vec2> velocity,
                      std::span<const ContactPair> pairs, double dt, int passes, const ContactModel& model);

/// Largest overlap of the contact radii after moving every robot by velocity·dt (robot–robot,
/// robot–static), m.
double predicted_overlap(const StaticGeometry& geometry, std::span<const Pose> poses, std::span<const Vec2> velocity,
                         std::span<const ContactPair> pairs, double dt, double radius);

/// Closest point of a static box to p and the distance to it (0 inside).
double closest_on_box(const StaticBox& box, Vec2 p, Vec2* closest);

}  // namespace automode
