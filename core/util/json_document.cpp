#include "core/util/json_document.h"

#include "core/util/text_position.h"

namespace automode {

namespace {
std::string at(const std::string& source, std::string_view text, size_t byte) {
  const auto [line, column] = line_column(text, byte);
  return source + ": line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
}

// the byte at which nesting first exceeds kMaxJsonDepth, npos when it never does
size_t too_deep_at(std::string_view text) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}
}  // namespace

nlohmann::json parse_json_or_discarded(std::string_view text) {
  if (too_deep_at(text) != std::string_view::npos) return nlohmann::json(nlohmann::json::value_t::discarded);
  return nlohmann::json::parse(text, nullptr, false);
}

Expected<nlohmann::json> parse_json_document(std::string_view text, const std::string& source) {
  if (const size_t deep = too_deep_at(text); deep != std::string_view::npos)
    return Error{at(source, text, deep) + "nested deeper than " + std::to_string(kMaxJsonDepth) +
                 " levels (expected at most " + std::to_string(kMaxJsonDepth) + " arrays and objects inside each other)"};
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based offset of the offending character
    const std::string what = e.what();
    const size_t colon = what.find(": ", what.find("column"));
    return Error{at(source, text, e.byte > 0 ? e.byte - 1 : 0) + "malformed JSON: " +
                 (colon == std::string::npos ? what : what.substr(colon + 2))};
  } catch (const nlohmann::json::out_of_range& e) {
    // 406 "number overflow parsing '1e999'": the token is named, its place is not
    const std::string what = e.what();
    const size_t open = what.find('\''), close = what.rfind('\'');
    const std::string token = open != std::string::npos && close > open ? what.substr(open + 1, close - open - 1) : "";
    const size_t where = token.empty() ? std::string_view::npos : text.find(token);
    return Error{(where == std::string_view::npos ? source + ": " : at(source, text, where)) +
                 "number out of range: " + (token.size() > 40 ? token.substr(0, 40) + "…" : token) +
                 " (expected a number a double can hold)"};
  } catch (const nlohmann::json::exception& e) {
    return Error{source + ": malformed JSON: " + e.what()};
  }
}

}  // namespace automode
