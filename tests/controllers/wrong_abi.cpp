// A library built against a future SDK: its entry point carries ABI version 99.
#include <automode/controller.h>

extern "C" {
[[noreturn]] static void* never(const automode_robot_info*) { __builtin_trap(); }
extern __attribute__((visibility("default"))) const automode_controller_exports automode_controller_entry;
const automode_controller_exports automode_controller_entry = {
    99, sizeof(automode_controller_exports), "Future", &never, nullptr, nullptr, nullptr, nullptr};
}
