#include "experiments/study/study_loader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "experiments/records/design_file.h"
#include "experiments/study/study_record.h"
#include "core/util/json_document.h"
#include "core/util/text_file.h"
#include "core/version.h"
#include "simulation/design.h"
#include "tasks/task_catalog.h"
#include "tasks/task_file.h"
#include "tasks/task_validator.h"

namespace automode {

namespace {

std::string absolute(const std::string& path) {
  std::error_code ec;
  auto p = std::filesystem::absolute(path.empty() ? "." : path, ec);
  return ec ? path : p.lexically_normal().string();
}

class Loader {
 public:
  Loader(LoadedStudy& out, std::vector<StudyIssue>& issues) : s_(out), issues_(issues) {}

  void error(std::string place, std::string message) { issues_.push_back({true, std::move(place), std::move(message)}); }
  void warning(std::string place, std::string message) { issues_.push_back({false, std::move(place), std::move(message)}); }

  // check 4 happens in parse_task_json: a "paper-4.1.1" task that breaks a §10 row is an error
  void tasks() {
    const Study& st = s_.study;
    for (size_t i = 0; i < st.tasks.size(); ++i) {
      const StudyTask& t = st.tasks[i];
      const std::string place = "tasks[" + std::to_string(i) + "]";
      auto text = find_task_text(t.is_file() ? t.path : t.ref);
      if (!text) {
        error(place, text.error().message);
        continue;
      }
      auto def = parse_task_json(*text, t.is_file() ? t.path : t.ref);
      if (!def) {
        error(place, "task " + t.key + " does not validate (check 4): " + def.error().message);
        continue;
      }
      if (def->conformance == "paper-4.1.1") {
        for (const TaskIssue& issue : check_paper_constraints(*def))
          if (!issue.error) warning(place, t.key + ": " + issue.field + ": " + issue.message);
      } else {
        int failing = 0;
        for (const TaskIssue& issue : check_paper_constraints(*def)) failing += issue.error;
        warning(place, t.key + " has conformance \"" + def->conformance + "\": the paper's task constraints are not enforced (check 4 applies to "
                           "\"paper-4.1.1\" tasks)" + (failing ? "; " + std::to_string(failing) + " of them fail" : ""));
      }
      auto roles = st.roles.find(t.key);
      if (roles != st.roles.end() && !roles->second.defined_by.empty() && !def->defined_by.empty() &&
          roles->second.defined_by != def->defined_by)
        warning("roles." + t.key + ".defined_by", roles->second.defined_by + ", but the task file says it was defined by " + def->defined_by);
      s_.snapshot.task_texts[t.key] = *text;
      s_.tasks.push_back({t.key, *text, std::move(*def)});
    }
  }

