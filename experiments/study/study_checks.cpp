#include "experiments/study/study_checks.h"

#include <algorithm>
#include <map>
#include <set>

#include "experiments/design/design_job.h"

namespace automode {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

class Checker {
 public:
  explicit Checker(const Study& study) : s_(study) {
    for (const StudyMethod& m : s_.methods) {
      if (m.kind == "u-human" && m.by_experts(s_.experts)) u_by_experts_ = true;
      if (m.kind == "c-human" && m.by_experts(s_.experts)) c_by_experts_ = true;
    }
  }

  std::vector<StudyIssue> run() {
    roles();
    budgets();
    runnable();
    return std::move(issues_);
  }

 private:
  void error(std::string place, std::string message) { issues_.push_back({true, std::move(place), std::move(message)}); }
  void warning(std::string place, std::string message) { issues_.push_back({false, std::move(place), std::move(message)}); }

  const StudyRoles* roles_of(const std::string& task) const {
    auto it = s_.roles.find(task);
    return it == s_.roles.end() ? nullptr : &it->second;
  }

  void roles() {
    const bool uses_roles = !s_.experts.empty() || !s_.roles.empty() || u_by_experts_ || c_by_experts_;
    if (!uses_roles) {
      bool human = false;
      for (const StudyMethod& m : s_.methods) human = human || m.human();
      if (human)
        warning("experts", "no experts listed: the human designers are not experts, so the role checks (checks 1–3) do not apply");
      return;
    }
    // check 1 and 2, task by task
    for (const StudyTask& t : s_.tasks) {
      const StudyRoles* r = roles_of(t.key);
      const std::string place = "roles." + t.key;
      if (!r) {
        error(place, "missing: each task has exactly one definer" + std::string(u_by_experts_ ? ", one U-Human" : "") +
                         (c_by_experts_ ? ", one C-Human" : "") + " designer (check 3)");
        continue;
      }
      if (!r->defined_by.empty() && r->u_human == r->defined_by)
        error(place + ".u_human", r->u_human + " defined " + t.key + " and cannot solve it with U-Human: nobody designs for the task they defined (check 1)");
      if (!r->defined_by.empty() && r->c_human == r->defined_by)
        error(place + ".c_human", r->c_human + " defined " + t.key + " and cannot solve it with C-Human: nobody designs for the task they defined (check 1)");
      if (!r->u_human.empty() && r->u_human == r->c_human)
        error(place, r->u_human + " solves " + t.key + " with both U-Human and C-Human: an expert's U-Human task and C-Human task differ (check 2)");
      if (r->defined_by.empty()) error(place + ".defined_by", "missing: each task has exactly one definer (check 3)");
      if (u_by_experts_ && r->u_human.empty())
        error(place + ".u_human", "missing: the study has U-Human designed by its experts, so each task has exactly one U-Human designer (check 3)");
      if (c_by_experts_ && r->c_human.empty())
        error(place + ".c_human", "missing: the study has C-Human designed by its experts, so each task has exactly one C-Human designer (check 3)");
    }
    // check 3: at most one task per expert and role
    std::map<std::string, std::string> defines, solves_u, solves_c;
    // `role` is "" for defining, otherwise " with U-Human" / " with C-Human"
    auto at_most_one = [&](std::map<std::string, std::string>& seen, const std::string& expert, const std::string& task,
                           const std::string& field, const std::string& role) {
      if (expert.empty()) return;
      auto [it, fresh] = seen.emplace(expert, task);
      if (fresh) return;
      if (role.empty())
        error("roles." + task + "." + field, expert + " already defines " + it->second + ": each expert defines at most one task (check 3)");
      else
        error("roles." + task + "." + field, expert + " already solves " + it->second + role + ": each expert solves at most one task" +
                                                 role + " (check 3)");
    };
    for (const StudyTask& t : s_.tasks) {
      const StudyRoles* r = roles_of(t.key);
      if (!r) continue;
      at_most_one(defines, r->defined_by, t.key, "defined_by", "");
      at_most_one(solves_u, r->u_human, t.key, "u_human", " with U-Human");
      at_most_one(solves_c, r->c_human, t.key, "c_human", " with C-Human");
    }
    // the paper's pattern: each expert defines one task and solves one per manual method
    for (const std::string& e : s_.experts) {
      std::vector<std::string> missing;
      if (!defines.count(e)) missing.push_back("defines no task");
      if (u_by_experts_ && !solves_u.count(e)) missing.push_back("solves no task with U-Human");
      if (c_by_experts_ && !solves_c.count(e)) missing.push_back("solves no task with C-Human");
      if (!missing.empty())
        warning("experts", e + " " + joined(missing) + ": the paper has each expert define one task and solve one per manual method (check 3)");
    }
    if (s_.experts.size() != s_.tasks.size())
      warning("experts", std::to_string(s_.experts.size()) + " experts for " + std::to_string(s_.tasks.size()) +
                             " tasks: the paper's pattern has one expert per task (check 3)");
  }

  void budgets() {
    std::vector<std::string> per_method;
    std::set<long> distinct;
    for (const StudyMethod& m : s_.methods) {
      if (!m.automatic()) continue;
      const long first = m.budget.at(s_.tasks.front().key);
      for (const StudyTask& t : s_.tasks) {
        const long b = m.budget.at(t.key);
        if (b != first) {
          error(m.place + ".budget." + t.key, m.name + " has " + std::to_string(b) + " runs on " + t.key + " but " + std::to_string(first) +
                                                  " on " + s_.tasks.front().key + ": an automatic method has the same budget on every task (check 5)");
          break;
        }
      }
      per_method.push_back(m.name + " " + std::to_string(first));
      distinct.insert(first);
      if (m.reused) continue;  // designed elsewhere, with that study's budget
      for (const StudyTask& t : s_.tasks) {
        DesignSettings d;
        d.method = m.kind;
        d.budget = m.budget.at(t.key);
        d.min_survival = m.settings.min_survival;
        d.elitist = m.settings.elitist;
        auto ok = check_design_settings(d);
        if (!ok) {
          error(m.place + ".budget", m.name + ": " + ok.error().message);
          break;
        }
      }
    }
    if (distinct.size() > 1)
      warning("methods", "the automatic methods' budgets differ (" + joined(per_method) +
                             " runs per task): the protocol gives every automatic method the same budget (check 5)");
  }

  void runnable() {
    for (size_t i = 0; i < s_.assessment.environments.size(); ++i)
      if (s_.assessment.environments[i] == "tracking-log")
        warning("assessment.environments[" + std::to_string(i) + "]",
                "tracking-log runs are scheduled for the laboratory (automode study schedule) and imported from pose logs; "
                "`automode study run` does not simulate them");
  }

  const Study& s_;
  bool u_by_experts_ = false, c_by_experts_ = false;
  std::vector<StudyIssue> issues_;
};

}  // namespace

std::vector<StudyIssue> check_study(const Study& study) { return Checker(study).run(); }

bool has_errors(const std::vector<StudyIssue>& issues) {
  return std::any_of(issues.begin(), issues.end(), [](const StudyIssue& i) { return i.error; });
}

std::string format_issue(const std::string& source, const StudyIssue& issue) {
  return source + ": " + (issue.place.empty() ? "" : issue.place + ": ") + issue.message;
}

}  // namespace automode
