// The studio's .fsm files (experiments/records/fsm_file.h): what the editor opens, studies and
// `--design` read. Property: what was read is written back and reads again to the same FSM and
// layout.
#include "core/fsm/fsm_writer.h"
#include "experiments/records/fsm_file.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string content = fuzz::as_text(data, size);
  auto file = parse_fsm_file_text(content, "fuzz.fsm");
  if (!file) {
    fuzz::require_bounded_message(file.error().message);
    return 0;
  }
  std::vector<std::array<double, 2>> layout = file->layout;
  if (!file->has_layout) layout.assign(file->fsm.states.size(), {0.0, 0.0});
  const std::string written = fsm_file_text(file->fsm, layout);
  auto again = parse_fsm_file_text(written, "again.fsm");
  fuzz::require(again.ok(), "a written .fsm file reads back", again.ok() ? "" : again.error().message);
  fuzz::require(write_fsm(again->fsm) == write_fsm(file->fsm), "the FSM survives a save", written);
  fuzz::require(again->has_layout && again->layout == layout, "the layout survives a save", written);
  return 0;
}
