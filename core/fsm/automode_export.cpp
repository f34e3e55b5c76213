#include "core/fsm/automode_export.h"

#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_validator.h"
#include "core/fsm/fsm_writer.h"

namespace automode {

Expected<std::string> automode_fsm_string(const Pfsm& fsm) {
  // a design read with --lenient may carry values AutoMoDe would run differently (e.g. rwm = 0),
  // so deployment applies the strict limits whatever the reader allowed
  std::string errors;
  for (const FsmIssue& issue : validate_fsm(fsm, kMaxStates, kMaxEdges))
    if (issue.error) errors += (errors.empty() ? "" : "; ") + issue.message;
  if (!errors.empty()) return Error{"not deployable with AutoMoDe: " + errors};

  std::string text = write_fsm(fsm);
  // the string must read back, with AutoMoDe's slicing and skip-self targets, to a machine that
  // writes the same string; a failure here is a writer bug, reported rather than exported
  auto back = read_fsm(text, FsmReadOptions{.dialect = FsmDialect::Numeric});
  if (!back || write_fsm(back->fsm) != text)
    return Error{"internal error: the canonical string does not read back to the same FSM: " + text};
  return text;
}

}  // namespace automode
