#pragma once
/// Reading task files, format "automode-studio-task/1" (tasks.md §9). Missing required fields,
/// unknown fields, wrong types and bad values are errors naming the field path; a file with
/// conformance "paper-4.1.1" must also pass the paper's constraints (task_validator.h).
#include <string>
#include <string_view>

#include "core/util/expected.h"
#include "tasks/task_definition.h"

namespace automode {

/// The format tag every task file carries.
inline constexpr std::string_view kTaskFormat = "automode-studio-task/1";

/// Parses a task file's text; errors read "<source>: <field path>: expected ..." or, for malformed
/// JSON, "<source>: line L, column C: ...".
Expected<TaskDefinition> parse_task_json(std::string_view text, const std::string& source_name);

/// The objective's direction in a task file's text, without building the task (its grids): what a
/// design job and the studio's design dock need to turn costs back into scores. Max when the text
/// has none (a task file must give it; parse_task_json says so).
Direction task_json_direction(std::string_view text);

/// Reads and parses a task file; the path is the error's source name.
Expected<TaskDefinition> load_task_file(const std::string& path);

}  // namespace automode
