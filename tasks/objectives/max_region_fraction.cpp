#include "tasks/objectives/max_region_fraction.h"

#include <algorithm>

#include "tasks/objectives/region_grid.h"

namespace automode {

namespace {

class MaxRegionFractionMeasure final : public ObjectiveMeasure {
 public:
  MaxRegionFractionMeasure(const MaxRegionFractionParams& p, int robot_count) : p_(p), robot_count_(robot_count) {}

  void observe(int, std::span<const Pose> poses) override {
    // only the last tick matters: keep its best count
    int best = 0;
    for (const Region& r : p_.regions) {
      int n = 0;
      for (const Pose& pose : poses) n += region_contains(r, {pose.x, pose.y}) ? 1 : 0;
      best = std::max(best, n);
    }
    best_ = best;
    last_size_ = static_cast<int>(poses.size());
  }

  ObjectiveResult finish() override { return current(); }

  /// the fraction at the last observed tick
  ObjectiveResult current() const override {
    const int n = robot_count_ > 0 ? robot_count_ : last_size_;
    return {n > 0 ? static_cast<double>(best_) / n : 0.0, {}};
  }

 private:
  const MaxRegionFractionParams& p_;
  int robot_count_;
  int best_ = 0;
  int last_size_ = 0;
};

}  // namespace

std::unique_ptr<ObjectiveMeasure> MaxRegionFraction::start(int robot_count, int) const {
  return std::make_unique<MaxRegionFractionMeasure>(params_, robot_count);
}

std::string MaxRegionFraction::describe() const {
  std::string s = "largest fraction of robots at the end in one of:";
  for (const Region& r : params_.regions) s += " [" + describe_region(r) + "]";
  return s;
}

}  // namespace automode
