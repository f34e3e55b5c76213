// Reads every RM1 variable and its CONTROL stream; tests/simulation/controller_process_test.cpp
// computes the same speeds in-process from the RM1.2 layer and expects identical runs.
#include <automode/controller.h>

#include <algorithm>
#include <cmath>

using namespace automode::sdk;

class EveryInput : public Controller {
 public:
  void init(const RobotInfo& info) override { id_ = info.id; }
  void reset() override { ticks_ = 0; }
  Wheels step(const Inputs& in, Random& random) override {
    ++ticks_;
    double front = in.proximity(0) + in.proximity(7), left = in.light(1) + in.light(2);
    double nb = 0;
    for (int m = 0; m < in.neighbour_count(); ++m) nb += in.neighbour(m).range * std::cos(in.neighbour(m).bearing);
    const double g = static_cast<int>(in.ground(0)) + static_cast<int>(in.ground(2));
    const double noise = random.uniform(-0.01, 0.01) + 0.001 * random.normal();
    const double l = 0.08 - 0.05 * front + 0.01 * left + 0.002 * nb + 0.01 * g + noise;
    const double r = 0.08 + 0.05 * front - 0.01 * left + 0.001 * in.neighbour_count() - 0.005 * g + 0.0001 * id_;
    return {std::clamp(l, -0.16, 0.16), std::clamp(r, -0.16, 0.16)};
  }

 private:
  int id_ = 0;
  int ticks_ = 0;
};
AUTOMODE_CONTROLLER(EveryInput)
