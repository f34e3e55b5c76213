// Study files (protocol-and-analysis.md): parsed with no files around them.
#include "experiments/study/study.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto study = parse_study(fuzz::as_text(data, size), "fuzz.json", "/nonexistent-fuzz-base");
  if (!study) fuzz::require_bounded_message(study.error().message);
  return 0;
}
