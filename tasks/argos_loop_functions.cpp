#include "tasks/argos_loop_functions.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>

#include "core/util/number_format.h"
#include "tasks/objectives/area_perimeter_coverage.h"
#include "tasks/objectives/count_in_region.h"
#include "tasks/objectives/largest_component_coverage.h"
#include "tasks/objectives/region_grid.h"

namespace automode {

namespace {

// library and label names as the repository's CMakeLists.txt and REGISTER_LOOP_FUNCTIONS give them
const std::array<ArgosLoopFunction, 5> kLoopFunctions{{
    {"SCA", "chocolate_sca_loop_functions", "libchocolate_sca_loopfunc.so",
     "demiurge-project/experiments-loop-functions:loop-functions/chocolate/SCA/ChocolateSCALoopFunc.cpp", true},
    {"LCN", "chocolate_lcn_loop_functions", "libchocolate_lcn_loopfunc.so",
     "demiurge-project/experiments-loop-functions:loop-functions/chocolate/LCN/ChocolateLCNLoopFunc.cpp", false},
    {"CFA", "chocolate_cfa_loop_functions", "libchocolate_cfa_loopfunc.so",
     "demiurge-project/experiments-loop-functions:loop-functions/chocolate/CFA/ChocolateCFALoopFunc.cpp", false},
    {"SPC", "chocolate_spc_loop_functions", "libchocolate_spc_loopfunc.so",
     "demiurge-project/experiments-loop-functions:loop-functions/chocolate/SPC/ChocolateSPCLoopFunc.cpp", false},
    {"AAC", "chocolate_aac_loop_functions", "libchocolate_aac_loopfunc.so",
     "demiurge-project/experiments-loop-functions:loop-functions/chocolate/AAC/ChocolateAACLoopFunc.cpp", false},
}};

std::string num(double v) { return format_stream_default(std::fabs(v) < 1e-12 ? 0.0 : v); }
bool close(double a, double b) { return std::fabs(a - b) < 1e-9; }
bool close(Vec2 a, Vec2 b) { return close(a.x, b.x) && close(a.y, b.y); }

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

FloorPatch disc(double x, double y, double r, PatchColor c) { return {Circle{{x, y}, r}, c}; }
FloorPatch rect(double x, double y, double sx, double sy, PatchColor c) { return {OrientedBox{{x, y}, {sx, sy}, 0}, c}; }
Obstacle box(double x, double y, double sx, double sy, double h) { return {OrientedBox{{x, y}, {sx, sy}, 0}, h}; }

// what each loop function paints (GetFloorColor) and adds (Init), read from its code
struct Scene {
  std::vector<FloorPatch> patches;
  std::vector<Obstacle> obstacles;
};

Scene reference_scene(std::string_view id) {
  using enum PatchColor;
  if (id == "SCA")
    // the disc at x = −0.8 is "m_cCoordWhiteSpot" in the code but painted BLACK; walls 0.05 thick, 0.2 high
    return {{disc(0.8, -0.1, 0.3, Black), disc(-0.8, -0.1, 0.3, Black), rect(0, 0, 0.6, 0.15, White)},
            {box(0, -0.1, 0.65, 0.05, 0.2), box(-0.3125, -0.025, 0.05, 0.2, 0.2), box(0.3125, -0.025, 0.05, 0.2, 0.2)}};
  if (id == "CFA") return {{disc(0.5, 0.5, 0.3, Black), disc(0.5, -0.5, 0.3, Black), disc(-0.5, 0, 0.3, Black)}, {}};
  if (id == "SPC") return {{rect(-0.6, 0, 0.6, 0.6, White), disc(0.6, 0, 0.3, Black)}, {}};
  if (id == "AAC") return {{disc(0, 0.6, 0.3, Black), disc(0, -0.6, 0.3, White)}, {}};
  return {};  // LCN: uniform gray floor
}

bool same_shape(const Region& a, const Region& b) {
  if (a.index() != b.index()) return false;
  if (auto* c = std::get_if<Circle>(&a)) {
    const auto& d = std::get<Circle>(b);
    return close(c->center, d.center) && close(c->radius, d.radius);
  }
  if (auto* r = std::get_if<OrientedBox>(&a)) {
    const auto& s = std::get<OrientedBox>(b);
    return close(r->center, s.center) && close(r->size, s.size) && close(r->yaw, s.yaw);
  }
  if (auto* h = std::get_if<HalfPlane>(&a)) {
    const auto& g = std::get<HalfPlane>(b);
    return close(h->y, g.y) && h->below == g.below;
  }
  const auto& p = std::get<Polygon>(a).vertices;
  const auto& q = std::get<Polygon>(b).vertices;
  return p.size() == q.size() && std::equal(p.begin(), p.end(), q.begin(), [](Vec2 u, Vec2 v) { return close(u, v); });
}

bool same_patch(const FloorPatch& a, const FloorPatch& b) { return a.color == b.color && same_shape(a.shape, b.shape); }

const Obstacle* same_footprint(const std::vector<Obstacle>& list, const Obstacle& o) {
  for (const Obstacle& r : list)
    if (same_shape(Region{r.footprint}, Region{o.footprint})) return &r;
  return nullptr;
}

void floor_differences(const Scene& ref, const TaskDefinition& task, std::vector<std::string>& out) {
  for (const FloorPatch& r : ref.patches)
    if (std::none_of(task.patches.begin(), task.patches.end(), [&](const FloorPatch& t) { return same_patch(r, t); }))
      out.push_back("floor: the loop function paints a " + describe_patch(r) + ", which the task does not have");
  for (const FloorPatch& t : task.patches)
    if (std::none_of(ref.patches.begin(), ref.patches.end(), [&](const FloorPatch& r) { return same_patch(r, t); }))
      out.push_back("floor: the task has a " + describe_patch(t) + ", which the loop function does not paint");
  if (!close(task.floor_base, kLuminanceGray))
    out.push_back("floor: the task's base luminance is " + num(task.floor_base) + "; the loop function paints gray");
}

void obstacle_differences(const Scene& ref, const TaskDefinition& task, std::vector<std::string>& out) {
  for (const Obstacle& r : ref.obstacles) {
    const Obstacle* t = same_footprint(task.obstacles, r);
    if (!t)
      out.push_back("obstacles: the loop function adds a " + describe_obstacle(r) + ", which the task does not have");
    else if (!close(t->height, r.height))
      out.push_back("obstacles: the loop function's box " + describe_region(Region{r.footprint}) + " is " + num(r.height) +
                    " m high, the task's " + num(t->height) + " m (a box higher than 0.052 m blocks RAB, and a "
                    "high one shadows the light)");
  }
}

// the objective the loop function computes, against the task's measure and parameters
void objective_differences(std::string_view id, const TaskDefinition& task, std::vector<std::string>& out) {
  const ObjectiveDefinition* def = task.objective.definition.get();
  const std::string ours = "the task: " + task.objective.measure;
  if (id == "SCA" || id == "AAC") {
    const Region expected = id == "SCA" ? Region{OrientedBox{{0, 0}, {0.6, 0.15}, 0}} : Region{Circle{{0, 0.6}, 0.3}};
    auto* count = dynamic_cast<const CountInRegion*>(def);
    const bool same = count && same_shape(count->params().region, expected) &&
                      count->params().aggregate == CountAggregate::SumOverTicks && count->params().from_tick == 1 &&
                      task.objective.direction == Direction::Max;
    if (!same)
      out.push_back("objective: the loop function adds, after every tick, the robots in the " +
                    describe_region(expected) + " (maximised); " + (count ? count->describe() : ours));
  } else if (id == "LCN") {
    auto* lcn = dynamic_cast<const LargestComponentCoverage*>(def);
    if (!lcn) {
      out.push_back("objective: the loop function measures the area covered by the largest network; " + ours);
      return;
    }
    const auto& p = lcn->params();
    if (!close(p.connect_radius, 0.35) || !close(p.cover_radius, 0.25))
      out.push_back("objective: the loop function links robots closer than 0.35 m and covers 0.25 m around each "
                    "(the paper's values swapped); the task: connect " + num(p.connect_radius) + " m, cover " +
                    num(p.cover_radius) + " m");
    if (!close(p.clip_disc_radius, task.placement.radius_m))
      out.push_back("objective: the loop function clips the covered area to the disc of radius dist_radius = " +
                    num(task.placement.radius_m) + " m; the task clips to " +
                    (p.clip_disc_radius > 0 ? "the disc of radius " + num(p.clip_disc_radius) + " m" : std::string("the arena")));
    if (p.tie_break != ComponentTieBreak::First)
      out.push_back("objective: among equally large networks the loop function takes the first found; the task the "
                    "one covering the largest area");
    out.push_back("objective: the loop function estimates the area by Monte Carlo (ceil(box area x 100000) points in "
                  "the network's bounding box, whose maxima start at 0 instead of minus infinity); the task uses a "
                  "grid of h = " + num(p.grid_h) + " m");
  } else if (id == "CFA") {
    out.push_back("objective: the loop function's sampling loop assigns instead of accumulating, so its mean is the "
                  "last sample / 10000 and its score is about 250 almost always; the task averages over the arena");
    out.push_back("objective: the loop function draws points with a uniform polar radius in [0, dist_radius], which "
                  "over-weights the centre; the task uses a uniform grid over the arena interior");
    out.push_back("objective: the loop function reports (2.5 - E[d]) x 100, clipped at 0, to maximise; the task "
                  "reports E[d] in metres, to minimise");
  } else if (id == "SPC") {
    if (auto* spc = dynamic_cast<const AreaPerimeterCoverage*>(def)) {
      const auto& p = spc->params();
      if (!close(p.tolerance, 0.04) || !close(p.c_a, 0.08) || !close(p.c_p, 0.06) || !close(p.fallback_area, 0.85) ||
          !close(p.fallback_perimeter, 0.6))
        out.push_back("objective: the loop function uses perimeter tolerance 0.04, c_a 0.08, c_p 0.06, fallbacks "
                      "0.85 and 0.6; " + spc->describe());
    } else {
      out.push_back("objective: the loop function computes E[d_a]/0.08 + E[d_p]/0.06; " + ours);
    }
    out.push_back("objective: the loop function estimates E[d_a] and E[d_p] from 1000 random points each and counts "
                  "robots on the square's border as inside; the task uses grid quadrature and the open square, and "
                  "flags major failures");
    out.push_back("objective: the stock target runner negates every score as if larger were better, which would "
                  "maximise SPC the wrong way (UNCERTAIN whether the published runs used another runner)");
  }
}

void light_notes(std::string_view id, std::vector<std::string>& out) {
  // lights are not set by the loop functions but by the scenario file; this export writes the task's
  if (id == "SCA")
    out.push_back("light: the public scenario experiments/chocolate/chocolate_sca_visu.xml (KenN7/argos3-AutoMoDe, "
                  "demiurge-project/ARGoS3-NEAT) has (0, 1.5, 0.4), I = 2; this file has the task's light (the paper's, as in "
                  "demiurge-project/ARGoS3-NEAT:misc/config/sca.xml)");
  if (id == "AAC")
    out.push_back("light: the public scenario experiments/chocolate/chocolate_aac_visu.xml (KenN7/argos3-AutoMoDe, "
                  "demiurge-project/ARGoS3-NEAT) has (0, -1.5, 0.4), I = 3, near the white disc, against the paper; this file has the task's light");
}

}  // namespace

std::span<const ArgosLoopFunction> argos_loop_functions() { return kLoopFunctions; }

const ArgosLoopFunction* find_argos_loop_function(const TaskDefinition& task) {
  const std::string id = lower(task.id);
  for (const ArgosLoopFunction& l : kLoopFunctions) {
    const std::string key = lower(l.task_id);
    if (id == key || id.starts_with(key + "-")) return &l;
  }
  return nullptr;
}

std::string describe_patch(const FloorPatch& patch) {
  return std::string(patch.color == PatchColor::Black ? "black " : "white ") + describe_region(patch.shape);
}

std::string describe_obstacle(const Obstacle& obstacle) {
  return "box " + describe_region(Region{obstacle.footprint}) + ", " + num(obstacle.height) + " m high";
}

std::vector<Obstacle> loop_function_obstacles(const ArgosLoopFunction& loop) {
  return loop.adds_obstacles ? reference_scene(loop.task_id).obstacles : std::vector<Obstacle>{};
}

bool added_by_loop_function(const ArgosLoopFunction& loop, const Obstacle& obstacle) {
  return loop.adds_obstacles && same_footprint(reference_scene(loop.task_id).obstacles, obstacle) != nullptr;
}

std::vector<std::string> loop_function_differences(const ArgosLoopFunction& loop, const TaskDefinition& task) {
  std::vector<std::string> out;
  const Scene ref = reference_scene(loop.task_id);
  floor_differences(ref, task, out);
  obstacle_differences(ref, task, out);
  objective_differences(loop.task_id, task, out);
  light_notes(loop.task_id, out);
  out.push_back("placement: CoreLoopFunctions re-places every e-puck at Init and Reset, uniform in the disc of "
                "radius dist_radius = " + num(task.placement.radius_m) + " m from ARGoS's random stream, up to 1000 "
                "tries per robot; the starting poses differ from the studio's run with the same seed, and the poses "
                "written in this file are overridden");
  return out;
}

}  // namespace automode
