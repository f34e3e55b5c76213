// Tracking logs of real robots with their metadata side file (input: CSV, NUL, JSON), on AAC.
#include "fuzz/fuzz_input.h"
#include "tasks/task_catalog.h"
#include "tasks/tracking_import.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const TaskDefinition task = *find_task("aac");
  const auto [csv, metadata] = fuzz::split_at_nul(fuzz::as_text(data, size));
  auto run = import_tracking_text(csv, "fuzz.csv", metadata, metadata.empty() ? "" : "fuzz.json", task);
  if (!run) fuzz::require_bounded_message(run.error().message);
  return 0;
}
