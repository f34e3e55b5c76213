// A design's run ledger (evaluations.csv), as --resume reads it.
#include "experiments/design/run_ledger.h"
#include "fuzz/fuzz_input.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::as_text(data, size);
  // verified against a chain start, and read for its seeds only, as the study runner does
  (void)parse_ledger(text, "evaluations.csv", std::string("0000000000000000"));
  auto ledger = parse_ledger(text, "evaluations.csv", std::nullopt);
  if (!ledger) {
    fuzz::require_bounded_message(ledger.error().message);
  } else {
    fuzz::require(ledger->complete_bytes <= text.size(), "the complete rows lie within the file");
    fuzz::require(ledger->complete_bytes == 0 || text[ledger->complete_bytes - 1] == '\n', "complete rows end at a newline");
  }
  return 0;
}
