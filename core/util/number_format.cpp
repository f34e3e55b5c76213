#include "core/util/number_format.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

namespace automode {

std::string format_shortest(double value) {
  if (value == 0.0) return "0";  // also folds -0 into "0"
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  (void)ec;
  return std::string(buf, end);
}

std::string format_stream_default(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

std::optional<double> parse_real(std::string_view token) {
  if (token.empty()) return std::nullopt;
  std::string_view body = token;
  if (body.front() == '+') body.remove_prefix(1);  // from_chars refuses a leading '+'
  if (body.empty()) return std::nullopt;
  if (body.size() < token.size() && body.front() == '-') return std::nullopt;  // "+-1": one sign only
  // only plain decimal notation: no inf, nan or hex
  for (char c : body) {
    bool allowed = (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+';
    if (!allowed) return std::nullopt;
  }
  double value = 0;
  auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), value, std::chars_format::general);
  if (ec != std::errc() || ptr != body.data() + body.size()) return std::nullopt;
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<long> parse_integral(std::string_view token) {
  auto real = parse_real(token);
  if (!real) return std::nullopt;
  double v = *real;
  if (v != std::floor(v) || std::fabs(v) > 1e15) return std::nullopt;
  return static_cast<long>(v);
}

std::optional<uint64_t> parse_uint64(std::string_view s) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  uint64_t v = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (error != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace automode
