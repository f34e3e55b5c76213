#pragma once
/// The built-in tasks (resources/tasks/*.json compiled in) and lookup by id or file.
#include <string>
#include <vector>

#include "core/util/expected.h"
#include "tasks/task_definition.h"

namespace automode {

/// Lower-case ids of the built-in tasks: the paper's five, Vanilla's two and the smoke task first,
/// then the variants in alphabetical order.
std::vector<std::string> builtin_task_ids();

/// A built-in task by case-insensitive id, otherwise a task file at that path; the error lists the
/// known ids.
Expected<TaskDefinition> find_task(const std::string& name_or_file);

/// The JSON text behind find_task(name_or_file): the embedded file or the file's content, so a
/// design can store exactly the task it ran on.
Expected<std::string> find_task_text(const std::string& name_or_file);

/// Human-readable summary of a task (for `automode tasks show`).
std::string describe_task(const TaskDefinition& task);

}  // namespace automode
