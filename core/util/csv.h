#pragma once
/// CSV fields as R's read.csv and pandas read them: quoted when they hold a comma, a quote, a line
/// break or edge spaces, with quotes doubled inside.
#include <string>
#include <vector>

namespace automode {

/// Splits one CSV line into fields (quotes removed, "" unescaped); false on an unterminated quote.
bool split_csv_line(const std::string& line, std::vector<std::string>& fields);

/// `value` as a CSV field: quoted when needed (or always).
std::string csv_field(const std::string& value, bool always_quote = false);

}  // namespace automode
