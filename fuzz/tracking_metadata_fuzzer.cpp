// A tracking log's metadata side file alone.
#include "fuzz/fuzz_input.h"
#include "tasks/tracking_metadata.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto metadata = parse_tracking_metadata(fuzz::as_text(data, size), "fuzz.json");
  if (!metadata) fuzz::require_bounded_message(metadata.error().message);
  return 0;
}
