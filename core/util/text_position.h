#pragma once
/// Where a byte offset lies in a text, for messages such as "file.json: line 3, column 14".
#include <cstddef>
#include <string_view>
#include <utility>

namespace automode {

/// line and column (both 1-based) of byte offset `byte` in `text`
inline std::pair<size_t, size_t> line_column(std::string_view text, size_t byte) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace automode
