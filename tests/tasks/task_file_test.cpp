#include "tasks/task_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "tasks/embedded_task_files.h"
#include "tasks/objectives/count_in_region.h"

namespace automode {
namespace {

std::string embedded(std::string_view name) {
  for (const EmbeddedFile& f : embedded_task_files())
    if (f.name == name) return std::string(f.text);
  ADD_FAILURE() << "no embedded " << name;
  return {};
}

// the SCA file with one exact substring replaced
std::string sca_with(const std::string& from, const std::string& to) {
  std::string text = embedded("sca.json");
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  Expected<TaskDefinition> t = parse_task_json(text, "bad.json");
  EXPECT_FALSE(t.ok());
  return t.ok() ? std::string() : t.error().message;
}

TEST(TaskFile, ReadsScaExactly) {
  Expected<TaskDefinition> t = parse_task_json(embedded("sca.json"), "sca.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->id, "SCA");
  EXPECT_EQ(t->name, "Shelter with constrained access");
  EXPECT_EQ(t->defined_by, "E1");
  EXPECT_EQ(t->description, "");
  EXPECT_DOUBLE_EQ(t->duration_s, 120);
  EXPECT_DOUBLE_EQ(t->tick_s, 0.1);
  EXPECT_EQ(t->ticks(), 1200);
  EXPECT_DOUBLE_EQ(t->arena.side_m, 0.66);
  EXPECT_DOUBLE_EQ(t->arena.wall_thickness_m, 0.01);
  EXPECT_DOUBLE_EQ(t->arena.wall_height_m, 0.08);
  EXPECT_DOUBLE_EQ(t->floor_base, kLuminanceGray);
  ASSERT_EQ(t->patches.size(), 3u);
  const auto& rect = std::get<OrientedBox>(t->patches[0].shape);
  EXPECT_EQ(rect.size, (Vec2{0.6, 0.15}));
  EXPECT_EQ(t->patches[0].color, PatchColor::White);
  const auto& disc = std::get<Circle>(t->patches[1].shape);
  EXPECT_EQ(disc.center, (Vec2{-0.8, -0.1}));
  EXPECT_DOUBLE_EQ(disc.radius, 0.3);
  EXPECT_EQ(t->patches[2].color, PatchColor::Black);
  ASSERT_EQ(t->lights.size(), 1u);
  EXPECT_DOUBLE_EQ(t->lights[0].y, 1.25);
  EXPECT_DOUBLE_EQ(t->lights[0].z, 0.75);
  EXPECT_DOUBLE_EQ(t->lights[0].intensity, 2.0);
  ASSERT_EQ(t->obstacles.size(), 3u);
  EXPECT_EQ(t->obstacles[1].footprint.center, (Vec2{-0.3125, -0.025}));
  EXPECT_EQ(t->obstacles[1].footprint.size, (Vec2{0.05, 0.2}));
  EXPECT_DOUBLE_EQ(t->obstacles[1].height, 0.05);
  EXPECT_EQ(t->robot_count, 20);
  EXPECT_DOUBLE_EQ(t->placement.radius_m, 1.2);
  EXPECT_EQ(t->placement.max_tries, 1000);
  EXPECT_DOUBLE_EQ(t->rab.range_m, 0.7);
  EXPECT_DOUBLE_EQ(t->rab.loss_probability, 0.85);
  EXPECT_EQ(t->objective.measure, "count_in_region");
  EXPECT_EQ(t->objective.direction, Direction::Max);
  ASSERT_NE(dynamic_cast<const CountInRegion*>(t->objective.definition.get()), nullptr);
  EXPECT_EQ(t->conformance, "paper-4.1.1");
}

TEST(TaskFile, YawDegreesBecomeRadians) {
  Expected<TaskDefinition> t = parse_task_json(
      sca_with("\"size\": [0.6, 0.15], \"yaw_deg\": 0, \"color\"", "\"size\": [0.6, 0.15], \"yaw_deg\": 90, \"color\""),
      "x.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_NEAR(std::get<OrientedBox>(t->patches[0].shape).yaw, std::numbers::pi / 2, 1e-15);
}

TEST(TaskFile, OptionalFieldsTakeDefaults) {
  std::string text = sca_with("\"rab\": {\"range_m\": 0.7, \"loss_probability\": 0.85},\n", "");
  text.replace(text.find("\"defined_by\": \"E1\","), 19, "\"description\": \"a shelter\",");
  Expected<TaskDefinition> t = parse_task_json(text, "x.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->defined_by, "");
  EXPECT_EQ(t->description, "a shelter");
  EXPECT_DOUBLE_EQ(t->rab.range_m, 0.7);
  EXPECT_DOUBLE_EQ(t->rab.loss_probability, 0.85);
}

TEST(TaskFile, MissingRequiredFieldIsNamed) {
  const std::string e = error_of(sca_with("\"floor_base\": \"gray\",", ""));
  EXPECT_EQ(e, "bad.json: floor_base: missing required field");
  EXPECT_NE(error_of(sca_with("\"count\": 20, ", "")).find("robots.count: missing required field"), std::string::npos);
  EXPECT_NE(error_of(sca_with(", \"radius\": 0.3, \"color\": \"black\"}", ", \"color\": \"black\"}"))
                .find("patches[1].radius: missing required field"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"aggregate\": \"sum_over_ticks\",", "")).find("objective.aggregate: missing"),
            std::string::npos);
}

// issue 14 F9: a user's string came back whole in the message, control characters and all
TEST(TaskFile, AStringValueInAMessageIsPrintableAndShort) {
  const std::string e = error_of(sca_with("\"floor_base\": \"gray\"", "\"floor_base\": \"gr\\u0007ay" + std::string(10000000, 'x') + "\""));
  EXPECT_EQ(e.rfind("bad.json: floor_base: expected \"gray\", \"black\" or \"white\", got \"gr\\x07ay", 0), 0u) << e.substr(0, 200);
  EXPECT_LT(e.size(), 300u);
  EXPECT_NE(e.find("bytes)"), std::string::npos) << e;
}

TEST(TaskFile, UnknownFieldIsNamed) {
  EXPECT_NE(error_of(sca_with("\"floor_base\": \"gray\",", "\"floor_base\": \"gray\", \"floor_color\": 1,"))
                .find("bad.json: floor_color: unknown field"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"intensity\": 2.0}", "\"intensity\": 2.0, \"colour\": \"red\"}"))
                .find("lights[0].colour: unknown field"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"center\": [0, 0], \"size\": [0.6, 0.15], \"yaw_deg\": 0}",
                              "\"center\": [0, 0], \"size\": [0.6, 0.15], \"yaw_deg\": 0, \"radius\": 1}"))
                .find("objective.region.radius: unknown field for shape \"rectangle\""),
            std::string::npos);
}

TEST(TaskFile, WrongTypeIsNamed) {
  EXPECT_EQ(error_of(sca_with("\"duration_s\": 120", "\"duration_s\": \"120\"")),
            "bad.json: duration_s: expected a number, got string");
  EXPECT_NE(error_of(sca_with("\"count\": 20", "\"count\": 20.5")).find("robots.count: expected an integer"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"center\": [-0.8, -0.1]", "\"center\": [-0.8]")).find("patches[1].center: expected [x, y]"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"patches\": [", "\"patches\": {\"a\": [")).find("line"), std::string::npos);
  EXPECT_NE(error_of(sca_with("\"position\": [0, 1.25, 0.75]", "\"position\": [0, 1.25]")).find("lights[0].position: expected [x, y, z]"),
            std::string::npos);
}

