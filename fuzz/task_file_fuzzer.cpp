// Task files (tasks.md §9): a task or a message naming the field, never a crash or a hang.
#include "fuzz/fuzz_input.h"
#include "tasks/task_file.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto task = parse_task_json(fuzz::as_text(data, size), "fuzz.json");
  if (!task) fuzz::require_bounded_message(task.error().message);
  return 0;
}
