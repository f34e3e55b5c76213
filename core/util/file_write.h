#pragma once
/// Writing the files a run leaves behind: whole or not at all, errors named when they happen
/// (one owner for every writer, issue 14 item 2 and F4, F10).
#include <string>
#include <string_view>

#include "core/util/expected.h"

namespace automode {

/// Writes `content` to a temporary file beside `path`, flushes it to the disk and renames it over
/// `path`: a reader sees the old file or the new one, never a torn one. Errors name the file and
/// the reason ("PATH: cannot write: No space left on device"); the temporary is removed.
Expected<bool> write_file_atomically(const std::string& path, std::string_view content);

/// Creates `dir` and its parents when missing. "DIR: cannot create the directory: REASON" when
/// it cannot, or when a file of that name is in the way. Never throws.
Expected<bool> ensure_directory(const std::string& dir);

}  // namespace automode
