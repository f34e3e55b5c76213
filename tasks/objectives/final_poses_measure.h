#pragma once
/// A measure that only needs the poses at t = T: it keeps the last observed poses and lets its
/// definition evaluate them at the end.
#include <algorithm>
#include <optional>
#include <type_traits>
#include <vector>

#include "tasks/objectives/objective.h"

namespace automode {

/// Definition must provide `ObjectiveResult evaluate(std::span<const Pose>) const` (or a double).
template <class Definition>
class FinalPosesMeasure final : public ObjectiveMeasure {
 public:
  FinalPosesMeasure(const Definition& def, int robot_count) : def_(def) {
    last_.reserve(static_cast<size_t>(std::max(robot_count, 0)));
  }
  void observe(int, std::span<const Pose> poses) override {
    last_.assign(poses.begin(), poses.end());
    cached_.reset();
  }
  ObjectiveResult finish() override { return current(); }
  /// evaluates the last poses once per tick: the coverage grids cost ~1 ms, and a GUI may ask often.
  /// Before any tick that is the definition's value for no robot (e.g. CFA's fallback), as finish().
  ObjectiveResult current() const override {
    if (!cached_) cached_ = evaluate();
    return *cached_;
  }

 private:
  ObjectiveResult evaluate() const {
    if constexpr (std::is_same_v<decltype(def_.evaluate(last_)), ObjectiveResult>) return def_.evaluate(last_);
    else return {def_.evaluate(last_), {}};
  }

  const Definition& def_;
  std::vector<Pose> last_;
  mutable std::optional<ObjectiveResult> cached_;
};

}  // namespace automode
