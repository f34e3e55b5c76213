#include "experiments/study/study.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/util/json_document.h"
#include "core/util/message_text.h"
#include "core/util/text_file.h"

namespace automode {

namespace {

using json = nlohmann::json;

// a user error at a JSON path, thrown inside this file only and turned into an Error
struct FieldError {
  std::string path;
  std::string message;
};

[[noreturn]] void fail(const std::string& path, std::string message) { throw FieldError{path, std::move(message)}; }

std::string child(const std::string& parent, const std::string& key) { return parent.empty() ? key : parent + "." + key; }
std::string index(const std::string& parent, size_t i) { return parent + "[" + std::to_string(i) + "]"; }

std::string type_name(const json& j) {
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  if (j.is_number()) return "a number";
  if (j.is_string()) return "a string";
  if (j.is_array()) return "an array";
  return "an object";
}

std::string joined(const std::vector<std::string>& items, const std::string& sep = ", ") {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

void allow_only(const json& o, const std::string& path, const std::vector<std::string>& allowed) {
  for (auto it = o.begin(); it != o.end(); ++it)
    if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
      fail(child(path, it.key()), "unknown field: expected one of " + joined(allowed));
}

const json& object_at(const json& parent, const std::string& path) {
  if (!parent.is_object()) fail(path, "expected an object, got " + type_name(parent));
  return parent;
}

std::string string_of(const json& j, const std::string& path, bool non_empty = true) {
  if (!j.is_string()) fail(path, "expected a string, got " + type_name(j));
  std::string s = j.get<std::string>();
  if (non_empty && s.empty()) fail(path, "expected a non-empty string");
  return s;
}

long long integer_of(const json& j, const std::string& path, long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  long long v = 0;
  if (j.is_number_unsigned()) {
    if (j.get<uint64_t>() > static_cast<uint64_t>(hi)) fail(path, "expected an integer in " + range + ", got " + message_excerpt(j.dump()));
    v = static_cast<long long>(j.get<uint64_t>());
  } else if (j.is_number_integer()) {
    v = j.get<long long>();
  } else if (j.is_number_float()) {
    const double d = j.get<double>();
    if (d != std::floor(d)) fail(path, "expected an integer, got " + j.dump());
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) fail(path, "expected an integer in " + range + ", got " + message_excerpt(j.dump()));
    v = static_cast<long long>(d);
  } else {
    fail(path, "expected an integer, got " + type_name(j));
  }
  if (v < lo || v > hi) fail(path, "expected an integer in " + range + ", got " + message_excerpt(j.dump()));
  return v;
}

bool boolean_of(const json& j, const std::string& path) {
  if (!j.is_boolean()) fail(path, "expected true or false, got " + type_name(j));
  return j.get<bool>();
}

std::vector<std::string> string_list(const json& j, const std::string& path, bool non_empty) {
  if (!j.is_array()) fail(path, "expected an array of strings, got " + type_name(j));
  if (non_empty && j.empty()) fail(path, "expected a non-empty array");
  std::vector<std::string> out;
  for (size_t i = 0; i < j.size(); ++i) {
    std::string s = string_of(j[i], index(path, i));
    if (std::find(out.begin(), out.end(), s) != out.end()) fail(index(path, i), "\"" + s + "\" is listed twice");
    out.push_back(s);
  }
  return out;
}

class Reader {
 public:
  Reader(Study& study) : s_(study) {}

  std::string resolve(const std::string& rel) const {
    const std::filesystem::path p(rel);
    if (p.is_absolute()) return p.lexically_normal().string();
    return (std::filesystem::path(s_.base_dir) / p).lexically_normal().string();
  }

  std::string known_tasks() const { return joined(s_.task_keys()); }

  const std::string& task_key(const std::string& key, const std::string& path) const {
    const StudyTask* t = s_.find_task(key);
    if (!t) fail(path, "\"" + key + "\" is not a task of the study (tasks: " + known_tasks() + ")");
    return t->key;
  }

