// A study directory's study.json (the runner's snapshot), as `study run --resume` reads it.
#include "experiments/study/study_snapshot.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto snapshot = parse_snapshot(fuzz::as_text(data, size), "study.json");
  if (!snapshot) fuzz::require_bounded_message(snapshot.error().message);
  return 0;
}
