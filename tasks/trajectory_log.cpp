#include "tasks/trajectory_log.h"

#include <cmath>
#include <map>
#include <sstream>

#include "core/geometry/vec2.h"
#include "core/util/csv.h"
#include "core/util/number_format.h"

namespace automode {

namespace {

std::vector<std::string_view> split_csv(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  for (size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      std::string_view f = line.substr(start, i - start);
      while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
      while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) f.remove_suffix(1);
      out.push_back(f);
      start = i + 1;
    }
  }
  return out;
}

struct Sample {
  bool present = false;
  Pose pose;
};

}  // namespace

Expected<ResampledPoses> read_pose_log(std::string_view text, const std::string& source, const TaskDefinition& task,
                                       const PoseLogOptions& options) {
  const int n = task.robot_count;
  const double reach = task.dodecagon().circumradius() + kPoseLogArenaMargin;
  const int T = task.ticks();
  const double h = task.tick_s;
  auto where = [&](int line) { return source + ":" + std::to_string(line) + ": "; };

  // samples[k][robot] for sample index k = 0..T (t = k·h)
  std::vector<std::vector<Sample>> samples(T + 1, std::vector<Sample>(n));
  std::istringstream in{std::string(without_utf8_bom(text))};
  std::string line;
  int line_no = 0;
  int col_t = -1, col_robot = -1, col_x = -1, col_y = -1, col_theta = -1;
  size_t columns = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    auto fields = split_csv(line);
    if (!header) {
      for (size_t c = 0; c < fields.size(); ++c) {
        if (fields[c] == "t") col_t = static_cast<int>(c);
        else if (fields[c] == "robot") col_robot = static_cast<int>(c);
        else if (fields[c] == "x") col_x = static_cast<int>(c);
        else if (fields[c] == "y") col_y = static_cast<int>(c);
        else if (fields[c] == "theta") col_theta = static_cast<int>(c);
        else if (fields[c] != "state")
          return Error{where(line_no) + "unknown column '" + std::string(fields[c]) +
                       "': expected the header t,robot,x,y,theta[,state]"};
      }
      if (col_t < 0 || col_robot < 0 || col_x < 0 || col_y < 0 || col_theta < 0)
        return Error{where(line_no) + "expected the header t,robot,x,y,theta[,state]"};
      columns = fields.size();
      header = true;
      continue;
    }
    if (fields.size() != columns)
      return Error{where(line_no) + "expected " + std::to_string(columns) + " fields, got " + std::to_string(fields.size())};
    auto num = [&](int c, const char* name) -> Expected<double> {
      auto v = parse_real(fields[c]);
      if (!v) return Error{where(line_no) + "column " + name + ": expected a number, got '" + std::string(fields[c]) + "'"};
      return *v;
    };
    auto t = num(col_t, "t");
    if (!t) return t.error();
    auto robot = parse_integral(fields[col_robot]);
    if (!robot || *robot < 1 || *robot > n)
      return Error{where(line_no) + "column robot: expected a robot id 1.." + std::to_string(n) + ", got '" +
                   std::string(fields[col_robot]) + "'"};
    auto x = num(col_x, "x");
    if (!x) return x.error();
    auto y = num(col_y, "y");
    if (!y) return y.error();
    auto theta = num(col_theta, "theta");
    if (!theta) return theta.error();
    // angles beyond 2π, or positions beyond the arena by far, mean other units (degrees, mm, cm)
    // or a camera frame without its transform
    if (std::fabs(*theta) > 2 * std::numbers::pi + 1e-6)
      return Error{where(line_no) + "theta " + std::string(fields[col_theta]) + ": expected radians in [-2π, 2π]"};
    const Pose pose = options.transform.apply({*x, *y, *theta});
    if (!(std::hypot(pose.x, pose.y) <= reach)) {
      const std::string raw = "(" + std::string(fields[col_x]) + ", " + std::string(fields[col_y]) + ")";
      const std::string arena = options.transform.is_identity()
                                    ? raw
                                    : raw + " (arena frame (" + format_shortest(pose.x) + ", " + format_shortest(pose.y) + "))";
      return Error{where(line_no) + "position " + arena + " is outside the arena (at most " +
                   format_shortest(std::round(reach * 1000) / 1000) + " m from the centre): expected metres in the arena frame" +
                   (options.transform.is_identity() ? " (centimetres? a camera frame without its metadata transform?)"
                                                    : " after the metadata's transform")};
    }
    const double k_real = *t / h;
    const long k = std::lround(k_real);
    if (std::fabs(*t - k * h) > 0.020 || k < 0 || k > T)
      return Error{where(line_no) + "t " + std::string(fields[col_t]) + ": expected a sample time k·" +
                   format_shortest(h) + " s (±20 ms) within 0.." + format_shortest(task.duration_s)};
    Sample& s = samples[k][*robot - 1];
    if (s.present)
      return Error{where(line_no) + "robot " + std::to_string(*robot) + " has two samples at t = " + format_shortest(k * h)};
    s = {true, pose};
  }
  if (!header) return Error{source + ": empty file: expected the header t,robot,x,y,theta[,state]"};

  // fill gaps of up to 5 missing samples; t = 0 is optional (recorded runs start at tick 1)
  ResampledPoses out;
  auto long_gap = [&](std::string message) -> Expected<ResampledPoses> {
    if (!options.long_gaps_mark_incomplete) return Error{std::move(message)};
    ResampledPoses incomplete;
    incomplete.incomplete = std::move(message);
    return incomplete;
  };
  for (int r = 0; r < n; ++r) {
    int last = -1;
    for (int k = 0; k <= T; ++k) {
      if (!samples[k][r].present) continue;
      const int gap = last < 0 ? k - 1 : k - last - 1;  // missing ticks 1..k−1 before the first sample
      if (gap > 5)
        return long_gap(source + ": robot " + std::to_string(r + 1) + " has no sample for " + std::to_string(gap) +
                        " consecutive ticks before t = " + format_shortest(k * h) + " s: at most 5 are interpolated");
      if (last >= 0 && gap > 0) {
        const Pose a = samples[last][r].pose, b = samples[k][r].pose;
        const double dtheta = wrap_signed(b.theta - a.theta);
        for (int m = last + 1; m < k; ++m) {
          const double f = static_cast<double>(m - last) / (k - last);
          samples[m][r] = {true, {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), wrap_signed(a.theta + f * dtheta)}};
          ++out.interpolated_samples;
        }
      } else if (last < 0 && gap > 0) {
        for (int m = 1; m < k; ++m) samples[m][r] = samples[k][r];  // hold the first sample backwards
        out.interpolated_samples += gap;
      }
      last = k;
    }
    if (last < 0) return long_gap(source + ": robot " + std::to_string(r + 1) + " has no sample");
    if (T - last > 5)
      return long_gap(source + ": robot " + std::to_string(r + 1) + " has no sample after t = " + format_shortest(last * h) +
                      " s: the log must reach t = " + format_shortest(task.duration_s) + " s (at most 5 missing samples)");
    for (int m = last + 1; m <= T; ++m) {
      samples[m][r] = samples[last][r];
      ++out.interpolated_samples;
    }
  }
  out.ticks.resize(T);
  for (int t = 1; t <= T; ++t) {
    out.ticks[t - 1].resize(n);
    for (int r = 0; r < n; ++r) out.ticks[t - 1][r] = samples[t][r].pose;
  }
  return out;
}

ObjectiveResult score_poses(const TaskDefinition& task, const ResampledPoses& poses) {
  auto measure = task.objective.definition->start(task.robot_count, static_cast<int>(poses.ticks.size()));
  for (size_t t = 0; t < poses.ticks.size(); ++t) measure->observe(static_cast<int>(t + 1), poses.ticks[t]);
  return measure->finish();
}

}  // namespace automode
