#pragma once
/// Parsing a whole JSON document that a user wrote: every failure becomes one message naming the
/// source, the line and the column, never an exception (issue 14, F1, F2).
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/util/expected.h"

namespace automode {

/// Deeper documents are refused before parsing: nlohmann's parser is iterative, but dump, copy and
/// == recurse, and a value 100 000 levels deep overflows the stack in them. Our files nest ≤ 6.
inline constexpr int kMaxJsonDepth = 256;

/// `source: line L, column C: malformed JSON: …` for syntax errors, `…: number out of range: 1e999
/// (expected a number a double can hold)` for numbers beyond a double, `…: nested deeper than 256
/// levels …` for deep nesting.
Expected<nlohmann::json> parse_json_document(std::string_view text, const std::string& source);

/// The same for readers that report failures in their own words (a ledger line, a snapshot): a
/// discarded value (`is_discarded()`) on any failure, deep nesting included.
nlohmann::json parse_json_or_discarded(std::string_view text);

/// `j[key]` when `j` is an object with a value of T's kind there, otherwise `fallback`. Unlike
/// nlohmann's value(), never throws on a value of another kind ({"designer": 5} was an uncaught
/// type_error, found by fuzz/design_file_fuzzer).
template <class T>
T json_value_or(const nlohmann::json& j, const char* key, const T& fallback) {
  if (!j.is_object()) return fallback;
  const auto it = j.find(key);
  if (it == j.end()) return fallback;
  try {
    return it->template get<T>();
  } catch (const nlohmann::json::exception&) {
    return fallback;
  }
}
inline std::string json_value_or(const nlohmann::json& j, const char* key, const char* fallback) {
  return json_value_or(j, key, std::string(fallback));
}

}  // namespace automode
