// automode score --task T --trajectory LOG.csv [--metadata LOG.json]: the hand-made tracking log of
// resources/tracking-logs scores to the run it was made from; bad tracking input is exit 2 with
// the file and line or field named (protocol-and-analysis.md §4.2).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::temp_path;

const std::string kF4 =
    "'--nstates 4 --s0 0 --rwm0 20 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 3 --p0x1 3 --w0x1 2.5 --s1 1 "
    "--n1 1 --n1x0 0 --c1x0 5 --p1x0 0.02 --s2 4 --att2 3 --n2 1 --n2x0 2 --c2x0 4 --p2x0 2 --w2x0 5 --s3 3 --n3 2 "
    "--n3x0 1 --c3x0 0 --p3x0 1 --n3x1 0 --c3x1 2 --p3x1 0.5'";
const std::string kExample = std::string(AUTOMODE_SOURCE_DIR) + "/resources/tracking-logs/aac-f4-seed5";

// the last line of `score` is the score alone
std::string last_line(const std::string& out) {
  std::string s = out;
  if (!s.empty() && s.back() == '\n') s.pop_back();
  return s.substr(s.rfind('\n') + 1);
}

int interpolated(const std::string& out) {
  const size_t at = out.find(" interpolated samples");
  size_t start = out.rfind(", ", at) + 2;
  return std::stoi(out.substr(start, at - start));
}

// resources/tracking-logs/aac-f4-seed5.csv was made from `automode record --task aac --fsm F4
// --seed 5`, which printed score 3003; 16 samples were dropped. Each interpolated sample can
// move one robot on or off the disc for one tick, so F could differ by at most 16; here the
// dropped robots did not cross the disc's edge during their gaps and the score is exactly 3003.
TEST(TrackingLogCli, ShippedExampleScoresAsTheRecordedRun) {
  auto r = run_cli("score --task aac --trajectory " + kExample + ".csv --metadata " + kExample + ".json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(last_line(r.out), "3003");
  EXPECT_EQ(interpolated(r.out), 16);
  EXPECT_NE(r.out.find("1200 ticks"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("design 55990815765123d1, run 0, 2025-01-15, camera frame transformed"), std::string::npos) << r.out;
  // in pixels without its transform it is not in metres
  auto raw = run_cli("score --task aac --trajectory " + kExample + ".csv");
  EXPECT_EQ(raw.exit_code, 2);
  EXPECT_NE(raw.err.find("aac-f4-seed5.csv:2: position ("), std::string::npos) << raw.err;
}

// The same conversion on a run recorded now by this build: camera frame, dropped samples,
// and the score of the tracking log against the evaluated score.
struct Row {
  std::string t;
  int robot;
  double x, y, theta;
};

std::vector<Row> read_record(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    Row r;
    std::string field;
    std::getline(s, r.t, ',');
    std::getline(s, field, ',');
    r.robot = std::stoi(field);
    std::getline(s, field, ',');
    r.x = std::stod(field);
    std::getline(s, field, ',');
    r.y = std::stod(field);
    std::getline(s, field, ',');
    r.theta = std::stod(field);
    rows.push_back(r);
  }
  return rows;
}

TEST(TrackingLogCli, RecordedRunInACameraFrameWithGapsScoresAsEvaluated) {
  const std::string recorded = temp_path("tracking_cli_record.csv");
  auto rec = run_cli("record --task aac --fsm " + kF4 + " --seed 5 -o " + recorded);
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  auto eval = run_cli("evaluate --task aac --fsm " + kF4 + " --seed 5 --runs 1 --format csv");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const std::string row = eval.out.substr(eval.out.find('\n') + 1);  // "5,<score>,<flags>"
  const double evaluated = std::stod(row.substr(2, row.find(',', 2) - 2));

  // camera → arena: p = s·R(φ)·q + t; the log holds q = R(−φ)(p − t)/s and θ − φ
  const double s = 0.002, phi = -1.1, tx = 1.3, ty = -0.4;
  const std::string metadata = temp_path("tracking_cli_log.json");
  std::ofstream(metadata) << R"({"format": "automode-studio-tracking/1", "task": "AAC", "method": "test",
    "design": "55990815765123d1", "run_index": 5, "date": "2025-02-01",
    "transform": {"scale": 0.002, "rotation": -1.1, "tx": 1.3, "ty": -0.4}})";
  auto write_log = [&](const std::string& path, bool with_gaps) {
    std::ofstream out(path);
    out.precision(17);
    out << "t,robot,x,y,theta\n";
    for (const Row& r : read_record(recorded)) {
      const double t = std::stod(r.t);
      // gaps of 5, 3 and 1 samples, and the first two samples of robot 9 (held backwards)
      if (with_gaps && ((r.robot == 2 && t > 40.05 && t < 40.55) || (r.robot == 11 && t > 70.05 && t < 70.35) ||
                        (r.robot == 19 && std::fabs(t - 99.9) < 0.01) || (r.robot == 9 && t < 0.25)))
        continue;
      const double dx = r.x - tx, dy = r.y - ty;
      const double qx = (std::cos(phi) * dx + std::sin(phi) * dy) / s;
      const double qy = (-std::sin(phi) * dx + std::cos(phi) * dy) / s;
      out << r.t << "," << r.robot << "," << qx << "," << qy << "," << std::remainder(r.theta - phi, 2 * std::numbers::pi) << "\n";
    }
  };
  const std::string exact = temp_path("tracking_cli_exact.csv"), gappy = temp_path("tracking_cli_gaps.csv");
  write_log(exact, false);
  write_log(gappy, true);
  auto e = run_cli("score --task aac --trajectory " + exact + " --metadata " + metadata);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_EQ(std::stod(last_line(e.out)), evaluated) << "only the transform: the same poses up to rounding";
  EXPECT_EQ(interpolated(e.out), 0);
  auto g = run_cli("score --task aac --trajectory " + gappy + " --metadata " + metadata);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_EQ(interpolated(g.out), 11);
  // F sums robots on the disc over ticks: an interpolated sample changes it by at most 1
  EXPECT_LE(std::fabs(std::stod(last_line(g.out)) - evaluated), 11.0) << g.out;
  for (const std::string& f : {recorded, metadata, exact, gappy}) std::remove(f.c_str());
}

