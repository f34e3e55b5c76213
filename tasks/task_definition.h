#pragma once
/// A task as data (tasks.md §9): arena, floor, lights, obstacles, robots, RAB medium, objective.
/// Read-only during runs; one definition feeds many runs on many threads.
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/dodecagon.h"
#include "core/geometry/shapes.h"
#include "tasks/objectives/objective.h"

namespace automode {

/// Ground luminances as the e-puck reads them (robot-model.md §7).
inline constexpr double kLuminanceBlack = 0.0;
inline constexpr double kLuminanceWhite = 1.0;
inline constexpr double kLuminanceGray = 127.0 / 255.0;

enum class PatchColor { Black, White };

struct FloorPatch {
  Region shape;  ///< Circle, OrientedBox or (legacy) HalfPlane clipped to the arena
  PatchColor color = PatchColor::Black;
  double luminance() const { return color == PatchColor::Black ? kLuminanceBlack : kLuminanceWhite; }
};

struct LightSource {
  double x = 0, y = 0, z = 0;
  double intensity = 0;
};

struct Obstacle {
  OrientedBox footprint;
  double height = 0.05;
};

struct ArenaSpec {
  double side_m = 0.66;
  double wall_thickness_m = 0.01;
  double wall_height_m = 0.08;
};

struct PlacementSpec {
  double radius_m = 1.2;
  int max_tries = 1000;
};

struct RabSpec {
  double range_m = 0.7;
  double loss_probability = 0.85;
};

struct ObjectiveSpec {
  std::string measure;
  Direction direction = Direction::Max;
  std::shared_ptr<const ObjectiveDefinition> definition;
};

/// A validated task.
struct TaskDefinition {
  std::string id;
  std::string name;
  std::string defined_by;
  std::string description;
  double duration_s = 120;
  double tick_s = 0.1;
  ArenaSpec arena;
  double floor_base = kLuminanceGray;
  std::vector<FloorPatch> patches;
  std::vector<LightSource> lights;
  std::vector<Obstacle> obstacles;
  int robot_count = 20;
  PlacementSpec placement;
  RabSpec rab;
  ObjectiveSpec objective;
  std::string conformance = "paper-4.1.1";

  int ticks() const { return static_cast<int>(duration_s / tick_s + 0.5); }
  Dodecagon dodecagon() const { return Dodecagon(arena.side_m); }
};

}  // namespace automode
