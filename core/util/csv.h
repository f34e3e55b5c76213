#pragma once
/// CSV fields as R's read.csv and pandas read them: quoted when they hold a comma, a quote, a line
/// break or edge spaces, with quotes doubled inside.
#include <string>
#include <string_view>
#include <vector>

namespace automode {

/// Splits one CSV line into fields (quotes removed, "" unescaped); false on an unterminated quote.
bool split_csv_line(const std::string& line, std::vector<std::string>& fields);

/// `value` as a CSV field: quoted when needed (or always).
std::string csv_field(const std::string& value, bool always_quote = false);

/// A flags field ("penetration;major_failure"): names joined by ';', and split back without the
/// empty ones. The run ledger, runs.csv and the MPI wire write flags this way.
std::string join_flags(const std::vector<std::string>& flags);
std::vector<std::string> split_flags(std::string_view field);

/// `text` without the UTF-8 byte order mark a spreadsheet may put before the header (with it, the
/// first column's name read as unknown: issue 14, F9).
inline std::string_view without_utf8_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

}  // namespace automode
