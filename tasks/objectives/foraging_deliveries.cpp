#include "tasks/objectives/foraging_deliveries.h"

#include <algorithm>

#include "tasks/objectives/region_grid.h"

namespace automode {

namespace {

class ForagingDeliveriesMeasure final : public ObjectiveMeasure {
 public:
  ForagingDeliveriesMeasure(const ForagingDeliveries& def, int robot_count)
      : def_(def), carrying_(static_cast<size_t>(robot_count > 0 ? robot_count : 0), 0) {}

  void observe(int, std::span<const Pose> poses) override {
    const size_t n = std::min(poses.size(), carrying_.size());
    for (size_t i = 0; i < n; ++i) {
      const Vec2 p{poses[i].x, poses[i].y};
      bool at_source = false;
      for (const Region& s : def_.params().sources) at_source = at_source || region_contains(s, p);
      if (at_source) {
        carrying_[i] = 1;
      } else if (def_.in_nest(p)) {
        delivered_ += carrying_[i];
        carrying_[i] = 0;
      }
    }
  }

  ObjectiveResult finish() override { return current(); }
  /// the deliveries so far
  ObjectiveResult current() const override { return {static_cast<double>(delivered_), {}}; }

 private:
  const ForagingDeliveries& def_;
  std::vector<char> carrying_;
  long long delivered_ = 0;
};

}  // namespace

bool ForagingDeliveries::in_nest(Vec2 p) const {
  if (const auto* h = std::get_if<HalfPlane>(&params_.nest)) return h->below ? p.y <= h->y : p.y >= h->y;
  return region_contains(params_.nest, p);
}

std::unique_ptr<ObjectiveMeasure> ForagingDeliveries::start(int robot_count, int) const {
  return std::make_unique<ForagingDeliveriesMeasure>(*this, robot_count);
}

std::string ForagingDeliveries::describe() const {
  std::string s = "items delivered from";
  for (const Region& r : params_.sources) s += " [" + describe_region(r) + "]";
  return s + " to the nest [" + describe_region(params_.nest) + "]";
}

}  // namespace automode
