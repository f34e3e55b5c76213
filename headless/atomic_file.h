#pragma once
/// Files written whole or not at all: to a temporary beside the target, then renamed.
#include <string>
#include <string_view>

namespace automode::cli {

/// Writes `content` to `path` atomically; throws UsageError naming the file on failure.
void write_file_atomically(const std::string& path, std::string_view content);

/// Reads a whole file; throws UsageError naming it when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace automode::cli
