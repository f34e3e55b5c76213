#include "tasks/objectives/count_in_region.h"

#include <gtest/gtest.h>

#include <vector>

namespace automode {
namespace {

const OrientedBox kShelter{{0, 0}, {0.6, 0.15}, 0};  // SCA's open rectangle
const Circle kBlackDisc{{0, 0.6}, 0.3};              // AAC's black disc

TEST(CountInRegion, ScaCountsTheOpenRectangleEveryTick) {
  CountInRegion def({kShelter, CountAggregate::SumOverTicks, 1});
  auto m = def.start(4, 3);
  // in, on the open boundary (x = 0.3, y = -0.075: out), just inside the corner
  m->observe(1, std::vector<Pose>{{0, 0, 0}, {0.3, 0, 0}, {0.2999, 0.0749, 1}, {0, -0.075, 0}});
  m->observe(2, std::vector<Pose>{{0, 0, 0}, {-0.3, 0, 0}, {1, 1, 0}, {0, 0.075, 0}});
  m->observe(3, std::vector<Pose>{{0.1, 0.07, 0}, {-0.25, -0.04, 0}, {0.2525, 0, 0}, {0, 0.0, 0}});
  EXPECT_DOUBLE_EQ(m->finish().value, 2 + 1 + 4);
}

TEST(CountInRegion, FullScaRunSumsTicksOneToT) {
  CountInRegion def({kShelter, CountAggregate::SumOverTicks, 1});
  auto m = def.start(20, 1200);
  std::vector<Pose> poses(20, Pose{1.0, 1.0, 0});
  long expected = 0;
  for (int t = 1; t <= 1200; ++t) {
    const int inside = t % 21;  // 0..20 robots in the shelter
    for (int i = 0; i < 20; ++i) poses[i] = i < inside ? Pose{-0.2 + 0.02 * i, 0.01, 0} : Pose{0.9, 0.5, 0};
    expected += inside;
    m->observe(t, poses);
  }
  const ObjectiveResult r = m->finish();
  EXPECT_DOUBLE_EQ(r.value, static_cast<double>(expected));
  EXPECT_TRUE(r.flags.empty());
}

TEST(CountInRegion, AacCountsTheClosedDisc) {
  CountInRegion def({kBlackDisc, CountAggregate::SumOverTicks, 1});
  auto m = def.start(3, 2);
  m->observe(1, std::vector<Pose>{{0, 0.6, 0}, {0.3, 0.6, 0}, {0, -0.6, 0}});  // centre, on the rim, white disc
  m->observe(2, std::vector<Pose>{{0.2, 0.8, 0}, {0.3, 0.61, 0}, {0, 0.35, 0}});
  EXPECT_DOUBLE_EQ(m->finish().value, 2 + 2);
}

TEST(CountInRegion, FromTickSkipsEarlyTicks) {
  CountInRegion def({kBlackDisc, CountAggregate::SumOverTicks, 3});
  auto m = def.start(1, 4);
  for (int t = 1; t <= 4; ++t) m->observe(t, std::vector<Pose>{{0, 0.6, 0}});
  EXPECT_DOUBLE_EQ(m->finish().value, 2);
}

TEST(CountInRegion, FinalAndFinalFractionUseTheLastTick) {
  const std::vector<Pose> early{{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const std::vector<Pose> last{{0, 0, 0}, {0.9, 0, 0}, {0.2, 0.1, 0}, {1, 0, 0}, {1, 1, 0}};
  CountInRegion final_count({Circle{{0, 0}, 0.3}, CountAggregate::Final, 1});
  CountInRegion fraction({Circle{{0, 0}, 0.3}, CountAggregate::FinalFraction, 1});
  auto a = final_count.start(5, 2);
  auto b = fraction.start(5, 2);
  for (auto* m : {a.get(), b.get()}) {
    m->observe(1, early);
    m->observe(2, last);
  }
  EXPECT_DOUBLE_EQ(a->finish().value, 2);
  EXPECT_DOUBLE_EQ(b->finish().value, 0.4);
}

TEST(CountInRegion, PolygonRegion) {
  CountInRegion def({Polygon{{{0, 0}, {1, 0}, {0, 1}}}, CountAggregate::Final, 1});
  auto m = def.start(3, 1);
  m->observe(1, std::vector<Pose>{{0.2, 0.2, 0}, {0.6, 0.6, 0}, {-0.1, 0.5, 0}});
  EXPECT_DOUBLE_EQ(m->finish().value, 1);
}

TEST(CountInRegion, NoTicksGivesZero) {
  CountInRegion def({kShelter, CountAggregate::SumOverTicks, 1});
  EXPECT_DOUBLE_EQ(def.start(20, 0)->finish().value, 0);
}

// current(): the live value for the GUI; the sum so far mid-run, finish() after T
TEST(CountInRegion, CurrentIsTheSumSoFarAndEqualsFinishAtTheEnd) {
  CountInRegion def({kShelter, CountAggregate::SumOverTicks, 1});
  auto m = def.start(2, 3);
  EXPECT_DOUBLE_EQ(m->current().value, 0);  // no tick observed yet
  m->observe(1, std::vector<Pose>{{0, 0, 0}, {0.1, 0, 0}});
  EXPECT_DOUBLE_EQ(m->current().value, 2);
  m->observe(2, std::vector<Pose>{{0, 0, 0}, {1, 1, 0}});
  EXPECT_DOUBLE_EQ(m->current().value, 3);
  m->observe(3, std::vector<Pose>{{1, 1, 0}, {1, 1, 0}});
  const double now = m->current().value;
  EXPECT_DOUBLE_EQ(now, 3);
  EXPECT_DOUBLE_EQ(now, m->finish().value);
}

TEST(CountInRegion, CurrentOfFinalAggregatesIsTheLastTick) {
  for (CountAggregate agg : {CountAggregate::Final, CountAggregate::FinalFraction}) {
    CountInRegion def({kShelter, agg, 1});
    auto m = def.start(4, 2);
    m->observe(1, std::vector<Pose>{{0, 0, 0}, {0.1, 0, 0}, {-0.1, 0, 0}, {1, 1, 0}});
    EXPECT_DOUBLE_EQ(m->current().value, agg == CountAggregate::Final ? 3 : 0.75);
    m->observe(2, std::vector<Pose>{{0, 0, 0}, {1, 1, 0}, {1, 1, 0}, {1, 1, 0}});
    EXPECT_DOUBLE_EQ(m->current().value, agg == CountAggregate::Final ? 1 : 0.25);
    EXPECT_DOUBLE_EQ(m->current().value, m->finish().value);
  }
}

}  // namespace
}  // namespace automode
