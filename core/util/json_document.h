#pragma once
/// Parsing a whole JSON document that a user wrote: every failure becomes one message naming the
/// source, the line and the column, never an exception (issue 14, F2).
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/util/expected.h"

namespace automode {

/// `source: line L, column C: malformed JSON: …` for syntax errors, `…: number out of range: 1e999
/// (expected a number a double can hold)` for numbers beyond a double.
Expected<nlohmann::json> parse_json_document(std::string_view text, const std::string& source);

}  // namespace automode
