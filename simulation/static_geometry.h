#pragma once
/// The static world of a task in exact shapes with heights: the 12 arena walls, the obstacles,
/// floor patches and lights. Built once per task and shared read-only by every run; every sensor
/// query is answered analytically here, not by Box2D ray casts (robot-model.md §11).
#include <span>
#include <vector>

#include "core/geometry/dodecagon.h"
#include "core/geometry/shapes.h"
#include "tasks/task_definition.h"

namespace automode {

/// A static box with a height: an arena wall or an obstacle.
struct StaticBox {
  OrientedBox box;
  double height = 0;
  double cos_yaw = 1, sin_yaw = 0;
  bool is_wall = false;
  int wall_side = -1;  ///< dodecagon side index for walls
};

class StaticGeometry {
 public:
  explicit StaticGeometry(const TaskDefinition& task);

  const Dodecagon& arena() const { return arena_; }
  const std::vector<StaticBox>& boxes() const { return boxes_; }
  static constexpr int kWallCount = 12;  ///< boxes_[0..11] are the walls, side k at index k
  /// the obstacles alone: the boxes after the walls
  std::span<const StaticBox> obstacle_boxes() const { return std::span(boxes_).subspan(kWallCount); }
  const TaskDefinition& task() const { return *task_; }

  /// distance from p to the nearest static shape (walls and obstacles)
  double static_distance(Vec2 p) const;
  /// first hit of a horizontal ray at the proximity height against statics, or +inf; 0 if the
  /// origin lies inside a static shape
  double ray_static(Vec2 origin, Vec2 dir, double max_length) const;
  /// whether a static taller than the segment at its entry point blocks the 3-D segment from
  /// (a, 0) to (b, bz), the light ray
  bool blocks_light(Vec2 a, Vec2 b, double bz) const;
  /// whether an obstacle taller than h blocks the horizontal segment a–b (RAB line of sight)
  bool blocks_horizontal(Vec2 a, Vec2 b, double h) const;
  /// floor luminance at p: last patch containing p, else the base colour
  double floor_luminance(Vec2 p) const;

 private:
  const TaskDefinition* task_;
  Dodecagon arena_;
  std::vector<StaticBox> boxes_;
  /// the patches last to first (the last one containing a point decides), each with a box that
  /// holds it, so that most floor queries are answered by two comparisons per patch
  struct PatchBounds {
    const FloorPatch* patch;
    Vec2 lo, hi;
  };
  std::vector<PatchBounds> patches_top_down_;
};

/// Parameter t ∈ [0, 1] at which the segment a + t(b − a) first enters the box footprint, or −1.
double segment_enters_box(const StaticBox& box, Vec2 a, Vec2 b);
/// First hit t ∈ [0, max_length] of the ray origin + t·dir (unit dir) with the box, or −1; 0 inside.
double ray_hits_box(const StaticBox& box, Vec2 origin, Vec2 dir, double max_length);
/// First t ≥ 0 with |a + t·d − c| ≤ r for the ray a + t·d (unit d), or −1; 0 if a is inside.
double ray_hits_circle(Vec2 a, Vec2 d, Vec2 c, double r);

}  // namespace automode
