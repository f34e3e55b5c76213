#pragma once
/// Internal to automode_tasks: strict JSON field reading (every error names its field path) and
/// the JSON forms of regions. Includes nlohmann/json, so it must not be included outside tasks/.
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry/shapes.h"

namespace automode {

/// A user error in a JSON document: the field path (e.g. "patches[1].radius") and what was expected.
/// Thrown only inside tasks/ and turned into an Error at the public API.
struct JsonFieldError {
  std::string path;
  std::string message;
};

/// "a.b" or "a[2]" style path composition.
std::string json_child_path(const std::string& parent, std::string_view key);
std::string json_index_path(const std::string& parent, size_t index);
/// name of a JSON value's type for messages ("string", "number", "array", ...)
std::string json_type_name(const nlohmann::json& j);

[[noreturn]] void json_fail(const std::string& path, std::string message);

/// A JSON object read field by field; unknown fields and missing required ones are errors.
class JsonObject {
 public:
  JsonObject(const nlohmann::json& j, std::string path);

  const std::string& path() const { return path_; }
  std::string field_path(std::string_view key) const { return json_child_path(path_, key); }
  bool has(std::string_view key) const;
  /// every key must be one of `allowed`; the first other key is reported
  void allow_only(std::initializer_list<std::string_view> allowed) const;

  const nlohmann::json& required(std::string_view key) const;
  const nlohmann::json* optional(std::string_view key) const;

  double number(std::string_view key) const;
  double number(std::string_view key, double fallback) const;
  int integer(std::string_view key) const;
  int integer(std::string_view key, int fallback) const;
  std::string string(std::string_view key) const;
  std::string string(std::string_view key, const std::string& fallback) const;
  Vec2 vec2(std::string_view key) const;
  JsonObject object(std::string_view key) const;
  /// elements of an array field (empty when optional and absent)
  const nlohmann::json& array(std::string_view key) const;

  [[noreturn]] void fail(std::string_view key, std::string message) const;

 private:
  const nlohmann::json* j_;
  std::string path_;
};

double json_number(const nlohmann::json& j, const std::string& path);
int json_integer(const nlohmann::json& j, const std::string& path);
std::string json_string(const nlohmann::json& j, const std::string& path);
/// [x, y]
Vec2 json_vec2(const nlohmann::json& j, const std::string& path);

/// Region forms: {"shape":"circle","center":[x,y],"radius":r},
/// {"shape":"rectangle","center":[x,y],"size":[sx,sy],"yaw_deg":a} (yaw optional, 0),
/// {"shape":"polygon","vertices":[[x,y],...]} (≥ 3 vertices),
/// {"shape":"halfplane","y":c,"side":"below"|"above"} (below: y < c).
/// `extra` lists further keys the caller reads itself (e.g. "color" of a patch).
Region json_region(const nlohmann::json& j, const std::string& path,
                   std::initializer_list<std::string_view> extra = {});
/// {"center":[x,y],"radius":r}, "shape":"circle" optional
Circle json_circle(const nlohmann::json& j, const std::string& path);
/// a non-empty array of regions
std::vector<Region> json_region_list(const nlohmann::json& j, const std::string& path);

}  // namespace automode
