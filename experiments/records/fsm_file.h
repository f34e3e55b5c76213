#pragma once
/// The studio's .fsm files, read and written in this one place: JSON {"format":
/// "automode-studio-fsm/1", "fsm": "<canonical string>", "layout": [[x, y], ...]}, or a plain
/// text file holding just an FSM string (either dialect). The studio's editor (views/fsm_file.h),
/// studies and `--design` read them through here; Qt-free, so the CLI on a cluster node does too.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/fsm/pfsm.h"
#include "core/util/expected.h"

namespace automode {

inline constexpr char kFsmFileFormat[] = "automode-studio-fsm/1";

struct FsmFile {
  Pfsm fsm;
  std::vector<std::array<double, 2>> layout;  ///< one position per state, when the file has them
  bool has_layout = false;
};

/// Reads an .fsm file's content: a JSON document when its first non-blank character is '{'
/// ("format", when present, must be kFsmFileFormat; "layout" is optional), else an FSM string.
/// Errors name `name` and what was expected (JSON syntax with line and column, a missing "fsm",
/// a layout of the wrong length, the FSM reader's message with its token).
Expected<FsmFile> parse_fsm_file_text(std::string_view content, const std::string& name);

/// The JSON text of an .fsm file: the canonical FSM string and one [x, y] per state.
std::string fsm_file_text(const Pfsm& fsm, const std::vector<std::array<double, 2>>& layout);

}  // namespace automode
