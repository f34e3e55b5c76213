#pragma once
/// A user's token inside a message: printable and short, whatever the input held (issue 14, F9:
/// control characters, binary bytes and 10 MB tokens were echoed whole).
#include <string>
#include <string_view>

namespace automode {

/// `text` with control characters, DEL and bytes that are not UTF-8 written as \xNN, cut after
/// `max_chars` characters with "… (N bytes)" appended.
std::string message_excerpt(std::string_view text, size_t max_chars = 60);

}  // namespace automode
