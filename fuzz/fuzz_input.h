#pragma once
/// What every fuzz target shares: the input as text, and a check that is an abort, so libFuzzer
/// records the input that broke a property (docs/reliability.md).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>

namespace automode::fuzz {

inline std::string as_text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

/// `what` must hold for every input; otherwise the target aborts with the reason.
inline void require(bool what, const char* property, const std::string& detail = {}) {
  if (what) return;
  std::fprintf(stderr, "property broken: %s\n%s\n", property, detail.c_str());
  std::abort();
}

/// Inputs of two files (a log and its side file) are cut at the first NUL byte.
inline std::pair<std::string, std::string> split_at_nul(const std::string& text) {
  const size_t cut = text.find('\0');
  if (cut == std::string::npos) return {text, {}};
  return {text.substr(0, cut), text.substr(cut + 1)};
}

/// An error message must be a message: bounded, whatever the input's size (issue 14, F9).
inline void require_bounded_message(const std::string& message) {
  require(!message.empty(), "an error has a message");
  require(message.size() < 4096, "an error message stays under 4 KiB", message.substr(0, 200));
}

}  // namespace automode::fuzz
