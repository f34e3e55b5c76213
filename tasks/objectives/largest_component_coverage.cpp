#include "tasks/objectives/largest_component_coverage.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "core/util/number_format.h"
#include "tasks/objectives/final_poses_measure.h"

namespace automode {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

LargestComponentCoverage::LargestComponentCoverage(LargestComponentCoverageParams params)
    : params_(params), arena_(params.arena_side) {}

std::unique_ptr<ObjectiveMeasure> LargestComponentCoverage::start(int robot_count, int) const {
  return std::make_unique<FinalPosesMeasure<LargestComponentCoverage>>(*this, robot_count);
}

bool LargestComponentCoverage::inside_clip(Vec2 p) const {
  const double r2 = length_squared(p);
  if (params_.clip_disc_radius > 0) return r2 <= params_.clip_disc_radius * params_.clip_disc_radius;
  // the inscribed disc is inside the dodecagon: skip the 12 half-plane tests there
  if (r2 <= arena_.apothem() * arena_.apothem() * (1 - 1e-12)) return true;
  return arena_.contains(p);
}

double LargestComponentCoverage::coverage_area(std::span<const Vec2> centres) const {
  if (centres.empty()) return 0;
  const double r = params_.cover_radius, h = params_.grid_h, r2 = r * r;
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (Vec2 c : centres) {
    min_x = std::min(min_x, c.x);
    min_y = std::min(min_y, c.y);
    max_x = std::max(max_x, c.x);
    max_y = std::max(max_y, c.y);
  }
  // the bounding box enlarged by r, cut into cells of side h from its lower corner
  const double x0 = min_x - r, y0 = min_y - r;
  const long cols = static_cast<long>(std::ceil((max_x + r - x0) / h - 1e-9));
  const long rows = static_cast<long>(std::ceil((max_y + r - y0) / h - 1e-9));
  std::vector<char> mark(static_cast<size_t>(cols), 0);
  long count = 0;
  for (long j = 0; j < rows; ++j) {
    const double y = y0 + (static_cast<double>(j) + 0.5) * h;
    long lo = cols, hi = -1;
    for (Vec2 c : centres) {
      const double dy = y - c.y;
      if (dy * dy > r2) continue;
      const double w = std::sqrt(r2 - dy * dy);
      // candidate columns, one cell of margin; the exact distance test decides
      const long i_lo = std::max(0L, static_cast<long>(std::floor((c.x - w - x0) / h - 0.5)) - 1);
      const long i_hi = std::min(cols - 1, static_cast<long>(std::ceil((c.x + w - x0) / h - 0.5)) + 1);
      for (long i = i_lo; i <= i_hi; ++i) {
        const double dx = x0 + (static_cast<double>(i) + 0.5) * h - c.x;
        if (dx * dx + dy * dy <= r2) mark[static_cast<size_t>(i)] = 1;
      }
      lo = std::min(lo, i_lo);
      hi = std::max(hi, i_hi);
    }
    for (long i = lo; i <= hi; ++i) {
      if (!mark[static_cast<size_t>(i)]) continue;
      mark[static_cast<size_t>(i)] = 0;
      if (inside_clip({x0 + (static_cast<double>(i) + 0.5) * h, y})) ++count;
    }
  }
  return static_cast<double>(count) * h * h;
}

double LargestComponentCoverage::evaluate(std::span<const Pose> poses) const {
  const int n = static_cast<int>(poses.size());
  if (n == 0) return 0;
  // union-find on the connect graph
  const double c2 = params_.connect_radius * params_.connect_radius;
  std::vector<int> parent(static_cast<size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double dx = poses[i].x - poses[j].x, dy = poses[i].y - poses[j].y;
      if (dx * dx + dy * dy < c2) parent[find_root(parent, i)] = find_root(parent, j);
    }
  std::vector<int> root(static_cast<size_t>(n)), size(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i) ++size[static_cast<size_t>(root[i] = find_root(parent, i))];
  const int largest = *std::max_element(size.begin(), size.end());
  // candidate components in order of their lowest robot index ("first found")
  std::vector<int> candidates;
  for (int i = 0; i < n; ++i) {
    const int r = root[i];
    if (size[r] == largest && std::find(candidates.begin(), candidates.end(), r) == candidates.end()) candidates.push_back(r);
  }
  std::vector<Vec2> members;
  double best = -1;
  for (int r : candidates) {
    members.clear();
    for (int i = 0; i < n; ++i)
      if (root[i] == r) members.push_back({poses[i].x, poses[i].y});
    const double a = coverage_area(members);
    if (a > best) best = a;
    if (params_.tie_break == ComponentTieBreak::First) break;
  }
  return best;
}

std::string LargestComponentCoverage::describe() const {
  auto f = [](double v) { return format_stream_default(v); };
  std::string s = "area of the largest network at the end (connect < " + f(params_.connect_radius) + " m, cover " +
                  f(params_.cover_radius) + " m, clip " +
                  (params_.clip_disc_radius > 0 ? "disc:" + f(params_.clip_disc_radius) : std::string("arena")) +
                  ", grid " + f(params_.grid_h) + " m";
  if (params_.tie_break == ComponentTieBreak::First) s += ", ties: first";
  return s + ")";
}

}  // namespace automode
