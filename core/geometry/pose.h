#pragma once
/// A robot pose in the arena frame: position in metres, heading in radians.
namespace automode {
struct Pose {
  double x = 0;
  double y = 0;
  double theta = 0;
  bool operator==(const Pose&) const = default;
};
}  // namespace automode
