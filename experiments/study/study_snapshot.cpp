#include "experiments/study/study_snapshot.h"

#include <nlohmann/json.hpp>
#include "core/util/json_document.h"

namespace automode {

namespace {

using json = nlohmann::json;

json parsed(const std::string& text) {
  json j = parse_json_or_discarded(text);
  return j.is_discarded() ? json(text) : j;
}

std::string shorten(const json& j) {
  std::string s = j.dump();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

// the first JSON path at which two documents differ
std::string first_difference(const json& a, const json& b, const std::string& path) {
  if (a == b) return "";
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      const std::string p = path.empty() ? it.key() : path + "." + it.key();
      if (!b.contains(it.key())) return p + " (absent now)";
      std::string d = first_difference(it.value(), b[it.key()], p);
      if (!d.empty()) return d;
    }
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key())) return (path.empty() ? it.key() : path + "." + it.key()) + " (new)";
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (size_t i = 0; i < a.size(); ++i) {
      std::string d = first_difference(a[i], b[i], path + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
  }
  return (path.empty() ? "the top level" : path) + " (" + shorten(a) + " then, " + shorten(b) + " now)";
}

}  // namespace

std::string snapshot_json(const StudySnapshot& s) {
  json tasks = json::object();
  for (const auto& [key, text] : s.task_texts) tasks[key] = parsed(text);
  json designs = json::array();
  for (const DesignRow& r : s.fixed_designs)
    designs.push_back({{"method", r.method}, {"task", r.task}, {"kind", r.kind}, {"source", r.source}, {"design_hash", r.design_hash},
                       {"design", r.design}});
  json j = {{"format", kStudySnapshotFormat},
            {"source", s.source},
            {"base_dir", s.base_dir},
            {"version", s.version},
            {"study", parsed(s.study_text)},
            {"tasks", tasks},
            {"fixed_designs", designs}};
  j["pseudo_reality_profile"] = s.pseudo_reality_profile.empty() ? json(nullptr) : parsed(s.pseudo_reality_profile);
  return j.dump(2) + "\n";
}

Expected<StudySnapshot> parse_snapshot(const std::string& text, const std::string& source) {
  const json j = parse_json_or_discarded(text);
  if (j.is_discarded() || !j.is_object() || json_value_or(j, "format", "") != kStudySnapshotFormat)
    return Error{source + ": not a study run (expected a JSON object of format " + std::string(kStudySnapshotFormat) + ")"};
  StudySnapshot s;
  try {
    s.source = j.at("source").get<std::string>();
    s.base_dir = j.at("base_dir").get<std::string>();
    s.version = j.at("version").get<std::string>();
    s.study_text = j.at("study").dump();
    for (auto it = j.at("tasks").begin(); it != j.at("tasks").end(); ++it) s.task_texts[it.key()] = it.value().dump();
    for (const json& d : j.at("fixed_designs"))
      s.fixed_designs.push_back({d.at("method").get<std::string>(), d.at("task").get<std::string>(), d.at("kind").get<std::string>(),
                                 d.at("source").get<std::string>(), d.at("design_hash").get<std::string>(),
                                 d.at("design").get<std::string>()});
    if (!j.at("pseudo_reality_profile").is_null()) s.pseudo_reality_profile = j.at("pseudo_reality_profile").dump();
  } catch (const json::exception& e) {
    return Error{source + ": corrupted study run: " + e.what()};
  }
  return s;
}

std::string snapshot_difference(const StudySnapshot& a, const StudySnapshot& b) {
  std::string d = first_difference(parsed(a.study_text), parsed(b.study_text), "");
  if (!d.empty()) return "the study file differs at " + d;
  for (const auto& [key, text] : a.task_texts) {
    auto it = b.task_texts.find(key);
    if (it == b.task_texts.end()) return "the task " + key + " is no longer in the study";
    d = first_difference(parsed(text), parsed(it->second), "");
    if (!d.empty()) return "the task " + key + " differs at " + d;
  }
  for (const auto& [key, text] : b.task_texts)
    if (!a.task_texts.count(key)) return "the task " + key + " is new";
  if (a.fixed_designs.size() != b.fixed_designs.size()) return "the human or reused designs differ in number";
  for (size_t i = 0; i < a.fixed_designs.size(); ++i) {
    const DesignRow &x = a.fixed_designs[i], &y = b.fixed_designs[i];
    if (x.method != y.method || x.task != y.task || x.design_hash != y.design_hash)
      return "the design of " + y.method + " on " + y.task + " differs (" + x.design_hash + " then, " + y.design_hash + " now, from " +
             y.source + ")";
  }
  d = first_difference(parsed(a.pseudo_reality_profile.empty() ? "null" : a.pseudo_reality_profile),
                       parsed(b.pseudo_reality_profile.empty() ? "null" : b.pseudo_reality_profile), "");
  if (!d.empty()) return "the pseudo-reality profile differs at " + d;
  return "";
}

}  // namespace automode
