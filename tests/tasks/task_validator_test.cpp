#include "tasks/task_validator.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tasks/task_catalog.h"
#include "tasks/task_file.h"

namespace automode {
namespace {

TaskDefinition sca() {
  Expected<TaskDefinition> t = load_task_file(AUTOMODE_SOURCE_DIR "/resources/tasks/sca.json");
  EXPECT_TRUE(t.ok());
  return *t;
}

std::vector<std::string> error_fields(const TaskDefinition& t) {
  std::vector<std::string> out;
  for (const TaskIssue& i : check_paper_constraints(t))
    if (i.error) out.push_back(i.field);
  return out;
}

bool has_warning(const TaskDefinition& t, const std::string& field, const std::string& fragment) {
  for (const TaskIssue& i : check_paper_constraints(t))
    if (!i.error && i.field == field && i.message.find(fragment) != std::string::npos) return true;
  return false;
}

TEST(TaskValidator, ScaPassesWithOverlapWarnings) {
  const TaskDefinition t = sca();
  EXPECT_TRUE(error_fields(t).empty());
  // the side walls overlap the shelter floor; the back wall only touches it
  EXPECT_TRUE(has_warning(t, "obstacles[1]", "overlaps patches[0]"));
  EXPECT_TRUE(has_warning(t, "obstacles[2]", "overlaps patches[0]"));
  EXPECT_FALSE(has_warning(t, "obstacles[0]", "overlaps patches[0]"));
}

TEST(TaskValidator, RowsOneToFour) {
  TaskDefinition t = sca();
  t.duration_s = 100;
  t.tick_s = 0.05;
  t.robot_count = 19;
  t.arena.side_m = 0.7;
  t.floor_base = kLuminanceWhite;
  EXPECT_EQ(error_fields(t), (std::vector<std::string>{"duration_s", "tick_s", "robots.count", "arena.side_m", "floor_base",
                                                  "lights[0].position"}));  // the south face moves with the side
}

TEST(TaskValidator, RowsFiveToSeven) {
  TaskDefinition t = sca();
  t.patches.push_back({Circle{{0, 0.8}, 0.2}, PatchColor::White});
  t.patches[0].shape = OrientedBox{{0, 0}, {0.7, 0.15}, 0};
  t.patches[1].shape = Circle{{-0.8, -0.1}, 0.35};
  t.patches[2].shape = HalfPlane{-0.6, true};
  EXPECT_EQ(error_fields(t), (std::vector<std::string>{"patches", "patches[0].size", "patches[1].radius", "patches[2].shape"}));
}

TEST(TaskValidator, RowEightLight) {
  TaskDefinition t = sca();
  t.lights[0].y = -1.25;
  EXPECT_EQ(error_fields(t), std::vector<std::string>{"lights[0].position"});
  t.lights[0] = {0.4, 1.25, 0.75, 2};  // beyond |x| <= 0.33
  EXPECT_EQ(error_fields(t), std::vector<std::string>{"lights[0].position"});
  t.lights[0] = {0.33, 1.2416, 0.75, 2};  // on the limits
  EXPECT_TRUE(error_fields(t).empty());
  t.lights.push_back(t.lights[0]);
  EXPECT_EQ(error_fields(t), std::vector<std::string>{"lights"});
}

TEST(TaskValidator, RowNineObstacles) {
  TaskDefinition t = sca();
  t.obstacles[0].footprint.size = {0.05, 0.05};
  t.obstacles[0].height = 0.9;                     // standing L = 0.9
  t.obstacles[1].footprint.size = {0.05, 0.9};     // L = 0.9 > 0.8
  t.obstacles[2].footprint.size = {0.1, 0.2};      // no 0.05 side
  EXPECT_EQ(error_fields(t), (std::vector<std::string>{"obstacles[0].height", "obstacles[1].size", "obstacles[2].size"}));
  TaskDefinition u = sca();
  for (int i = 0; i < 3; ++i) u.obstacles.push_back({OrientedBox{{0.0, 0.8 + 0.1 * i}, {0.8, 0.05}, 0}, 0.05});
  EXPECT_EQ(error_fields(u), std::vector<std::string>{"obstacles"});
}

TEST(TaskValidator, RowTenNeedsAMeasure) {
  TaskDefinition t = sca();
  t.objective.definition.reset();
  EXPECT_EQ(error_fields(t), std::vector<std::string>{"objective.measure"});
}

TEST(TaskValidator, PatchWarnings) {
  TaskDefinition t = sca();
  t.patches[1].shape = Circle{{-0.1, 0.2}, 0.3};   // overlaps the shelter floor
  t.patches[2].shape = Circle{{1.0, 0.0}, 0.3};    // crosses the east wall
  EXPECT_TRUE(error_fields(t).empty());
  EXPECT_TRUE(has_warning(t, "patches[1]", "overlaps patches[0]"));
  EXPECT_TRUE(has_warning(t, "patches[2]", "leaves the arena"));
}

TEST(TaskValidator, LegacyTasksReportTheirDifferences) {
  Expected<TaskDefinition> f = find_task("foraging");
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_EQ(f->conformance, "legacy");
  const auto fields = error_fields(*f);
  EXPECT_NE(std::find(fields.begin(), fields.end(), "duration_s"), fields.end());
  EXPECT_NE(std::find(fields.begin(), fields.end(), "lights[0].position"), fields.end());
  EXPECT_NE(std::find(fields.begin(), fields.end(), "patches[2].shape"), fields.end());
}

}  // namespace
}  // namespace automode
