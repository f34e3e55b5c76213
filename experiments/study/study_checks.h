#pragma once
/// The protocol's rules for a study (protocol-and-analysis.md §2, checks 1–3 and 5; check 4, task
/// validation, is made where tasks are loaded, and check 6, seed disjointness, in run_schedule.h).
/// Every issue names its place in the study file, the task and the expert.
#include <string>
#include <vector>

#include "experiments/study/study.h"

namespace automode {

struct StudyIssue {
  bool error = true;    ///< false: a warning
  std::string place;    ///< JSON path in the study file, e.g. "roles.sca.u_human"
  std::string message;  ///< what is wrong and which rule (e.g. "… (check 1)")
};

/// Checks 1–3 and 5, the automatic methods' minimum budgets, and whether every method can run.
std::vector<StudyIssue> check_study(const Study& study);

bool has_errors(const std::vector<StudyIssue>& issues);

/// "<source>: <place>: <message>"
std::string format_issue(const std::string& source, const StudyIssue& issue);

}  // namespace automode
