#include "tasks/region_json.h"
#include "core/util/message_text.h"

#include <cmath>
#include <numbers>

namespace automode {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string quoted_list(std::initializer_list<std::string_view> keys) {
  std::string out;
  for (std::string_view k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}
}  // namespace

std::string json_child_path(const std::string& parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  return parent + "." + std::string(key);
}

std::string json_index_path(const std::string& parent, size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

std::string json_type_name(const nlohmann::json& j) {
  if (j.is_number()) return "number";
  if (j.is_boolean()) return "boolean";
  return j.type_name();
}

void json_fail(const std::string& path, std::string message) { throw JsonFieldError{path, std::move(message)}; }

JsonObject::JsonObject(const nlohmann::json& j, std::string path) : j_(&j), path_(std::move(path)) {
  if (!j.is_object()) json_fail(path_, "expected an object, got " + json_type_name(j));
}

bool JsonObject::has(std::string_view key) const { return j_->contains(key); }

void JsonObject::allow_only(std::initializer_list<std::string_view> allowed) const {
  for (const auto& item : j_->items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || item.key() == a;
    if (!known) json_fail(field_path(item.key()), "unknown field (allowed here: " + quoted_list(allowed) + ")");
  }
}

const nlohmann::json& JsonObject::required(std::string_view key) const {
  auto it = j_->find(key);
  if (it == j_->end()) json_fail(field_path(key), "missing required field");
  return *it;
}

const nlohmann::json* JsonObject::optional(std::string_view key) const {
  auto it = j_->find(key);
  return it == j_->end() ? nullptr : &*it;
}

double JsonObject::number(std::string_view key) const { return json_number(required(key), field_path(key)); }
double JsonObject::number(std::string_view key, double fallback) const {
  const nlohmann::json* v = optional(key);
  return v ? json_number(*v, field_path(key)) : fallback;
}
int JsonObject::integer(std::string_view key) const { return json_integer(required(key), field_path(key)); }
int JsonObject::integer(std::string_view key, int fallback) const {
  const nlohmann::json* v = optional(key);
  return v ? json_integer(*v, field_path(key)) : fallback;
}
std::string JsonObject::string(std::string_view key) const { return json_string(required(key), field_path(key)); }
std::string JsonObject::string(std::string_view key, const std::string& fallback) const {
  const nlohmann::json* v = optional(key);
  return v ? json_string(*v, field_path(key)) : fallback;
}
Vec2 JsonObject::vec2(std::string_view key) const { return json_vec2(required(key), field_path(key)); }
JsonObject JsonObject::object(std::string_view key) const { return JsonObject(required(key), field_path(key)); }

const nlohmann::json& JsonObject::array(std::string_view key) const {
  const nlohmann::json& v = required(key);
  if (!v.is_array()) json_fail(field_path(key), "expected an array, got " + json_type_name(v));
  return v;
}

void JsonObject::fail(std::string_view key, std::string message) const { json_fail(field_path(key), std::move(message)); }

double json_number(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number()) json_fail(path, "expected a number, got " + json_type_name(j));
  double v = j.get<double>();
  if (!std::isfinite(v)) json_fail(path, "expected a finite number");
  return v;
}

int json_integer(const nlohmann::json& j, const std::string& path) {
  if (!j.is_number()) json_fail(path, "expected an integer, got " + json_type_name(j));
  double v = j.get<double>();
  if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 2e9)
    json_fail(path, "expected an integer, got " + j.dump());
  return static_cast<int>(v);
}

std::string json_string(const nlohmann::json& j, const std::string& path) {
  if (!j.is_string()) json_fail(path, "expected a string, got " + json_type_name(j));
  return j.get<std::string>();
}

Vec2 json_vec2(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    json_fail(path, "expected [x, y] (an array of 2 numbers), got " + j.dump());
  return {json_number(j[0], json_index_path(path, 0)), json_number(j[1], json_index_path(path, 1))};
}

Region json_region(const nlohmann::json& j, const std::string& path, std::initializer_list<std::string_view> extra) {
  JsonObject o(j, path);
  const std::string shape = o.string("shape");
  // the allowed keys depend on the shape; `extra` keys are read by the caller
  auto allow = [&](std::initializer_list<std::string_view> own) {
    std::vector<std::string_view> all(own);
    all.insert(all.end(), extra.begin(), extra.end());
    for (const auto& item : j.items()) {
      bool known = false;
      for (std::string_view a : all) known = known || item.key() == a;
      if (!known) {
        std::string list;
        for (std::string_view a : all) list += (list.empty() ? "" : ", ") + std::string(a);
        json_fail(o.field_path(item.key()), "unknown field for shape \"" + shape + "\" (allowed: " + list + ")");
      }
    }
  };
  if (shape == "circle") {
    allow({"shape", "center", "radius"});
    Circle c{o.vec2("center"), o.number("radius")};
    if (!(c.radius > 0)) o.fail("radius", "expected a positive radius");
    return c;
  }
  if (shape == "rectangle") {
    allow({"shape", "center", "size", "yaw_deg"});
    OrientedBox b{o.vec2("center"), o.vec2("size"), o.number("yaw_deg", 0.0) * kDegToRad};
    if (!(b.size.x > 0 && b.size.y > 0)) o.fail("size", "expected two positive sides");
    return b;
  }
  if (shape == "polygon") {
    allow({"shape", "vertices"});
    const nlohmann::json& vs = o.array("vertices");
    if (vs.size() < 3) o.fail("vertices", "expected at least 3 vertices");
    Polygon p;
    for (size_t i = 0; i < vs.size(); ++i) p.vertices.push_back(json_vec2(vs[i], json_index_path(o.field_path("vertices"), i)));
    return p;
  }
  if (shape == "halfplane") {
    allow({"shape", "y", "side"});
    HalfPlane h;
    h.y = o.number("y");
    const std::string side = o.string("side");
    if (side != "below" && side != "above") o.fail("side", "expected \"below\" (y < c) or \"above\" (y > c), got \"" + message_excerpt(side) + "\"");
    h.below = side == "below";
    return h;
  }
  o.fail("shape", "expected \"circle\", \"rectangle\", \"polygon\" or \"halfplane\", got \"" + message_excerpt(shape) + "\"");
}

Circle json_circle(const nlohmann::json& j, const std::string& path) {
  JsonObject o(j, path);
  o.allow_only({"shape", "center", "radius"});
  if (o.has("shape") && o.string("shape") != "circle") o.fail("shape", "expected \"circle\"");
  Circle c{o.vec2("center"), o.number("radius")};
  if (!(c.radius > 0)) o.fail("radius", "expected a positive radius");
  return c;
}

std::vector<Region> json_region_list(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array()) json_fail(path, "expected an array of regions, got " + json_type_name(j));
  if (j.empty()) json_fail(path, "expected at least one region");
  std::vector<Region> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(json_region(j[i], json_index_path(path, i)));
  return out;
}

}  // namespace automode
