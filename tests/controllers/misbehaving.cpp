// One library per way of misbehaving, chosen at compile time by MISBEHAVE (tests/CMakeLists.txt).
#include <automode/controller.h>

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>

using namespace automode::sdk;

class Misbehaving : public Controller {
 public:
  void reset() override { tick_ = 0; }
  Wheels step(const Inputs&, Random&) override {
    if (++tick_ < 5) return {0.05, 0.05};
#if MISBEHAVE == 1
    std::raise(SIGSEGV);
#elif MISBEHAVE == 2
    for (;;) __asm__ __volatile__("");  // spins without being optimised away
#elif MISBEHAVE == 3
    return {std::numeric_limits<double>::quiet_NaN(), 0};
#elif MISBEHAVE == 4
    return {0.05, 0.2};
#elif MISBEHAVE == 5
    throw std::runtime_error("boom");
#elif MISBEHAVE == 6
    // forks once a process that would outlive the run, and says where it is
    static bool forked = false;
    if (!forked) {
      forked = true;
      const pid_t child = ::fork();
      if (child == 0) {
        for (;;) ::pause();
      }
      if (const char* file = std::getenv("AUTOMODE_TEST_FORKED_PID_FILE")) std::ofstream(file) << child << "\n";
    }
#elif MISBEHAVE == 7
    // writes into the host's socket, as a library that mistakes file descriptor 3 for its own would
    const unsigned char garbage[16] = {0xde, 0xad, 0xbe, 0xef, 0xff, 0xff, 0xff, 0x7f, 1, 2, 3, 4, 5, 6, 7, 8};
    if (::write(3, garbage, sizeof garbage) < 0) std::abort();
#endif
    return {};
  }

 private:
  int tick_ = 0;
};
AUTOMODE_CONTROLLER(Misbehaving)
