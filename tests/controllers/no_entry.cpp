// A shared library that is not a controller.
extern "C" __attribute__((visibility("default"))) int not_a_controller() { return 1; }
