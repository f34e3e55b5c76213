#include "core/util/csv.h"

namespace automode {

bool split_csv_line(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  fields.push_back(std::move(cur));
  return !quoted;
}

std::string csv_field(const std::string& value, bool always_quote) {
  const bool needs = always_quote || value.find_first_of(",\"\n\r") != std::string::npos ||
                     (!value.empty() && (value.front() == ' ' || value.back() == ' '));
  if (!needs) return value;
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string join_flags(const std::vector<std::string>& flags) {
  std::string s;
  for (const auto& f : flags) s += (s.empty() ? "" : ";") + f;
  return s;
}

std::vector<std::string> split_flags(std::string_view field) {
  std::vector<std::string> flags;
  while (!field.empty()) {
    const size_t end = field.find(';');
    const std::string_view flag = field.substr(0, end);
    if (!flag.empty()) flags.emplace_back(flag);
    if (end == std::string_view::npos) break;
    field.remove_prefix(end + 1);
  }
  return flags;
}

}  // namespace automode