TEST(TaskFile, BadValuesAreNamed) {
  EXPECT_NE(error_of(sca_with("\"color\": \"white\"", "\"color\": \"red\"")).find("patches[0].color: expected \"black\" or \"white\", got \"red\""),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"shape\": \"dodecagon\"", "\"shape\": \"square\"")).find("arena.shape: expected \"dodecagon\""),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("automode-studio-task/1", "automode-studio-task/2")).find("format: expected"), std::string::npos);
  EXPECT_NE(error_of(sca_with("\"direction\": \"max\"", "\"direction\": \"up\"")).find("objective.direction"), std::string::npos);
  EXPECT_NE(error_of(sca_with("\"measure\": \"count_in_region\"", "\"measure\": \"count\"")).find("objective.measure: expected one of"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"kind\": \"uniform_disc\"", "\"kind\": \"grid\"")).find("robots.placement.kind"), std::string::npos);
  EXPECT_NE(error_of(sca_with("\"conformance\": \"paper-4.1.1\"", "\"conformance\": \"strict\"")).find("conformance: expected"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"tick_s\": 0.1", "\"tick_s\": 0.07")).find("duration_s: expected a whole number of ticks"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"radius\": 0.3, \"color\"", "\"radius\": -0.3, \"color\"")).find("patches[1].radius: expected a positive"),
            std::string::npos);
}

