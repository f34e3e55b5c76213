#pragma once
/// The constraints the paper gave its experts for new tasks (tasks.md §10): rows 1–10 as errors,
/// overlaps and patches leaving the arena as warnings.
#include <string>
#include <vector>

#include "tasks/task_definition.h"

namespace automode {

/// One finding: an error (a §10 row fails) or a warning, with the offending field path.
struct TaskIssue {
  bool error = true;
  std::string field;    ///< e.g. "patches[1].radius"
  std::string message;  ///< what was expected, with the §10 row
};

/// Every issue of a task against §10. Enforced by the reader for conformance "paper-4.1.1",
/// reported only for "legacy".
std::vector<TaskIssue> check_paper_constraints(const TaskDefinition& task);

}  // namespace automode