  void read(const json& j) {
    object_at(j, "");
    allow_only(j, "", {"format", "name", "description", "seed", "tasks", "experts", "roles", "methods", "budgets", "reuse",
                       "assessment"});
    for (const char* key : {"format", "name", "seed", "tasks", "methods"})
      if (!j.contains(key)) fail(key, "missing: a study has format, name, seed, tasks and methods");
    const std::string format = string_of(j["format"], "format");
    if (format != kStudyFormat) fail("format", "expected \"" + std::string(kStudyFormat) + "\", got \"" + message_excerpt(format) + "\"");
    s_.name = string_of(j["name"], "name");
    if (s_.name.find_first_of("/\\\n\t") != std::string::npos) fail("name", "expected a name without slashes or control characters");
    if (j.contains("description")) s_.description = string_of(j["description"], "description", false);
    s_.seed = static_cast<uint64_t>(integer_of(j["seed"], "seed", 1, (1LL << 62)));
    read_tasks(j["tasks"]);
    if (j.contains("experts")) s_.experts = string_list(j["experts"], "experts", false);
    if (j.contains("roles")) read_roles(j["roles"]);
    if (j.contains("budgets")) read_budgets(j["budgets"]);
    read_methods(j["methods"]);
    if (j.contains("reuse")) read_reuse(j["reuse"]);
    if (j.contains("assessment")) read_assessment(j["assessment"]);
    // a human method that is not reused brings a design (or controller) for every task
    for (const StudyMethod& m : s_.methods) {
      if (m.reused || !m.human()) continue;
      const auto& files = m.kind == "c-human" ? m.designs : m.controllers;
      const char* field = m.kind == "c-human" ? "designs" : "controllers";
      for (const StudyTask& t : s_.tasks)
        if (!files.count(t.key))
          fail(child(m.place, field), "no " + std::string(m.kind == "c-human" ? "design" : "controller") + " for task " + t.key +
                                          " (give one per task, or reuse the method's designs from another study)");
    }
  }

 private:
  void read_tasks(const json& j) {
    if (!j.is_array() || j.empty()) fail("tasks", "expected a non-empty array of task ids or task files, got " + type_name(j));
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string path = index("tasks", i);
      StudyTask t;
      t.ref = string_of(j[i], path);
      t.key = study_task_key(t.ref);
      if (t.key.empty()) fail(path, "cannot name the task \"" + t.ref + "\": expected an id or a file name");
      const bool file = t.ref.find('/') != std::string::npos || t.ref.ends_with(".json");
      if (file) t.path = resolve(t.ref);
      for (size_t k = 0; k < s_.tasks.size(); ++k)
        if (s_.tasks[k].key == t.key)
          fail(path, "the task \"" + t.key + "\" is already tasks[" + std::to_string(k) + "]");
      s_.tasks.push_back(t);
    }
  }

  void check_expert(const json& j, const std::string& path, std::string& out) {
    out = string_of(j, path);
    if (std::find(s_.experts.begin(), s_.experts.end(), out) == s_.experts.end())
      fail(path, "\"" + out + "\" is not one of the experts (" + (s_.experts.empty() ? "none listed in \"experts\"" : joined(s_.experts)) + ")");
  }

  void read_roles(const json& j) {
    object_at(j, "roles");
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string path = child("roles", it.key());
      const std::string& key = task_key(it.key(), path);
      object_at(it.value(), path);
      allow_only(it.value(), path, {"defined_by", "u_human", "c_human"});
      StudyRoles r;
      if (it->contains("defined_by")) check_expert((*it)["defined_by"], child(path, "defined_by"), r.defined_by);
      if (it->contains("u_human")) check_expert((*it)["u_human"], child(path, "u_human"), r.u_human);
      if (it->contains("c_human")) check_expert((*it)["c_human"], child(path, "c_human"), r.c_human);
      s_.roles[key] = r;
    }
  }

  void read_budgets(const json& j) {
    object_at(j, "budgets");
    allow_only(j, "budgets", {"automatic_runs", "human_seconds"});
    if (j.contains("automatic_runs")) s_.automatic_budget = integer_of(j["automatic_runs"], "budgets.automatic_runs", 1, 100000000);
    if (j.contains("human_seconds")) {
      const json& h = j["human_seconds"];
      if (!h.is_number() || !(h.get<double>() > 0)) fail("budgets.human_seconds", "expected a positive number of seconds, got " + h.dump());
      s_.human_seconds = h.get<double>();
    }
  }