TEST(TaskFile, PaperConstraintsAreEnforced) {
  const std::string four_patches = sca_with(
      "{\"shape\": \"circle\", \"center\": [0.8, -0.1], \"radius\": 0.3, \"color\": \"black\"}",
      "{\"shape\": \"circle\", \"center\": [0.8, -0.1], \"radius\": 0.3, \"color\": \"black\"},\n"
      "    {\"shape\": \"circle\", \"center\": [0, 0.8], \"radius\": 0.2, \"color\": \"white\"}");
  EXPECT_NE(error_of(four_patches).find("patches: expected at most 3 patches"), std::string::npos);
  EXPECT_NE(error_of(sca_with("\"center\": [-0.8, -0.1], \"radius\": 0.3", "\"center\": [-0.8, -0.1], \"radius\": 0.35"))
                .find("patches[1].radius: expected a diameter of at most 0.6 m"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"position\": [0, 1.25, 0.75]", "\"position\": [0, -1.25, 0.75]"))
                .find("lights[0].position: expected a light outside the south side"),
            std::string::npos);
  EXPECT_NE(error_of(sca_with("\"size\": [0.65, 0.05], \"height\": 0.05", "\"size\": [0.05, 0.05], \"height\": 0.9"))
                .find("obstacles[0].height: expected 0.05 m"),
            std::string::npos);
  const std::string e = error_of(sca_with("\"duration_s\": 120", "\"duration_s\": 100"));
  EXPECT_EQ(e.rfind("bad.json: duration_s: expected 120 s", 0), 0u) << e;
  EXPECT_NE(e.find("paper-4.1.1"), std::string::npos);
}

TEST(TaskFile, LegacyReportsButDoesNotEnforce) {
  std::string text = sca_with("\"duration_s\": 120", "\"duration_s\": 100");
  text.replace(text.find("\"conformance\": \"paper-4.1.1\""), 28, "\"conformance\": \"legacy\"");
  Expected<TaskDefinition> t = parse_task_json(text, "x.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->ticks(), 1000);
}

TEST(TaskFile, MalformedJsonGivesLineAndColumn) {
  // drop the comma at the end of line 3: the next token, "duration_s" (ending at column 14), is unexpected
  const std::string e = error_of(sca_with("\"defined_by\": \"E1\",", "\"defined_by\": \"E1\""));
  EXPECT_EQ(e.rfind("bad.json: line 4, column 14: malformed JSON", 0), 0u) << e;
  EXPECT_EQ(error_of("{\n  \"id\": tru\n}").rfind("bad.json: line 2, column", 0), 0u);
}

// issue 14 F2: 1e999 was an uncaught JSON exception (SIGABRT)
TEST(TaskFile, NumberBeyondADoubleIsAMessageNotACrash) {
  const std::string e = error_of(sca_with("\"duration_s\": 120", "\"duration_s\": 1e999"));
  EXPECT_EQ(e.rfind("bad.json: line ", 0), 0u) << e;
  EXPECT_NE(e.find("number out of range: 1e999"), std::string::npos) << e;
  EXPECT_NE(error_of("").find("line 1, column 1"), std::string::npos);
  EXPECT_EQ(error_of("[1, 2]"), "bad.json: expected an object, got array");
}

TEST(TaskFile, HalfPlanePatchForm) {
  std::string text = embedded("foraging.json");
  Expected<TaskDefinition> t = parse_task_json(text, "foraging.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_EQ(t->patches.size(), 3u);
  const auto& h = std::get<HalfPlane>(t->patches[2].shape);
  EXPECT_DOUBLE_EQ(h.y, -0.6);
  EXPECT_TRUE(h.below);
  EXPECT_EQ(t->patches[2].color, PatchColor::White);
  text.replace(text.find("\"side\": \"below\", \"color\""), 15, "\"side\": \"south\"");
  EXPECT_NE(error_of(text).find("patches[2].side: expected \"below\""), std::string::npos);
}

TEST(TaskFile, LoadsFromDiskAndReportsMissingFile) {
  Expected<TaskDefinition> t = load_task_file(AUTOMODE_SOURCE_DIR "/resources/tasks/sca.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->id, "SCA");
  Expected<TaskDefinition> missing = load_task_file("/nonexistent/task.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "/nonexistent/task.json: cannot open the task file");
  // issue 14 F3: a directory was an uncaught read exception
  const std::string dir = std::filesystem::temp_directory_path().string();
  auto directory = load_task_file(dir);
  ASSERT_FALSE(directory.ok());
  EXPECT_EQ(directory.error().message, dir + ": is a directory, not a file");
}

}  // namespace
}  // namespace automode
