#include "tasks/tracking_metadata.h"

#include <cctype>

#include "core/util/json_document.h"
#include "core/util/message_text.h"
#include "core/util/number_format.h"
#include "tasks/region_json.h"

namespace automode {

namespace {

constexpr const char* kFormat = "automode-studio-tracking/1";

// YYYY-MM-DD with a plausible month and day, optionally followed by 'T' or ' ' and a time
bool iso_date(const std::string& s) {
  if (s.size() < 10 || s[4] != '-' || s[7] != '-') return false;
  for (int i : {0, 1, 2, 3, 5, 6, 8, 9})
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  const int month = std::stoi(s.substr(5, 2)), day = std::stoi(s.substr(8, 2));
  if (month < 1 || month > 12 || day < 1 || day > 31) return false;
  return s.size() == 10 || s[10] == 'T' || s[10] == ' ';
}

TrackingMetadata read_metadata(const nlohmann::json& j) {
  JsonObject o(j, "");
  o.allow_only({"format", "task", "method", "design", "run_index", "date", "transform"});
  const std::string format = o.string("format");
  if (format != kFormat) o.fail("format", "expected \"" + std::string(kFormat) + "\", got \"" + message_excerpt(format) + "\"");
  TrackingMetadata m;
  m.task = o.string("task");
  if (m.task.empty()) o.fail("task", "expected a task id");
  m.method = o.string("method");
  m.design = o.string("design");
  m.run_index = o.integer("run_index");
  if (m.run_index < 0) o.fail("run_index", "expected an integer ≥ 0, got " + std::to_string(m.run_index));
  m.date = o.string("date");
  if (!iso_date(m.date)) o.fail("date", "expected an ISO 8601 date YYYY-MM-DD, got \"" + message_excerpt(m.date) + "\"");
  if (o.has("transform")) {
    JsonObject t = o.object("transform");
    t.allow_only({"scale", "rotation", "tx", "ty"});
    SimilarityTransform s;
    s.scale = t.number("scale");
    if (!(s.scale > 0)) t.fail("scale", "expected a positive number (arena metres per camera unit), got " + format_shortest(s.scale));
    s.rotation = t.number("rotation");
    s.tx = t.number("tx");
    s.ty = t.number("ty");
    m.transform = s;
  }
  return m;
}

}  // namespace

Expected<TrackingMetadata> parse_tracking_metadata(const std::string& json_text, const std::string& source) {
  auto document = parse_json_document(json_text, source);
  if (!document) return document.error();
  const nlohmann::json& j = *document;
  try {
    return read_metadata(j);
  } catch (const JsonFieldError& e) {
    return Error{source + ": " + (e.path.empty() ? "" : "field " + e.path + ": ") + e.message};
  }
}

std::string tracking_metadata_json(const TrackingMetadata& m) {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["task"] = m.task;
  j["method"] = m.method;
  j["design"] = m.design;
  j["run_index"] = m.run_index;
  j["date"] = m.date;
  if (m.transform)
    j["transform"] = {{"scale", m.transform->scale}, {"rotation", m.transform->rotation}, {"tx", m.transform->tx}, {"ty", m.transform->ty}};
  return j.dump(2) + "\n";
}

}  // namespace automode
