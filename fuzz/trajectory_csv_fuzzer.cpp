// Trajectory (pose log) CSVs that `automode score` reads, on the smoke task (short, few robots).
#include "fuzz/fuzz_input.h"
#include "tasks/task_catalog.h"
#include "tasks/trajectory_log.h"

using namespace automode;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const TaskDefinition task = *find_task("smoke");
  auto poses = read_pose_log(fuzz::as_text(data, size), "fuzz.csv", task);
  if (!poses) fuzz::require_bounded_message(poses.error().message);
  return 0;
}
