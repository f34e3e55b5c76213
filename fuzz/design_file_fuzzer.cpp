// Design files a study or `evaluate --design` reads: .fsm files, C-Human session records (.jsonl),
// design.json and plain FSM text. The first byte picks which, the rest is the content.
#include "experiments/records/design_file.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kNames[] = {"fuzz.fsm", "fuzz.jsonl", "design.json", "fuzz.txt"};
  const std::string content = fuzz::as_text(data + 1, size - 1);
  auto design = parse_design_file(content, kNames[data[0] % 4]);
  if (!design) {
    fuzz::require_bounded_message(design.error().message);
  } else {
    // what a design file yields is canonical: it reads again as a design text
    auto again = canonical_design_text(design->text);
    fuzz::require(again.ok() && *again == design->text, "a design file yields canonical design text", design->text);
  }
  return 0;
}
