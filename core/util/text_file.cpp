#include "core/util/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace automode {

Expected<std::string> read_text_file(const std::string& path, const std::string& open_error) {
  std::error_code ec;
  // an ifstream opens a directory and then throws from its first read
  if (std::filesystem::is_directory(path, ec)) return Error{path + ": is a directory, not a file"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{open_error.empty() ? path + ": cannot open: " + std::strerror(errno) : open_error};
  try {
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) return Error{path + ": cannot read: " + std::strerror(errno)};
    return text.str();
  } catch (const std::exception& e) {
    return Error{path + ": cannot read: " + e.what()};
  }
}

}  // namespace automode
