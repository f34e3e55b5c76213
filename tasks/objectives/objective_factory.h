#pragma once
/// The library of objective measures (tasks.md §8): names, natural directions, construction of a
/// definition from the objective object of a task file, and text summaries.
/// Measures refer to their definition, which must outlive them (a TaskDefinition holds it by
/// shared_ptr).
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/util/expected.h"
#include "tasks/task_definition.h"

namespace automode {

class JsonObject;  // tasks/region_json.h, internal to automode_tasks

/// The measure names a task file may select.
std::span<const std::string_view> objective_measure_names();

/// The direction a measure is designed for (max for counts and areas, min for distances).
std::optional<Direction> natural_direction(std::string_view measure);

/// Parses an objective object {"measure": ..., "direction": ..., parameters...} given as JSON text;
/// errors read "<source>: <field>: expected ...". arena_side sizes the arena-clipped grids.
Expected<ObjectiveSpec> parse_objective_json(std::string_view text, const std::string& source_name,
                                             double arena_side = 0.66);

/// Internal form used by the task reader: throws JsonFieldError naming the field.
ObjectiveSpec make_objective(const JsonObject& spec, double arena_side);

/// One-line summary of a definition's measure and parameters.
std::string describe_objective(const ObjectiveDefinition& definition);

}  // namespace automode