  // a U-Human design is its library: loaded once in a host here, so that a missing entry point or
  // another ABI is reported by `study check`; its hash covers the library's bytes, so a rebuilt
  // controller is not mistaken on resume for the one the study started with
  void controllers() {
    const Study& st = s_.study;
    for (const StudyMethod& m : st.methods) {
      if (m.kind != "u-human" || m.reused) continue;
      for (const StudyTask& t : st.tasks) {
        const std::string place = m.place + ".controllers." + t.key;
        const std::string& path = m.controllers.at(t.key);
        ExternalController spec;
        spec.library = path;
        auto name = check_controller_library(spec);
        if (!name) {
          error(place, name.error().message + " (a U-Human controller: `automode controller new NAME`, then build it)");
          continue;
        }
        std::ifstream in(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string text = std::string(kControllerPrefix) + path;
        s_.snapshot.fixed_designs.push_back({m.name, t.key, m.kind, path, design_hash(text + "\n" + bytes), text});
      }
    }
  }

  void human_designs() {
    const Study& st = s_.study;
    for (const StudyMethod& m : st.methods) {
      if (m.kind != "c-human" || m.reused) continue;
      for (const StudyTask& t : st.tasks) {
        const std::string place = m.place + ".designs." + t.key;
        auto f = load_design_file(m.designs.at(t.key));
        if (!f) {
          const bool session = m.designs.at(t.key).ends_with(".jsonl") && f.error().message.ends_with("missing design file");
          error(place, f.error().message + (session ? " (a C-Human session record: record it in the studio's Session panel)" : ""));
          continue;
        }
        if (!f->task.empty() && study_task_key(f->task) != t.key)
          error(place, m.designs.at(t.key) + ": the design was made for task " + f->task + ", not " + t.key);
        for (const std::string& w : f->warnings) warning(place, w);
        if (f->kind == "session" && f->elapsed_s > st.human_seconds)
          warning(place, m.designs.at(t.key) + ": the session took " + std::to_string(static_cast<long>(f->elapsed_s)) +
                             " s, over the study's human budget of " + std::to_string(static_cast<long>(st.human_seconds)) + " s");
        // a non-expert label names a kind of designer, a session names a person: compare experts only
        const auto& experts = st.experts;
        const bool expert_label = std::find(experts.begin(), experts.end(), m.designer) != experts.end() ||
                                  std::find(experts.begin(), experts.end(), f->designer) != experts.end();
        if (expert_label && !m.designer.empty() && !f->designer.empty() && f->designer != m.designer)
          warning(place, m.designs.at(t.key) + ": the session's designer is \"" + f->designer + "\", the study says \"" + m.designer + "\"");
        s_.snapshot.fixed_designs.push_back({m.name, t.key, m.kind, m.designs.at(t.key), design_hash(f->text), f->text});
      }
    }
  }

  void reuse() {
    const Study& st = s_.study;
    for (const StudyReuse& r : st.reuse) {
      const std::string designs_path = r.path + "/designs.csv";
      const std::string snapshot_path = r.path + "/study.json";
      const auto designs_text = read_text_file(designs_path);
      if (!designs_text) {
        error(r.place + ".from", designs_path + ": missing: the study in " + r.from +
                                     " has not finished its design phase (run it first, or fix \"from\")");
        continue;
      }
      auto rows = parse_designs_csv(*designs_text, designs_path);
      if (!rows) {
        error(r.place + ".from", rows.error().message);
        continue;
      }
      const auto snapshot_text = read_text_file(snapshot_path);
      if (!snapshot_text) {
        error(r.place + ".from", snapshot_path + ": missing: not a study output directory");
        continue;
      }
      auto other = parse_snapshot(*snapshot_text, snapshot_path);
      if (!other) {
        error(r.place + ".from", other.error().message);
        continue;
      }
      for (const std::string& name : r.methods) {
        const StudyMethod* m = st.find_method(name);
        for (const StudyTask& t : st.tasks) {
          const DesignRow* row = nullptr;
          for (const DesignRow& candidate : *rows)
            if (candidate.method == name && candidate.task == t.key) row = &candidate;
          if (!row) {
            error(r.place, designs_path + " has no design of " + name + " on " + t.key);
            continue;
          }
          if (row->kind != m->kind) {
            error(r.place, designs_path + ": " + name + " on " + t.key + " is of kind " + row->kind + ", the study says " + m->kind);
            continue;
          }
          // a design made for another version of the task is not the paper's reuse
          auto theirs = other->task_texts.find(t.key);
          auto ours = s_.snapshot.task_texts.find(t.key);
          if (ours != s_.snapshot.task_texts.end() &&
              (theirs == other->task_texts.end() ||
               parse_json_or_discarded(theirs->second) != parse_json_or_discarded(ours->second))) {
            error(r.place, "the task " + t.key + " of " + r.from + " differs from this study's: its designs cannot be reused");
            continue;
          }
          s_.snapshot.fixed_designs.push_back({name, t.key, row->kind, "reuse:" + r.from + ":" + row->source, row->design_hash, row->design});
          if (m->automatic())
            s_.reused_ledgers.push_back({name + " on " + t.key + " (reused)",
                                         r.path + "/designs/" + method_slug(name) + "-" + t.key + "/evaluations.csv"});
        }
      }
    }
  }

  void profile() {
    const Study& st = s_.study;
    const auto& envs = st.assessment.environments;
    if (std::find(envs.begin(), envs.end(), "pseudo-reality") == envs.end()) return;
    auto p = load_pseudo_reality_profile(st.assessment.pseudo_reality_profile);
    if (!p) {
      error("assessment.pseudo_reality_profile", p.error().message);
      return;
    }
    s_.profile = *p;
    s_.snapshot.pseudo_reality_profile = pseudo_reality_profile_json(*p);
  }

 private:
  LoadedStudy& s_;
  std::vector<StudyIssue>& issues_;
};

}  // namespace

const LoadedTask& LoadedStudy::task(const std::string& key) const {
  for (const LoadedTask& t : tasks)
    if (t.key == key) return t;
  throw std::out_of_range("no task " + key);
}

std::string StudyLoad::first_error() const {
  for (const StudyIssue& i : issues)
    if (i.error) return format_issue(source, i);
  return "";
}

StudyLoad load_study(const std::string& path) {
  StudyLoad out;
  out.source = path;
  const auto text = read_text_file(path);
  if (!text) {
    out.issues.push_back({true, "", "cannot open the study file"});
    return out;
  }
  auto study = parse_study(*text, path);
  if (!study) {
    // parse errors already carry the source
    const std::string& m = study.error().message;
    out.issues.push_back({true, "", m.rfind(path + ": ", 0) == 0 ? m.substr(path.size() + 2) : m});
    return out;
  }
  LoadedStudy loaded;
  loaded.study = std::move(*study);
  loaded.snapshot.source = absolute(path);
  loaded.snapshot.base_dir = absolute(loaded.study.base_dir);
  loaded.snapshot.study_text = *text;
  loaded.snapshot.version = kAutomodeVersion;
  for (StudyIssue& i : check_study(loaded.study)) out.issues.push_back(std::move(i));
  Loader loader(loaded, out.issues);
  loader.tasks();
  loader.human_designs();
  loader.controllers();
  loader.reuse();
  loader.profile();
  if (has_errors(out.issues)) return out;
  loaded.warnings = out.issues;
  out.study = std::move(loaded);
  return out;
}

Expected<LoadedStudy> load_study_snapshot(const std::string& dir) {
  const std::string path = dir + "/study.json";
  const auto text = read_text_file(path);
  if (!text) return Error{path + ": cannot read: is " + dir + " a study output directory (automode study run FILE --out DIR)?"};
  auto snapshot = parse_snapshot(*text, path);
  if (!snapshot) return snapshot.error();
  auto study = parse_study(snapshot->study_text, path, snapshot->base_dir);
  if (!study) return study.error();
  LoadedStudy loaded;
  loaded.study = std::move(*study);
  for (const StudyIssue& i : check_study(loaded.study))
    if (i.error) return Error{format_issue(path, i)};
  for (const StudyTask& t : loaded.study.tasks) {
    auto it = snapshot->task_texts.find(t.key);
    if (it == snapshot->task_texts.end()) return Error{path + ": tasks: the text of task " + t.key + " is missing"};
    auto def = parse_task_json(it->second, path + " tasks." + t.key);
    if (!def) return def.error();
    loaded.tasks.push_back({t.key, it->second, std::move(*def)});
  }
  if (!snapshot->pseudo_reality_profile.empty()) {
    auto p = parse_pseudo_reality_profile(snapshot->pseudo_reality_profile, path + " pseudo_reality_profile");
    if (!p) return p.error();
    loaded.profile = *p;
  }
  for (const StudyReuse& r : loaded.study.reuse)
    for (const std::string& name : r.methods)
      if (const StudyMethod* m = loaded.study.find_method(name); m && m->automatic())
        for (const StudyTask& t : loaded.study.tasks)
          loaded.reused_ledgers.push_back({name + " on " + t.key + " (reused)",
                                           r.path + "/designs/" + method_slug(name) + "-" + t.key + "/evaluations.csv"});
  loaded.snapshot = std::move(*snapshot);
  return loaded;
}

}  // namespace automode
