// Tracking-log import (protocol-and-analysis.md §4.2): metadata side file, camera → arena
// transform applied before resampling, gaps interpolated up to 5 samples, longer gaps mark the run
// incomplete, and every kind of bad input is refused naming the file and line or field.
#include "tasks/tracking_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <sstream>

#include "core/util/number_format.h"
#include "tasks/task_catalog.h"
#include "tasks/trajectory_log.h"

namespace automode {
namespace {

TaskDefinition aac() {
  auto t = find_task("aac");
  EXPECT_TRUE(t.ok());
  return *t;
}

// AAC: F = Σ_t robots on the black disc (0, 0.6), r = 0.3. Robots 1..10 sit on it, 11..20 sit
// below it, every robot turning slowly: F = 10 × 1200 = 12000.
Pose synthetic_pose(int robot, int tick) {
  const double theta = wrap_signed(0.01 * tick + robot);
  if (robot <= 10) return {-0.2 + 0.04 * robot, 0.6 + 0.01 * (robot % 3), theta};
  return {-0.5 + 0.05 * robot, -0.4, theta};
}

using Keep = std::function<bool(int robot, int tick)>;

/// t,robot,x,y,theta for ticks 1..T of `pose`, mapped through `to_log` (arena → file frame)
std::string make_log(const Keep& keep = {}, const SimilarityTransform& to_log = {},
                     const std::function<Pose(int, int)>& pose = synthetic_pose) {
  std::string csv = "t,robot,x,y,theta\n";
  for (int t = 1; t <= 1200; ++t)
    for (int r = 1; r <= 20; ++r) {
      if (keep && !keep(r, t)) continue;
      const Pose p = to_log.apply(pose(r, t));
      csv += format_shortest(t / 10.0) + "," + std::to_string(r) + "," + format_shortest(p.x) + "," +
             format_shortest(p.y) + "," + format_shortest(p.theta) + "\n";
    }
  return csv;
}

const SimilarityTransform kCamera{0.0025, 0.3, -1.15, -1.70};  // camera → arena

TrackingMetadata metadata(std::optional<SimilarityTransform> transform = std::nullopt) {
  return {"AAC", "Chocolate", "55990815765123d1", 3, "2025-01-15", transform};
}

Expected<TrackedRun> import(const std::string& csv, const std::string& meta = "") {
  return import_tracking_text(csv, "run.csv", meta, "run.json", aac());
}

void expect_error(const Expected<TrackedRun>& r, const std::string& expected) {
  ASSERT_FALSE(r.ok()) << "accepted; expected: " << expected;
  EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
}

// ---------------------------------------------------------------------------------------------

TEST(SimilarityTransform, AppliesScaleRotationTranslationAndInverts) {
  const SimilarityTransform t{2, std::numbers::pi / 2, 1, -1};
  const Pose p = t.apply({1, 0, 0.5});
  EXPECT_NEAR(p.x, 1, 1e-12);  // (1, 0) → rotated (0, 1) → scaled (0, 2) → (1, 1)
  EXPECT_NEAR(p.y, 1, 1e-12);
  EXPECT_NEAR(p.theta, 0.5 + std::numbers::pi / 2, 1e-12);
  const Pose back = t.inverse().apply(p);
  EXPECT_NEAR(back.x, 1, 1e-12);
  EXPECT_NEAR(back.y, 0, 1e-12);
  EXPECT_NEAR(back.theta, 0.5, 1e-12);
  const Pose q{0.123456789, -0.987654321, 3.0};
  EXPECT_EQ(SimilarityTransform{}.apply(q), q);  // the identity is exact
}

TEST(TrackingImport, ArenaFrameLogScoresWithTheTasksObjective) {
  auto r = import(make_log());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->score, 12000);
  EXPECT_EQ(r->ticks, 1200);
  EXPECT_EQ(r->interpolated_samples, 0);
  EXPECT_FALSE(r->incomplete);
  EXPECT_FALSE(r->metadata.has_value());
}

// issue 14 F9: a byte order mark before the header read as an unknown first column
TEST(TrackingImport, AByteOrderMarkBeforeTheHeaderIsIgnored) {
  auto r = import("\xEF\xBB\xBF" + make_log());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->score, 12000);
}

