#pragma once
/// Errors the user caused: printed as one line, exit code 2.
#include <stdexcept>
#include <string>

namespace automode::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitBadInput = 2;

}  // namespace automode::cli
