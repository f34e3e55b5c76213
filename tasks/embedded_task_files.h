#pragma once
/// The task files of resources/tasks, compiled into the binary.
#include <span>
#include <string_view>

namespace automode {
struct EmbeddedFile {
  std::string_view name;  ///< file name, e.g. "sca.json"
  std::string_view text;
};
std::span<const EmbeddedFile> embedded_task_files();
}  // namespace automode
