#include "headless/atomic_file.h"

#include "core/util/file_write.h"
#include "core/util/text_file.h"
#include "headless/cli_error.h"

namespace automode::cli {

void write_file_atomically(const std::string& path, std::string_view content) {
  auto written = ::automode::write_file_atomically(path, content);
  if (!written) throw UsageError(written.error().message);
}

void make_directory(const std::string& dir) {
  auto made = ensure_directory(dir);
  if (!made) throw UsageError(made.error().message);
}

std::string read_file(const std::string& path) {
  auto text = read_text_file(path);
  if (!text) throw UsageError(text.error().message);
  return std::move(*text);
}

}  // namespace automode::cli
