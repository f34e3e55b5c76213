#include "tasks/task_file.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/util/json_document.h"
#include "core/util/message_text.h"
#include "core/util/number_format.h"
#include "core/util/text_file.h"
#include "tasks/objectives/objective_factory.h"
#include "tasks/region_json.h"
#include "tasks/task_validator.h"

namespace automode {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string fmt(double v) { return format_stream_default(v); }

double positive(const JsonObject& o, std::string_view key, double v) {
  if (!(v > 0)) o.fail(key, "expected a positive number, got " + fmt(v));
  return v;
}

double luminance_of(const JsonObject& o, std::string_view key) {
  const std::string s = o.string(key);
  if (s == "gray" || s == "grey") return kLuminanceGray;
  if (s == "black") return kLuminanceBlack;
  if (s == "white") return kLuminanceWhite;
  o.fail(key, "expected \"gray\", \"black\" or \"white\", got \"" + message_excerpt(s) + "\"");
}

ArenaSpec read_arena(const JsonObject& o) {
  o.allow_only({"shape", "side_m", "wall_thickness_m", "wall_height_m"});
  const std::string shape = o.string("shape");
  if (shape != "dodecagon") o.fail("shape", "expected \"dodecagon\", got \"" + message_excerpt(shape) + "\"");
  ArenaSpec a;
  a.side_m = positive(o, "side_m", o.number("side_m", a.side_m));
  a.wall_thickness_m = positive(o, "wall_thickness_m", o.number("wall_thickness_m", a.wall_thickness_m));
  a.wall_height_m = positive(o, "wall_height_m", o.number("wall_height_m", a.wall_height_m));
  return a;
}

FloorPatch read_patch(const nlohmann::json& j, const std::string& path) {
  JsonObject o(j, path);
  FloorPatch p;
  p.shape = json_region(j, path, {"color"});
  if (std::holds_alternative<Polygon>(p.shape))
    o.fail("shape", "expected \"circle\", \"rectangle\" or \"halfplane\" for a patch, got \"polygon\"");
  const std::string color = o.string("color");
  if (color == "black") p.color = PatchColor::Black;
  else if (color == "white") p.color = PatchColor::White;
  else o.fail("color", "expected \"black\" or \"white\", got \"" + message_excerpt(color) + "\"");
  return p;
}

LightSource read_light(const nlohmann::json& j, const std::string& path) {
  JsonObject o(j, path);
  o.allow_only({"position", "intensity"});
  const nlohmann::json& pos = o.required("position");
  if (!pos.is_array() || pos.size() != 3 || !pos[0].is_number() || !pos[1].is_number() || !pos[2].is_number())
    o.fail("position", "expected [x, y, z] (an array of 3 numbers), got " + pos.dump());
  LightSource l;
  l.x = json_number(pos[0], json_index_path(o.field_path("position"), 0));
  l.y = json_number(pos[1], json_index_path(o.field_path("position"), 1));
  l.z = json_number(pos[2], json_index_path(o.field_path("position"), 2));
  l.intensity = o.number("intensity");
  if (l.intensity < 0) o.fail("intensity", "expected a number ≥ 0, got " + fmt(l.intensity));
  return l;
}

Obstacle read_obstacle(const nlohmann::json& j, const std::string& path) {
  JsonObject o(j, path);
  o.allow_only({"center", "size", "height", "yaw_deg"});
  Obstacle ob;
  ob.footprint.center = o.vec2("center");
  ob.footprint.size = o.vec2("size");
  if (!(ob.footprint.size.x > 0 && ob.footprint.size.y > 0)) o.fail("size", "expected two positive sides");
  ob.footprint.yaw = o.number("yaw_deg", 0.0) * kDegToRad;
  ob.height = positive(o, "height", o.number("height", ob.height));
  return ob;
}

void read_robots(const JsonObject& o, TaskDefinition& t) {
  o.allow_only({"count", "placement"});
  t.robot_count = o.integer("count");
  if (t.robot_count < 1 || t.robot_count > 1000) o.fail("count", "expected an integer in [1, 1000]");
  if (!o.has("placement")) return;
  JsonObject p = o.object("placement");
  p.allow_only({"kind", "radius_m", "max_tries"});
  const std::string kind = p.string("kind");
  if (kind != "uniform_disc") p.fail("kind", "expected \"uniform_disc\", got \"" + message_excerpt(kind) + "\"");
  t.placement.radius_m = positive(p, "radius_m", p.number("radius_m", t.placement.radius_m));
  t.placement.max_tries = p.integer("max_tries", t.placement.max_tries);
  if (t.placement.max_tries < 1) p.fail("max_tries", "expected an integer ≥ 1");
}

RabSpec read_rab(const JsonObject& o) {
  o.allow_only({"range_m", "loss_probability"});
  RabSpec r;
  r.range_m = positive(o, "range_m", o.number("range_m", r.range_m));
  r.loss_probability = o.number("loss_probability", r.loss_probability);
  if (r.loss_probability < 0 || r.loss_probability > 1) o.fail("loss_probability", "expected a probability in [0, 1]");
  return r;
}

template <class F>
auto read_list(const JsonObject& o, std::string_view key, F read) {
  std::vector<decltype(read(nlohmann::json(), std::string()))> out;
  if (!o.has(key)) return out;
  const nlohmann::json& arr = o.array(key);
  for (size_t i = 0; i < arr.size(); ++i) out.push_back(read(arr[i], json_index_path(o.field_path(key), i)));
  return out;
}

TaskDefinition read_task(const nlohmann::json& j) {
  JsonObject o(j, "");
  o.allow_only({"format", "id", "name", "defined_by", "description", "duration_s", "tick_s", "arena", "floor_base",
                "patches", "lights", "obstacles", "robots", "rab", "objective", "conformance"});
  // required fields first, in the order of tasks.md §9, so a missing one is named
  for (std::string_view key : {"format", "id", "name", "duration_s", "tick_s", "arena", "floor_base", "robots", "objective"})
    o.required(key);
  const std::string format = o.string("format");
  if (format != kTaskFormat) o.fail("format", "expected \"" + std::string(kTaskFormat) + "\", got \"" + message_excerpt(format) + "\"");
  TaskDefinition t;
  t.id = o.string("id");
  if (t.id.empty() || t.id.find_first_of(" \t\r\n/\\") != std::string::npos)
    o.fail("id", "expected a non-empty id without spaces or slashes");
  t.name = o.string("name");
  t.defined_by = o.string("defined_by", "");
  t.description = o.string("description", "");
  t.duration_s = positive(o, "duration_s", o.number("duration_s"));
  t.tick_s = positive(o, "tick_s", o.number("tick_s"));
  const double ticks = t.duration_s / t.tick_s;
  if (std::fabs(ticks - std::round(ticks)) > 1e-6 * std::max(1.0, ticks))
    o.fail("duration_s", "expected a whole number of ticks of tick_s = " + fmt(t.tick_s) + " s, got " + fmt(ticks));
  t.arena = read_arena(o.object("arena"));
  t.floor_base = luminance_of(o, "floor_base");
  t.patches = read_list(o, "patches", read_patch);
  t.lights = read_list(o, "lights", read_light);
  t.obstacles = read_list(o, "obstacles", read_obstacle);
  read_robots(o.object("robots"), t);
  if (o.has("rab")) t.rab = read_rab(o.object("rab"));
  t.objective = make_objective(o.object("objective"), t.arena.side_m);
  t.conformance = o.string("conformance", "paper-4.1.1");
  if (t.conformance != "paper-4.1.1" && t.conformance != "legacy")
    o.fail("conformance", "expected \"paper-4.1.1\" or \"legacy\", got \"" + message_excerpt(t.conformance) + "\"");
  return t;
}


}  // namespace