TEST(TrackingImport, CameraFrameIsMappedByTheMetadataTransformBeforeResampling) {
  const std::string camera_log = make_log({}, kCamera.inverse());
  auto r = import(camera_log, tracking_metadata_json(metadata(kCamera)));
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->score, 12000);
  ASSERT_TRUE(r->metadata.has_value());
  EXPECT_EQ(r->metadata->method, "Chocolate");
  EXPECT_EQ(r->metadata->run_index, 3);
  ASSERT_TRUE(r->metadata->transform.has_value());
  EXPECT_EQ(*r->metadata->transform, kCamera);
  // the resampled poses are the arena poses (up to rounding in the round trip)
  PoseLogOptions o;
  o.transform = kCamera;
  auto poses = read_pose_log(camera_log, "run.csv", aac(), o);
  ASSERT_TRUE(poses.ok()) << poses.error().message;
  for (int t : {1, 600, 1200})
    for (int r2 : {1, 20}) {
      const Pose e = synthetic_pose(r2, t), g = poses->ticks[t - 1][r2 - 1];
      EXPECT_NEAR(g.x, e.x, 1e-12);
      EXPECT_NEAR(g.y, e.y, 1e-12);
      EXPECT_NEAR(std::fabs(wrap_signed(g.theta - e.theta)), 0, 1e-12);
    }
  // the same pixels without the transform are not metres in the arena
  expect_error(import(camera_log), "run.csv:2: position (");
  expect_error(import(camera_log), "expected metres in the arena frame");
  // a metadata file without a transform means the log is in the arena frame
  auto plain = import(make_log(), tracking_metadata_json(metadata()));
  ASSERT_TRUE(plain.ok()) << plain.error().message;
  EXPECT_EQ(plain->score, 12000);
}

TEST(TrackingImport, GapsOfUpToFiveSamplesAreInterpolated) {
  // robot 11 walks straight east at 1 mm per tick; robot 12 turns across ±π
  auto moving = [](int robot, int tick) {
    if (robot == 11) return Pose{-0.6 + 0.001 * tick, -0.4, 0};
    if (robot == 12) return Pose{0.3, -0.4, wrap_signed(3.0 + 0.05 * tick)};
    return synthetic_pose(robot, tick);
  };
  auto keep = [](int robot, int tick) {
    if (robot == 11) return tick < 100 || tick > 104;  // 5 missing
    if (robot == 12) return tick != 3;                   // θ 3.10 → 3.20 wraps; 3.15 lies across π
    if (robot == 1) return tick > 2;                     // the first 2 missing: held backwards
    if (robot == 2) return tick < 1199;                  // the last 2 missing: held forwards
    return true;
  };
  const std::string log = make_log(keep, {}, moving);
  auto poses = read_pose_log(log, "gaps.csv", aac());
  ASSERT_TRUE(poses.ok()) << poses.error().message;
  EXPECT_EQ(poses->interpolated_samples, 5 + 1 + 2 + 2);
  for (int t = 100; t <= 104; ++t) EXPECT_NEAR(poses->ticks[t - 1][10].x, -0.6 + 0.001 * t, 1e-12) << t;
  EXPECT_NEAR(std::fabs(wrap_signed(poses->ticks[2][11].theta - 3.15)), 0, 1e-12) << "shortest arc, not through 0";
  EXPECT_EQ(poses->ticks[0][0], synthetic_pose(1, 3));
  EXPECT_EQ(poses->ticks[1199][1], synthetic_pose(2, 1198));
  auto r = import(log);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->interpolated_samples, 10);
  EXPECT_EQ(r->score, 12000);
}

