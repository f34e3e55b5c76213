#pragma once
/// The regular dodecagonal arena of tasks.md §1: sides face ±x and ±y.
#include <array>

#include "core/geometry/vec2.h"

namespace automode {

/// Free interior of a regular dodecagon of a given side, centred at the origin.
class Dodecagon {
 public:
  explicit Dodecagon(double side = 0.66);

  double side() const { return side_; }
  double apothem() const { return apothem_; }
  double circumradius() const { return circumradius_; }
  double area() const;
  /// outward unit normal of side k = u(30°·k)
  Vec2 normal(int k) const { return normals_[k]; }
  /// vertex k at angle 15° + 30°·k
  Vec2 vertex(int k) const;
  /// inside iff p·n_k ≤ a for all k
  bool contains(Vec2 p) const;
  /// signed distance from p to the nearest side (positive inside), and that side's index
  double inner_distance(Vec2 p, int* side_index = nullptr) const;

 private:
  double side_;
  double apothem_;
  double circumradius_;
  std::array<Vec2, 12> normals_;
};

}  // namespace automode