Expected<TaskDefinition> parse_task_json(std::string_view text, const std::string& source_name) {
  auto document = parse_json_document(text, source_name);
  if (!document) return document.error();
  const nlohmann::json& j = *document;
  TaskDefinition task;
  try {
    task = read_task(j);
  } catch (const JsonFieldError& e) {
    return Error{source_name + ": " + (e.path.empty() ? "" : e.path + ": ") + e.message};
  } catch (const std::exception& e) {
    return Error{source_name + ": " + e.what()};
  }
  if (task.conformance == "paper-4.1.1") {
    std::string errors;
    for (const TaskIssue& issue : check_paper_constraints(task)) {
      if (!issue.error) continue;
      errors += (errors.empty() ? "" : "; ") + issue.field + ": " + issue.message;
    }
    if (!errors.empty())
      return Error{source_name + ": " + errors + " (conformance \"paper-4.1.1\"; use \"legacy\" to report only)"};
  }
  return task;
}

Expected<TaskDefinition> load_task_file(const std::string& path) {
  auto text = read_text_file(path, path + ": cannot open the task file");
  if (!text) return text.error();
  return parse_task_json(*text, path);
}

Direction task_json_direction(std::string_view text) {
  const nlohmann::json j = parse_json_or_discarded(text);
  if (!j.is_object() || !j.contains("objective") || !j["objective"].is_object()) return Direction::Max;
  return json_value_or(j["objective"], "direction", std::string("max")) == "min" ? Direction::Min : Direction::Max;
}

}  // namespace automode
