// Pseudo-reality profiles (docs/pseudo-reality.md).
#include "fuzz/fuzz_input.h"
#include "simulation/pseudo_reality.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto profile = parse_pseudo_reality_profile(fuzz::as_text(data, size), "fuzz.json");
  if (!profile) fuzz::require_bounded_message(profile.error().message);
  return 0;
}