TEST(TrackingImport, GapsBeyondFiveSamplesMakeTheRunIncomplete) {
  const std::string log = make_log([](int robot, int tick) { return robot != 7 || tick < 500 || tick > 505; });
  auto r = import(log);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->incomplete);
  EXPECT_TRUE(std::isnan(r->score));
  EXPECT_EQ(r->flags, std::vector<std::string>{"incomplete"});
  EXPECT_NE(r->incomplete_reason.find("run.csv: robot 7 has no sample for 6 consecutive ticks"), std::string::npos)
      << r->incomplete_reason;
  // read on its own (as `score` of a recorded run), the same log is an error
  auto poses = read_pose_log(log, "run.csv", aac());
  ASSERT_FALSE(poses.ok());
  EXPECT_NE(poses.error().message.find("at most 5 are interpolated"), std::string::npos);
  // a robot that ends early, or never appears
  auto early = import(make_log([](int robot, int tick) { return robot != 4 || tick <= 1190; }));
  ASSERT_TRUE(early.ok());
  EXPECT_TRUE(early->incomplete);
  EXPECT_NE(early->incomplete_reason.find("robot 4 has no sample after t = 119"), std::string::npos);
  auto absent = import(make_log([](int robot, int) { return robot != 20; }));
  ASSERT_TRUE(absent.ok());
  EXPECT_TRUE(absent->incomplete);
  EXPECT_NE(absent->incomplete_reason.find("robot 20 has no sample"), std::string::npos);
}

TEST(TrackingImport, BadLinesAreRefusedNamingFileAndLine) {
  const std::string header = "t,robot,x,y,theta\n";
  expect_error(import(header + "0.1,21,0,0,0\n"), "run.csv:2: column robot: expected a robot id 1..20, got '21'");
  expect_error(import(header + "0.1,0,0,0,0\n"), "run.csv:2: column robot");
  expect_error(import(header + "0.1,1,0,0,0\n0.1,robot2,0,0,0\n"), "run.csv:3: column robot");
  // centimetres and millimetres are beyond the arena; degrees beyond 2π
  expect_error(import(header + "0.1,1,35,60,0\n"), "run.csv:2: position (35, 60) is outside the arena");
  expect_error(import(header + "0.1,1,0.1,0.2,0\n0.2,1,1.40,0,0\n"), "run.csv:3: position (1.40, 0)");
  expect_error(import(header + "0.1,1,0,0,90\n"), "run.csv:2: theta 90: expected radians");
  // malformed lines
  expect_error(import(header + "0.1,1,0,0\n"), "run.csv:2: expected 5 fields, got 4");
  expect_error(import(header + "0.1,1,0,zero,0\n"), "run.csv:2: column y: expected a number, got 'zero'");
  expect_error(import(header + "0.1,1,0,nan,0\n"), "run.csv:2: column y: expected a number");
  expect_error(import(header + "0.15,1,0,0,0\n"), "run.csv:2: t 0.15: expected a sample time");
  expect_error(import(header + "0.1,1,0,0,0\n0.1,1,0,0,0\n"), "run.csv:3: robot 1 has two samples at t = 0.1");
  expect_error(import("time,id,x,y,heading\n"), "run.csv:1: unknown column 'time'");
  expect_error(import(""), "run.csv: empty file");
}

TEST(TrackingImport, MetadataMustNameTheTaskScored) {
  TrackingMetadata m = metadata();
  m.task = "SCA";
  expect_error(import(make_log(), tracking_metadata_json(m)), "run.json: field task: the log is of task \"SCA\", not of AAC");
  m.task = "aac";  // ids compare case-insensitively
  EXPECT_TRUE(import(make_log(), tracking_metadata_json(m)).ok());
}

TEST(TrackingImport, FilesAreReadAndMissingOnesNamed) {
  const std::string csv = ::testing::TempDir() + "tracking_import_run.csv";
  const std::string json = ::testing::TempDir() + "tracking_import_run.json";
  std::ofstream(csv) << make_log({}, kCamera.inverse());
  std::ofstream(json) << tracking_metadata_json(metadata(kCamera));
  auto r = import_tracking_log(csv, json, aac());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->score, 12000);
  auto no_csv = import_tracking_log("/nonexistent/run.csv", json, aac());
  ASSERT_FALSE(no_csv.ok());
  EXPECT_NE(no_csv.error().message.find("/nonexistent/run.csv: cannot read the tracking log"), std::string::npos);
  auto no_json = import_tracking_log(csv, "/nonexistent/run.json", aac());
  ASSERT_FALSE(no_json.ok());
  EXPECT_NE(no_json.error().message.find("/nonexistent/run.json: cannot read the tracking metadata"), std::string::npos);
  std::ofstream(json) << "";
  auto empty = import_tracking_log(csv, json, aac());
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("empty file"), std::string::npos);
  std::remove(csv.c_str());
  std::remove(json.c_str());
}

