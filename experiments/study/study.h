#pragma once
/// A study (protocol-and-analysis.md §2): tasks × methods × assessment runs, the experts and their
/// roles, budgets, designs reused from another study, and the study seed. JSON, format
/// "automode-studio-study/1". Parsing checks types, values and references; the protocol's rules
/// (roles, budgets) are study_checks.h. Paths are resolved against the study file's directory.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/util/expected.h"

namespace automode {

inline constexpr const char* kStudyFormat = "automode-studio-study/1";
inline constexpr long kDefaultAutomaticBudget = 200000;    ///< simulation runs per task (paper §1.2)
inline constexpr double kDefaultHumanSeconds = 4 * 3600.0;  ///< wall-clock per task for a human

/// A task of the study: a built-in id or a task file.
struct StudyTask {
  std::string key;   ///< how the rest of the study names it: the id (lower case) or the file's stem
  std::string ref;   ///< as written in "tasks"
  std::string path;  ///< resolved file path; empty for a built-in id
  bool is_file() const { return !path.empty(); }
};

/// Options of an automatic method (experiments/design/design_job.h DesignSettings).
struct MethodSettings {
  int min_survival = 0;
  bool post_selection = false;
  bool elitist = false;
  bool uniform_mutation = false;
};

struct StudyMethod {
  std::string name;  ///< e.g. "Chocolate"; unique in the study
  std::string kind;  ///< vanilla, chocolate, evostick, c-human, u-human
  std::string place; ///< JSON path for messages: "methods[2]"
  std::map<std::string, long> budget;  ///< automatic: runs per task key (every task present)
  bool budget_per_task = false;        ///< "budget" was given as an object
  MethodSettings settings;
  /// human: who designs. Empty = the experts of `roles`; a label that is not an expert (e.g.
  /// "non-expert") exempts the method from the expert role checks.
  std::string designer;
  std::map<std::string, std::string> designs;      ///< c-human: task key → resolved design file
  std::map<std::string, std::string> controllers;  ///< u-human: task key → resolved controller file
  bool reused = false;  ///< its designs come from another study ("reuse")

  bool automatic() const { return kind == "vanilla" || kind == "chocolate" || kind == "evostick"; }
  bool human() const { return kind == "c-human" || kind == "u-human"; }
  /// designed by the study's experts according to `roles`
  bool by_experts(const std::vector<std::string>& experts) const;
};

struct StudyRoles {
  std::string defined_by, u_human, c_human;  ///< expert labels; empty when not given
};

struct StudyReuse {
  std::string from;  ///< as written
  std::string path;  ///< resolved: the other study's output directory
  std::vector<std::string> methods;
  std::string place;  ///< "reuse[0]"
};

struct StudyAssessment {
  int runs = 10;  ///< per method, task and environment
  std::vector<std::string> environments{"simulation", "pseudo-reality"};
  std::string order = "rounds";  ///< "rounds" or "shuffled" (§3)
  std::string pseudo_reality_profile = "default";  ///< "default" or a resolved profile file
};

struct Study {
  std::string source;    ///< the name errors carry (the file as given)
  std::string base_dir;  ///< directory relative paths are resolved against
  std::string name;
  std::string description;
  uint64_t seed = 1;
  std::vector<StudyTask> tasks;
  std::vector<std::string> experts;
  std::map<std::string, StudyRoles> roles;  ///< task key → roles (tasks without roles absent)
  std::vector<StudyMethod> methods;
  long automatic_budget = kDefaultAutomaticBudget;
  double human_seconds = kDefaultHumanSeconds;
  std::vector<StudyReuse> reuse;
  StudyAssessment assessment;

  const StudyTask* find_task(const std::string& key) const;
  const StudyMethod* find_method(const std::string& name) const;
  std::vector<std::string> task_keys() const;
};

/// Environments a study may list; "tracking-log" runs are scheduled but imported, not simulated.
const std::vector<std::string>& study_environments();
/// The method kinds, in the order the messages list them.
const std::vector<std::string>& study_method_kinds();

/// The key a "tasks" entry is known by: a file (ends in .json or holds a '/') by its stem, a
/// built-in id in lower case.
std::string study_task_key(const std::string& ref);

/// The directory-safe name of a method: lower case, runs of other characters than [a-z0-9] as '-'.
std::string method_slug(const std::string& name);

/// Parses a study; errors read "<source>: <JSON path>: expected …" (e.g. "study-b.json:
/// methods[2].kind: expected one of vanilla, chocolate, evostick, c-human, u-human, got \"x\"")
/// or "<source>: line L, column C: malformed JSON: …". Relative paths are resolved against the
/// directory of `source` unless `base_dir` is given.
Expected<Study> parse_study(const std::string& json_text, const std::string& source, const std::string& base_dir = "");

/// Reads and parses a study file.
Expected<Study> load_study_file(const std::string& path);

}  // namespace automode
