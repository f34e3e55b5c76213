#pragma once
/// A design read from a file for a study: a C-Human session record (.jsonl, the submitted FSM;
/// format "automode-studio-session/1", docs/studio.md), an .fsm file ({"format":
/// "automode-studio-fsm/1", "fsm": …}), a design.json written by `automode design`, or a text
/// file holding the FSM string (either dialect) or "weights:" + 50 numbers. The design comes back
/// in canonical text form.
#include <string>
#include <vector>

#include "core/util/expected.h"

namespace automode {

/// design.json's format: written by the design job (experiments/design/design_job.h), read here.
inline constexpr char kDesignFormat[] = "automode-studio-design/1";

struct DesignFile {
  std::string text;      ///< canonical FSM string, or "weights:" + 50 numbers
  std::string kind;      ///< "session", "fsm", "design" or "text"
  std::string task;      ///< the task the file says it was made for (session, design.json); empty if none
  std::string designer;  ///< session records
  double elapsed_s = 0;  ///< session records: t of the submit
  double budget_s = 0;
  bool over_budget = false;
  double mean_cost = 0;  ///< design.json: the best design's mean cost over its instances (best.mean_cost)
  bool has_mean_cost = false;
  std::string task_text;  ///< design.json: the task file it was designed on (its task_file), as JSON
  std::vector<std::string> warnings;
};

/// Reads a design file; "<path>: missing design file" when it does not exist, otherwise errors
/// name the path (and line for session records).
Expected<DesignFile> load_design_file(const std::string& path);

/// The same from the file's content; `path` names it and its extension picks .jsonl.
Expected<DesignFile> parse_design_file(const std::string& content, const std::string& path);

/// The canonical text of a design given as an FSM string (either dialect, strict: the paper's
/// design space) or as "weights:" + 50 numbers in [−5, 5].
Expected<std::string> canonical_design_text(const std::string& text);

}  // namespace automode
