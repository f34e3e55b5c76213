#include "tasks/objectives/count_in_region.h"

#include "core/util/number_format.h"
#include "tasks/objectives/region_grid.h"

namespace automode {

namespace {

class CountInRegionMeasure final : public ObjectiveMeasure {
 public:
  CountInRegionMeasure(const CountInRegionParams& p, int robot_count) : p_(p), robot_count_(robot_count) {}

  void observe(int tick, std::span<const Pose> poses) override {
    int n = 0;
    for (const Pose& pose : poses) n += region_contains(p_.region, {pose.x, pose.y}) ? 1 : 0;
    if (tick >= p_.from_tick) sum_ += n;
    last_ = n;
    last_size_ = static_cast<int>(poses.size());
  }

  ObjectiveResult finish() override { return current(); }

  /// the sum so far, or the count at the last observed tick
  ObjectiveResult current() const override {
    switch (p_.aggregate) {
      case CountAggregate::SumOverTicks: return {static_cast<double>(sum_), {}};
      case CountAggregate::Final: return {static_cast<double>(last_), {}};
      case CountAggregate::FinalFraction: {
        const int n = robot_count_ > 0 ? robot_count_ : last_size_;
        return {n > 0 ? static_cast<double>(last_) / n : 0.0, {}};
      }
    }
    return {};
  }

 private:
  const CountInRegionParams& p_;
  int robot_count_;
  long long sum_ = 0;
  int last_ = 0;
  int last_size_ = 0;
};

}  // namespace

std::unique_ptr<ObjectiveMeasure> CountInRegion::start(int robot_count, int) const {
  return std::make_unique<CountInRegionMeasure>(params_, robot_count);
}

std::string CountInRegion::describe() const {
  const char* agg = params_.aggregate == CountAggregate::SumOverTicks ? "sum over ticks"
                    : params_.aggregate == CountAggregate::Final   ? "count at the end"
                                                                   : "fraction at the end";
  std::string s = std::string(agg) + " of robots in " + describe_region(params_.region);
  if (params_.aggregate == CountAggregate::SumOverTicks && params_.from_tick != 1)
    s += ", from tick " + std::to_string(params_.from_tick);
  return s;
}

}  // namespace automode
