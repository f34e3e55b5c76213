#pragma once
/// Number formatting and strict parsing shared by the FSM string, CSV and JSON writers.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace automode {

/// Shortest decimal text that reads back to exactly the same double ("0.25", "5", "1e-07").
std::string format_shortest(double value);

/// What a default C++ ostream prints for a double: 6 significant digits, no trailing zeros.
std::string format_stream_default(double value);

/// Parses a whole token as a decimal real (sign, digits, fraction, exponent); nullopt otherwise.
std::optional<double> parse_real(std::string_view token);

/// Parses a whole token of decimal digits as an unsigned 64-bit value (a seed); nullopt for a
/// sign, a space, or a value above 2^64 − 1 (stoull threw out_of_range there: fuzz/runs_csv_fuzzer).
std::optional<uint64_t> parse_uint64(std::string_view token);

/// Parses a whole token as an integral value; "2.0" is accepted as 2, "2.5" is not.
std::optional<long> parse_integral(std::string_view token);

}  // namespace automode