  void read_settings(const json& j, const std::string& path, StudyMethod& m) {
    object_at(j, path);
    if (m.kind == "vanilla") allow_only(j, path, {"min_survival"});
    else if (m.kind == "chocolate") allow_only(j, path, {"min_survival", "post_selection", "elitist"});
    else allow_only(j, path, {"uniform_mutation"});
    if (j.contains("min_survival")) m.settings.min_survival = static_cast<int>(integer_of(j["min_survival"], child(path, "min_survival"), 1, 1024));
    if (j.contains("post_selection")) m.settings.post_selection = boolean_of(j["post_selection"], child(path, "post_selection"));
    if (j.contains("elitist")) m.settings.elitist = boolean_of(j["elitist"], child(path, "elitist"));
    if (j.contains("uniform_mutation")) m.settings.uniform_mutation = boolean_of(j["uniform_mutation"], child(path, "uniform_mutation"));
  }

  std::map<std::string, std::string> file_map(const json& j, const std::string& path) {
    object_at(j, path);
    std::map<std::string, std::string> out;
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string p = child(path, it.key());
      const std::string& key = task_key(it.key(), p);
      out[key] = resolve(string_of(it.value(), p));
    }
    return out;
  }

  void read_methods(const json& j) {
    if (!j.is_array() || j.empty()) fail("methods", "expected a non-empty array of methods, got " + type_name(j));
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string path = index("methods", i);
      const json& o = object_at(j[i], path);
      StudyMethod m;
      m.place = path;
      if (!o.contains("name")) fail(child(path, "name"), "missing: every method has a name and a kind");
      if (!o.contains("kind")) fail(child(path, "kind"), "missing: expected one of " + joined(study_method_kinds()));
      m.name = string_of(o["name"], child(path, "name"));
      m.kind = string_of(o["kind"], child(path, "kind"));
      const auto& kinds = study_method_kinds();
      if (std::find(kinds.begin(), kinds.end(), m.kind) == kinds.end())
        fail(child(path, "kind"), "expected one of " + joined(kinds) + ", got \"" + message_excerpt(m.kind) + "\"");
      if (method_slug(m.name).empty()) fail(child(path, "name"), "expected a name with at least one letter or digit");
      for (const StudyMethod& other : s_.methods) {
        if (other.name == m.name) fail(child(path, "name"), "\"" + m.name + "\" is already the name of " + other.place);
        if (method_slug(other.name) == method_slug(m.name))
          fail(child(path, "name"), "\"" + m.name + "\" and " + other.place + " (\"" + other.name + "\") would share the directory name \"" +
                                        method_slug(m.name) + "\"");
      }
      if (m.automatic()) {
        allow_only(o, path, {"name", "kind", "budget", "settings"});
        for (const StudyTask& t : s_.tasks) m.budget[t.key] = s_.automatic_budget;
        if (o.contains("budget")) {
          const json& b = o["budget"];
          const std::string bp = child(path, "budget");
          if (b.is_object()) {
            m.budget_per_task = true;
            for (auto it = b.begin(); it != b.end(); ++it) {
              const std::string p = child(bp, it.key());
              m.budget[task_key(it.key(), p)] = integer_of(it.value(), p, 1, 100000000);
            }
            for (const StudyTask& t : s_.tasks)
              if (!b.contains(t.key)) fail(bp, "no budget for task " + t.key + " (give one per task, or one number for all)");
          } else {
            const long v = integer_of(b, bp, 1, 100000000);
            for (auto& [key, value] : m.budget) value = v;
          }
        }
        if (o.contains("settings")) read_settings(o["settings"], child(path, "settings"), m);
      } else {
        const char* files = m.kind == "c-human" ? "designs" : "controllers";
        allow_only(o, path, {"name", "kind", "designer", files});
        if (o.contains("designer")) m.designer = string_of(o["designer"], child(path, "designer"));
        if (o.contains(files)) (m.kind == "c-human" ? m.designs : m.controllers) = file_map(o[files], child(path, files));
      }
      s_.methods.push_back(std::move(m));
    }
  }

  void read_reuse(const json& j) {
    if (!j.is_array()) fail("reuse", "expected an array of {\"from\": DIR, \"methods\": [...]}, got " + type_name(j));
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string path = index("reuse", i);
      const json& o = object_at(j[i], path);
      allow_only(o, path, {"from", "methods"});
      if (!o.contains("from")) fail(child(path, "from"), "missing: the output directory of the study whose designs are reused");
      if (!o.contains("methods")) fail(child(path, "methods"), "missing: the names of the methods whose designs are reused");
      StudyReuse r;
      r.place = path;
      r.from = string_of(o["from"], child(path, "from"));
      r.path = resolve(r.from);
      r.methods = string_list(o["methods"], child(path, "methods"), true);
      for (size_t k = 0; k < r.methods.size(); ++k) {
        const std::string p = index(child(path, "methods"), k);
        StudyMethod* m = nullptr;
        for (StudyMethod& candidate : s_.methods)
          if (candidate.name == r.methods[k]) m = &candidate;
        if (!m) {
          std::vector<std::string> names;
          for (const StudyMethod& candidate : s_.methods) names.push_back(candidate.name);
          fail(p, "no method named \"" + r.methods[k] + "\" in the study (methods: " + joined(names) + ")");
        }
        if (m->reused) fail(p, "the designs of " + m->name + " are already reused from another entry");
        m->reused = true;
      }
      s_.reuse.push_back(std::move(r));
    }
  }

  void read_assessment(const json& j) {
    object_at(j, "assessment");
    allow_only(j, "assessment", {"runs", "environments", "order", "pseudo_reality_profile"});
    StudyAssessment& a = s_.assessment;
    if (j.contains("runs")) a.runs = static_cast<int>(integer_of(j["runs"], "assessment.runs", 1, 1000));
    if (j.contains("environments")) {
      a.environments = string_list(j["environments"], "assessment.environments", true);
      const auto& known = study_environments();
      for (size_t i = 0; i < a.environments.size(); ++i)
        if (std::find(known.begin(), known.end(), a.environments[i]) == known.end())
          fail(index("assessment.environments", i), "expected one of " + joined(known) + ", got \"" + message_excerpt(a.environments[i]) + "\"");
    }
    if (j.contains("order")) {
      a.order = string_of(j["order"], "assessment.order");
      if (a.order != "rounds" && a.order != "shuffled")
        fail("assessment.order", "expected \"rounds\" (every method once per round) or \"shuffled\", got \"" + message_excerpt(a.order) + "\"");
    }
    if (j.contains("pseudo_reality_profile")) {
      const std::string p = string_of(j["pseudo_reality_profile"], "assessment.pseudo_reality_profile");
      a.pseudo_reality_profile = p == "default" ? p : resolve(p);
    }
  }

  Study& s_;
};


}  // namespace

