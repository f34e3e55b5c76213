// The FSM string, both dialects, strict and lenient: never a crash; a string read strictly is
// written back canonically, and that text reads back to the same canonical text.
#include "core/fsm/fsm_reader.h"
#include "core/fsm/fsm_writer.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::as_text(data, size);
  auto strict = read_fsm(text);
  if (strict) {
    const std::string canonical = write_fsm(strict->fsm);
    auto again = read_fsm(canonical);
    fuzz::require(again.ok(), "the canonical text of an FSM reads back", canonical);
    fuzz::require(write_fsm(again->fsm) == canonical, "the canonical text is a fixed point", canonical);
  } else {
    fuzz::require_bounded_message(strict.error().message);
  }
  FsmReadOptions lenient;
  lenient.lenient = true;
  (void)read_fsm(text, lenient);
  FsmReadOptions legacy;
  legacy.legacy_absolute_targets = true;
  (void)read_fsm(text, legacy);
  return 0;
}
