#include "tasks/objectives/objective_factory.h"

#include <gtest/gtest.h>

#include "tasks/objectives/area_perimeter_coverage.h"
#include "tasks/objectives/count_in_region.h"
#include "tasks/objectives/largest_component_coverage.h"
#include "tasks/objectives/mean_distance_to_allowed_robot.h"

namespace automode {
namespace {

std::string error_of(const std::string& text) {
  Expected<ObjectiveSpec> s = parse_objective_json(text, "obj");
  EXPECT_FALSE(s.ok()) << text;
  return s.ok() ? std::string() : s.error().message;
}

TEST(ObjectiveFactory, ListsTheSixMeasures) {
  EXPECT_EQ(objective_measure_names().size(), 6u);
  EXPECT_EQ(natural_direction("area_perimeter_coverage"), Direction::Min);
  EXPECT_EQ(natural_direction("largest_component_coverage"), Direction::Max);
  EXPECT_FALSE(natural_direction("nope").has_value());
}

TEST(ObjectiveFactory, CountInRegionWithDefaults) {
  Expected<ObjectiveSpec> s = parse_objective_json(
      R"({"measure": "count_in_region", "direction": "max", "aggregate": "final",
          "region": {"shape": "rectangle", "center": [1, 2], "size": [0.4, 0.2], "yaw_deg": 90}})",
      "obj");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->measure, "count_in_region");
  EXPECT_EQ(s->definition->measure_name(), "count_in_region");
  const auto* c = dynamic_cast<const CountInRegion*>(s->definition.get());
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->params().aggregate, CountAggregate::Final);
  EXPECT_EQ(c->params().from_tick, 1);
  EXPECT_NEAR(std::get<OrientedBox>(c->params().region).yaw, std::numbers::pi / 2, 1e-15);
}

TEST(ObjectiveFactory, LargestComponentCoverageParameters) {
  Expected<ObjectiveSpec> s = parse_objective_json(
      R"({"measure": "largest_component_coverage", "direction": "max", "connect_radius": 0.35,
          "cover_radius": 0.25, "clip": "disc:1.2", "tie_break": "first"})",
      "obj");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto* l = dynamic_cast<const LargestComponentCoverage*>(s->definition.get());
  ASSERT_NE(l, nullptr);
  EXPECT_DOUBLE_EQ(l->params().clip_disc_radius, 1.2);
  EXPECT_EQ(l->params().tie_break, ComponentTieBreak::First);
  EXPECT_DOUBLE_EQ(l->params().grid_h, 0.005);
  EXPECT_NE(error_of(R"({"measure": "largest_component_coverage", "direction": "max", "clip": "disc:x"})").find("clip: expected"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"measure": "largest_component_coverage", "direction": "max", "tie_break": "last"})").find("tie_break"),
            std::string::npos);
}

TEST(ObjectiveFactory, MeanDistanceRejectsMonteCarlo) {
  const std::string e = error_of(
      R"({"measure": "mean_distance_to_allowed_robot", "direction": "min", "forbidden": [], "quadrature": "montecarlo:1000"})");
  EXPECT_NE(e.find("quadrature: \"montecarlo:1000\" is not supported"), std::string::npos) << e;
  Expected<ObjectiveSpec> s = parse_objective_json(
      R"({"measure": "mean_distance_to_allowed_robot", "direction": "min",
          "forbidden": [{"shape": "circle", "center": [0.5, 0.5], "radius": 0.3}], "domain": "arena"})",
      "obj");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(dynamic_cast<const MeanDistanceToAllowedRobot*>(s->definition.get())->points().size(), 48736u);
}

TEST(ObjectiveFactory, AreaPerimeterParameters) {
  Expected<ObjectiveSpec> s = parse_objective_json(
      R"({"measure": "area_perimeter_coverage", "direction": "min",
          "square": {"shape": "rectangle", "center": [-0.6, 0], "size": [0.6, 0.6]},
          "circle": {"center": [0.6, 0], "radius": 0.3}, "circle_points": 100})",
      "obj");
  ASSERT_TRUE(s.ok()) << s.error().message;
  const auto* a = dynamic_cast<const AreaPerimeterCoverage*>(s->definition.get());
  EXPECT_EQ(a->circle_points().size(), 100u);
  EXPECT_DOUBLE_EQ(a->params().fallback_area, 0.85);
  EXPECT_NE(error_of(R"({"measure": "area_perimeter_coverage", "direction": "min",
                         "square": {"shape": "rectangle", "center": [-0.6, 0], "size": [0.6, 0.6]},
                         "circle": {"shape": "rectangle", "center": [0.6, 0], "radius": 0.3}})")
                .find("circle.shape: expected \"circle\""),
            std::string::npos);
}

TEST(ObjectiveFactory, ErrorsNameTheField) {
  EXPECT_NE(error_of(R"({"measure": "count_in_region", "direction": "max", "aggregate": "mean",
                         "region": {"shape": "circle", "center": [0, 0], "radius": 0.3}})")
                .find("obj: aggregate: expected"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"measure": "max_region_fraction", "direction": "max", "regions": []})").find("regions: expected at least one"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"measure": "max_region_fraction", "direction": "max",
                         "regions": [{"shape": "polygon", "vertices": [[0, 0], [1, 0]]}]})")
                .find("regions[0].vertices: expected at least 3"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"measure": "foraging_deliveries", "direction": "max", "sources": [
                         {"shape": "circle", "center": [0, 0], "radius": 0.15}], "nest": {"shape": "halfplane", "y": -0.6}})")
                .find("nest.side: missing required field"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"measure": "count_in_region", "direction": "max", "aggregate": "final", "extra": 1,
                         "region": {"shape": "circle", "center": [0, 0], "radius": 0.3}})")
                .find("extra: unknown field"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"measure": "largest_component_coverage", "direction": "max", "grid_h": 0})").find("grid_h: expected"),
            std::string::npos);
}

TEST(ObjectiveFactory, DescribesEveryMeasure) {
  Expected<ObjectiveSpec> s = parse_objective_json(
      R"({"measure": "count_in_region", "direction": "max", "aggregate": "sum_over_ticks",
          "region": {"shape": "circle", "center": [0, 0.6], "radius": 0.3}})",
      "obj");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(describe_objective(*s->definition), "sum over ticks of robots in circle r 0.3 @ (0, 0.6)");
}

}  // namespace
}  // namespace automode
