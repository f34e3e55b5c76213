#pragma once
/// The CLI's face of core/util/file_write.h and text_file.h: the same, throwing UsageError.
#include <string>
#include <string_view>

namespace automode::cli {

/// Writes `content` to `path` atomically; throws UsageError naming the file on failure.
void write_file_atomically(const std::string& path, std::string_view content);

/// Creates a directory and its parents; throws UsageError naming it when it cannot.
void make_directory(const std::string& dir);

/// Reads a whole file; throws UsageError naming it when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace automode::cli
