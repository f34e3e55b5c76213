#include "tasks/objectives/objective_factory.h"

#include <array>
#include <cmath>
#include <numbers>

#include "core/util/json_document.h"
#include "core/util/message_text.h"
#include "core/util/number_format.h"
#include "tasks/objectives/area_perimeter_coverage.h"
#include "tasks/objectives/count_in_region.h"
#include "tasks/objectives/foraging_deliveries.h"
#include "tasks/objectives/largest_component_coverage.h"
#include "tasks/objectives/max_region_fraction.h"
#include "tasks/objectives/mean_distance_to_allowed_robot.h"
#include "tasks/region_json.h"

namespace automode {

namespace {

constexpr std::array<std::string_view, 6> kMeasures = {
    "count_in_region",          "max_region_fraction",
    "foraging_deliveries",      "largest_component_coverage",
    "mean_distance_to_allowed_robot", "area_perimeter_coverage"};

std::string measure_list() {
  std::string s;
  for (std::string_view m : kMeasures) s += (s.empty() ? "" : ", ") + std::string(m);
  return s;
}

// a number in [lo, hi], or the default when absent
double ranged(const JsonObject& o, std::string_view key, double fallback, double lo, double hi, bool open_lo = false) {
  const double v = o.number(key, fallback);
  if ((open_lo ? v <= lo : v < lo) || v > hi)
    o.fail(key, "expected a number in " + std::string(open_lo ? "(" : "[") + format_stream_default(lo) + ", " +
                    format_stream_default(hi) + "], got " + format_stream_default(v));
  return v;
}

// grid_h, refused before any grid is built when the arena would hold too many points for memory
// (issue 14, F5: a 100 m arena at 1 mm grew by 60 MB/s)
double grid_h(const JsonObject& o, double fallback, double arena_side) {
  constexpr double kMaxGridPoints = 1e7;
  const double h = ranged(o, "grid_h", fallback, 0.001, 0.1);
  const double across = arena_side / std::sin(std::numbers::pi / 12);  // the dodecagon's circumscribed diameter
  const double points = (across / h) * (across / h);
  if (!(points <= kMaxGridPoints))
    o.fail("grid_h", format_stream_default(h) + " on an arena of side " + format_stream_default(arena_side) + " m gives " +
                         format_stream_default(points) + " grid points (expected at most 10000000: a larger grid_h or a smaller arena)");
  return h;
}

std::shared_ptr<const ObjectiveDefinition> count_in_region(const JsonObject& o) {
  o.allow_only({"measure", "direction", "region", "aggregate", "from_tick"});
  CountInRegionParams p;
  p.region = json_region(o.required("region"), o.field_path("region"));
  const std::string agg = o.string("aggregate");
  if (agg == "sum_over_ticks") p.aggregate = CountAggregate::SumOverTicks;
  else if (agg == "final") p.aggregate = CountAggregate::Final;
  else if (agg == "final_fraction") p.aggregate = CountAggregate::FinalFraction;
  else o.fail("aggregate", "expected \"sum_over_ticks\", \"final\" or \"final_fraction\", got \"" + message_excerpt(agg) + "\"");
  p.from_tick = o.integer("from_tick", 1);
  if (p.from_tick < 1) o.fail("from_tick", "expected an integer ≥ 1");
  return std::make_shared<CountInRegion>(std::move(p));
}

std::shared_ptr<const ObjectiveDefinition> max_region_fraction(const JsonObject& o) {
  o.allow_only({"measure", "direction", "regions"});
  MaxRegionFractionParams p;
  p.regions = json_region_list(o.required("regions"), o.field_path("regions"));
  return std::make_shared<MaxRegionFraction>(std::move(p));
}

std::shared_ptr<const ObjectiveDefinition> foraging_deliveries(const JsonObject& o) {
  o.allow_only({"measure", "direction", "sources", "nest"});
  ForagingDeliveriesParams p;
  p.sources = json_region_list(o.required("sources"), o.field_path("sources"));
  p.nest = json_region(o.required("nest"), o.field_path("nest"));
  return std::make_shared<ForagingDeliveries>(std::move(p));
}

std::shared_ptr<const ObjectiveDefinition> largest_component_coverage(const JsonObject& o, double arena_side) {
  o.allow_only({"measure", "direction", "connect_radius", "cover_radius", "clip", "grid_h", "tie_break"});
  LargestComponentCoverageParams p;
  p.arena_side = arena_side;
  p.connect_radius = ranged(o, "connect_radius", p.connect_radius, 0, 10, true);
  p.cover_radius = ranged(o, "cover_radius", p.cover_radius, 0, 10, true);
  p.grid_h = grid_h(o, p.grid_h, arena_side);
  const std::string clip = o.string("clip", "arena");
  if (clip != "arena") {
    std::optional<double> r;
    if (clip.rfind("disc:", 0) == 0) r = parse_real(std::string_view(clip).substr(5));
    if (!r || !(*r > 0)) o.fail("clip", "expected \"arena\" or \"disc:R\" with R > 0, got \"" + message_excerpt(clip) + "\"");
    p.clip_disc_radius = *r;
  }
  const std::string tie = o.string("tie_break", "largest_area");
  if (tie == "largest_area") p.tie_break = ComponentTieBreak::LargestArea;
  else if (tie == "first") p.tie_break = ComponentTieBreak::First;
  else o.fail("tie_break", "expected \"largest_area\" or \"first\", got \"" + message_excerpt(tie) + "\"");
  return std::make_shared<LargestComponentCoverage>(p);
}

std::shared_ptr<const ObjectiveDefinition> mean_distance(const JsonObject& o, double arena_side) {
  o.allow_only({"measure", "direction", "forbidden", "domain", "grid_h", "fallback_distance", "quadrature"});
  MeanDistanceToAllowedRobotParams p;
  p.arena_side = arena_side;
  const nlohmann::json& forbidden = o.array("forbidden");
  for (size_t i = 0; i < forbidden.size(); ++i)
    p.forbidden.push_back(json_region(forbidden[i], json_index_path(o.field_path("forbidden"), i)));
  if (const nlohmann::json* d = o.optional("domain")) {
    if (d->is_string()) {
      if (d->get<std::string>() != "arena") o.fail("domain", "expected \"arena\" or a region object");
    } else {
      p.domain = json_region(*d, o.field_path("domain"));
    }
  }
  p.grid_h = grid_h(o, p.grid_h, arena_side);
  p.fallback_distance = ranged(o, "fallback_distance", p.fallback_distance, 0, 1e6);
  const std::string q = o.string("quadrature", "grid");
  if (q.rfind("montecarlo", 0) == 0)
    o.fail("quadrature", "\"" + q + "\" is not supported: Monte-Carlo quadrature needs the run's MEASURE stream, "
                         "which ObjectiveDefinition::start does not receive; use \"grid\"");
  if (q != "grid") o.fail("quadrature", "expected \"grid\", got \"" + message_excerpt(q) + "\"");
  auto def = std::make_shared<MeanDistanceToAllowedRobot>(std::move(p));
  if (def->points().size() == 0) o.fail("domain", "expected a domain containing grid points inside the arena");
  return def;
}

std::shared_ptr<const ObjectiveDefinition> area_perimeter(const JsonObject& o, double arena_side) {
  o.allow_only({"measure", "direction", "square", "circle", "tolerance", "c_a", "c_p", "fallback_area",
                "fallback_perimeter", "grid_h", "circle_points"});
  AreaPerimeterCoverageParams p;
  p.arena_side = arena_side;
  p.square = json_region(o.required("square"), o.field_path("square"));
  p.circle = json_circle(o.required("circle"), o.field_path("circle"));
  p.tolerance = ranged(o, "tolerance", p.tolerance, 0, 10);
  p.c_a = ranged(o, "c_a", p.c_a, 0, 1e6, true);
  p.c_p = ranged(o, "c_p", p.c_p, 0, 1e6, true);
  p.fallback_area = ranged(o, "fallback_area", p.fallback_area, 0, 1e6);
  p.fallback_perimeter = ranged(o, "fallback_perimeter", p.fallback_perimeter, 0, 1e6);
  p.grid_h = grid_h(o, p.grid_h, arena_side);
  p.circle_points = o.integer("circle_points", p.circle_points);
  if (p.circle_points < 1 || p.circle_points > 1000000) o.fail("circle_points", "expected an integer in [1, 1000000]");
  auto def = std::make_shared<AreaPerimeterCoverage>(std::move(p));
  if (def->square_points().size() == 0) o.fail("square", "expected a region containing grid points inside the arena");
  return def;
}

}  // namespace

std::span<const std::string_view> objective_measure_names() { return kMeasures; }

std::optional<Direction> natural_direction(std::string_view measure) {
  if (measure == "mean_distance_to_allowed_robot" || measure == "area_perimeter_coverage") return Direction::Min;
  for (std::string_view m : kMeasures)
    if (m == measure) return Direction::Max;
  return std::nullopt;
}

ObjectiveSpec make_objective(const JsonObject& o, double arena_side) {
  ObjectiveSpec spec;
  spec.measure = o.string("measure");
  const std::string dir = o.string("direction");
  if (dir == "max") spec.direction = Direction::Max;
  else if (dir == "min") spec.direction = Direction::Min;
  else o.fail("direction", "expected \"max\" or \"min\", got \"" + message_excerpt(dir) + "\"");
  const std::string& m = spec.measure;
  if (m == "count_in_region") spec.definition = count_in_region(o);
  else if (m == "max_region_fraction") spec.definition = max_region_fraction(o);
  else if (m == "foraging_deliveries") spec.definition = foraging_deliveries(o);
  else if (m == "largest_component_coverage") spec.definition = largest_component_coverage(o, arena_side);
  else if (m == "mean_distance_to_allowed_robot") spec.definition = mean_distance(o, arena_side);
  else if (m == "area_perimeter_coverage") spec.definition = area_perimeter(o, arena_side);
  else o.fail("measure", "expected one of " + measure_list() + ", got \"" + message_excerpt(m) + "\"");
  return spec;
}

Expected<ObjectiveSpec> parse_objective_json(std::string_view text, const std::string& source_name, double arena_side) {
  nlohmann::json j = parse_json_or_discarded(text);
  if (j.is_discarded()) return Error{source_name + ": malformed JSON"};
  try {
    return make_objective(JsonObject(j, ""), arena_side);
  } catch (const JsonFieldError& e) {
    return Error{source_name + ": " + (e.path.empty() ? "" : e.path + ": ") + e.message};
  }
}

std::string describe_objective(const ObjectiveDefinition& d) {
  if (auto* p = dynamic_cast<const CountInRegion*>(&d)) return p->describe();
  if (auto* p = dynamic_cast<const MaxRegionFraction*>(&d)) return p->describe();
  if (auto* p = dynamic_cast<const ForagingDeliveries*>(&d)) return p->describe();
  if (auto* p = dynamic_cast<const LargestComponentCoverage*>(&d)) return p->describe();
  if (auto* p = dynamic_cast<const MeanDistanceToAllowedRobot*>(&d)) return p->describe();
  if (auto* p = dynamic_cast<const AreaPerimeterCoverage*>(&d)) return p->describe();
  return d.measure_name() + " (user measure)";
}

}  // namespace automode