// ---------------------------------------------------------------------------------------------

TEST(TrackingMetadata, RoundTripWithAndWithoutTransform) {
  for (const TrackingMetadata& m : {metadata(), metadata(kCamera)}) {
    auto back = parse_tracking_metadata(tracking_metadata_json(m), "m.json");
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_TRUE(*back == m);
  }
  auto with_time = parse_tracking_metadata(
      R"({"format": "automode-studio-tracking/1", "task": "SCA", "method": "EvoStick", "design": "d1",
          "run_index": 0, "date": "2024-11-30T14:05:00Z"})",
      "m.json");
  ASSERT_TRUE(with_time.ok()) << with_time.error().message;
  EXPECT_EQ(with_time->date, "2024-11-30T14:05:00Z");
}

TEST(TrackingMetadata, ErrorsNameTheField) {
  const std::string ok_prefix = R"("format": "automode-studio-tracking/1", "task": "AAC", "method": "M", "design": "D")";
  struct Case {
    std::string json;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"{" + ok_prefix + R"(, "date": "2025-01-15"})", "m.json: field run_index: "},
      {"{" + ok_prefix + R"(, "run_index": -1, "date": "2025-01-15"})", "field run_index: expected an integer ≥ 0"},
      {"{" + ok_prefix + R"(, "run_index": 1.5, "date": "2025-01-15"})", "field run_index"},
      {"{" + ok_prefix + R"(, "run_index": 1, "date": "15/01/2025"})", "field date: expected an ISO 8601 date"},
      {"{" + ok_prefix + R"(, "run_index": 1, "date": "2025-13-01"})", "field date"},
      {"{" + ok_prefix + R"(, "run_index": 1, "date": "2025-01-15", "camera": 1})", "field camera: unknown field"},
      {"{" + ok_prefix + R"(, "run_index": 1, "date": "2025-01-15", "transform": {"scale": 0, "rotation": 0, "tx": 0, "ty": 0}})",
       "field transform.scale: expected a positive number"},
      {"{" + ok_prefix + R"(, "run_index": 1, "date": "2025-01-15", "transform": {"scale": 1, "rotation": 0, "tx": 0}})",
       "field transform.ty"},
      {"{" + ok_prefix + R"(, "run_index": 1, "date": "2025-01-15", "transform": {"scale": "1", "rotation": 0, "tx": 0, "ty": 0}})",
       "field transform.scale: expected a number"},
      {R"({"format": "automode-studio-tracking/9", "task": "AAC", "method": "M", "design": "D", "run_index": 1, "date": "2025-01-15"})",
       "field format: expected \"automode-studio-tracking/1\""},
      {R"({"format": "automode-studio-tracking/1", "method": "M", "design": "D", "run_index": 1, "date": "2025-01-15"})",
       "field task"},
      {R"({"format": "automode-studio-tracking/1", "task": "AAC", "method": "M", "design": "D", "run_index": 1, )",
       "m.json: line 1, column 103: malformed JSON"},
      {R"({"format": "automode-studio-tracking/1", "run_index": 1e999})", "m.json: line 1, column 55: number out of range"},
  };
  for (const Case& c : cases) {
    auto m = parse_tracking_metadata(c.json, "m.json");
    ASSERT_FALSE(m.ok()) << c.json;
    EXPECT_EQ(m.error().message.rfind("m.json: ", 0), 0u) << m.error().message;
    EXPECT_NE(m.error().message.find(c.expected), std::string::npos) << m.error().message;
  }
}

}  // namespace
}  // namespace automode
