#pragma once
/// Reading a whole file that a user named (one owner for every reader, issue 14 F3).
#include <string>

#include "core/util/expected.h"

namespace automode {

/// The file's bytes. Errors: `open_error` when it cannot be opened (empty: "PATH: cannot open:
/// <reason>"), "PATH: is a directory, not a file", "PATH: cannot read: <reason>". Never throws.
Expected<std::string> read_text_file(const std::string& path, const std::string& open_error = "");

}  // namespace automode
