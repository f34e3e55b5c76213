#pragma once
/// The files of resources/bench, compiled into the binary (headless/CMakeLists.txt): mix.csv and
/// mix.json (`bench --mix`), scores-suite.csv (`bench --scores`).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tasks/embedded_task_files.h"

namespace automode {
std::span<const EmbeddedFile> embedded_bench_files();
}  // namespace automode

namespace automode::cli {

/// One FSM of a list: id, where it comes from, the FSM string.
struct ListedFsm {
  std::string id;
  std::string source;
  std::string fsm;
};

/// The text of resources/bench/`name`; throws std::logic_error when it was not embedded.
std::string_view bench_resource(std::string_view name);

/// Reads an `id,source,fsm` CSV (header first; `kind` is accepted for `source`, and any extra
/// column is ignored); throws UsageError naming `origin`, the line and the field.
std::vector<ListedFsm> parse_fsm_list(std::string_view text, const std::string& origin);

}  // namespace automode::cli