TEST(TrackingLogCli, BadTrackingInputIsExitTwoNamingThePlace) {
  const std::string csv = temp_path("tracking_cli_bad.csv"), json = temp_path("tracking_cli_bad.json");
  auto score = [&](const std::string& text, const std::string& meta = "") {
    std::ofstream(csv) << text;
    std::string args = "score --task aac --trajectory " + csv;
    if (!meta.empty()) {
      std::ofstream(json) << meta;
      args += " --metadata " + json;
    }
    return run_cli(args);
  };
  auto expect_exit_2 = [](const testing::CliResult& r, const std::string& expected) {
    EXPECT_EQ(r.exit_code, 2) << expected;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  };
  const std::string header = "t,robot,x,y,theta\n";
  expect_exit_2(score(header + "0.1,1,0,0,0\n0.1,25,0,0,0\n"), "tracking_cli_bad.csv:3: column robot: expected a robot id 1..20");
  expect_exit_2(score(header + "0.1,1,-45.2,61.0,0\n"), "tracking_cli_bad.csv:2: position (-45.2, 61.0) is outside the arena");
  expect_exit_2(score(header + "0.1,1,0,0,0,7\n"), "tracking_cli_bad.csv:2: expected 5 fields, got 6");
  // a full log but robot 3 lost for 8 samples
  std::string gap = header;
  for (int t = 1; t <= 1200; ++t)
    for (int r = 1; r <= 20; ++r)
      if (r != 3 || t < 300 || t >= 308)
        gap += std::to_string(t / 10) + "." + std::to_string(t % 10) + "," + std::to_string(r) + ",0." +
               std::to_string(r % 10) + ",0,0\n";
  expect_exit_2(score(gap), "robot 3 has no sample for 8 consecutive ticks before t = 30.8 s");
  auto incomplete = score(gap);
  EXPECT_NE(incomplete.err.find("incomplete"), std::string::npos) << incomplete.err;
  const std::string meta_sca = R"({"format": "automode-studio-tracking/1", "task": "SCA", "method": "m", "design": "d",
                                   "run_index": 0, "date": "2025-01-01"})";
  expect_exit_2(score(gap, meta_sca), "tracking_cli_bad.json: field task: the log is of task \"SCA\", not of AAC");
  const std::string meta_bad = R"({"format": "automode-studio-tracking/1", "task": "AAC", "method": "m", "design": "d",
                                   "run_index": 0, "date": "2025-01-01", "transform": {"scale": -1, "rotation": 0, "tx": 0, "ty": 0}})";
  expect_exit_2(score(gap, meta_bad), "tracking_cli_bad.json: field transform.scale");
  auto missing = run_cli("score --task aac --trajectory " + csv + " --metadata /nonexistent/meta.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/meta.json"), std::string::npos) << missing.err;
  std::remove(csv.c_str());
  std::remove(json.c_str());
}

}  // namespace
}  // namespace automode