bool StudyMethod::by_experts(const std::vector<std::string>& experts) const {
  return human() && (designer.empty() || std::find(experts.begin(), experts.end(), designer) != experts.end());
}

const StudyTask* Study::find_task(const std::string& key) const {
  for (const StudyTask& t : tasks)
    if (t.key == key) return &t;
  return nullptr;
}

const StudyMethod* Study::find_method(const std::string& method_name) const {
  for (const StudyMethod& m : methods)
    if (m.name == method_name) return &m;
  return nullptr;
}

std::vector<std::string> Study::task_keys() const {
  std::vector<std::string> keys;
  for (const StudyTask& t : tasks) keys.push_back(t.key);
  return keys;
}

const std::vector<std::string>& study_environments() {
  static const std::vector<std::string> e{"simulation", "pseudo-reality", "tracking-log"};
  return e;
}

const std::vector<std::string>& study_method_kinds() {
  static const std::vector<std::string> k{"vanilla", "chocolate", "evostick", "c-human", "u-human"};
  return k;
}

std::string study_task_key(const std::string& ref) {
  const bool file = ref.find('/') != std::string::npos || ref.ends_with(".json");
  std::string key = file ? std::filesystem::path(ref).stem().string() : ref;
  if (!file)
    for (char& c : key) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return key;
}

std::string method_slug(const std::string& name) {
  std::string slug;
  bool dash = false;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) && u < 128) {
      if (dash && !slug.empty()) slug += '-';
      slug += static_cast<char>(std::tolower(u));
      dash = false;
    } else {
      dash = true;
    }
  }
  return slug;
}

Expected<Study> parse_study(const std::string& json_text, const std::string& source, const std::string& base_dir) {
  auto document = parse_json_document(json_text, source);
  if (!document) return document.error();
  const json& j = *document;
  Study study;
  study.source = source;
  study.base_dir = base_dir.empty() ? std::filesystem::path(source).parent_path().string() : base_dir;
  try {
    Reader(study).read(j);
  } catch (const FieldError& e) {
    return Error{source + ": " + (e.path.empty() ? "" : e.path + ": ") + e.message};
  } catch (const json::exception& e) {
    return Error{source + ": " + e.what()};
  }
  return study;
}

Expected<Study> load_study_file(const std::string& path) {
  auto text = read_text_file(path, path + ": cannot open the study file");
  if (!text) return text.error();
  return parse_study(*text, path);
}

}  // namespace automode
