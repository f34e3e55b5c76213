// An example U-Human controller: drive straight, turn away from whatever the front sensors see,
// and now and then turn for a random while, so the swarm spreads over the arena.
#include <automode/controller.h>

using namespace automode::sdk;

class ObstacleAvoidance : public Controller {
 public:
  void reset() override { turning_ = 0; }

  Wheels step(const Inputs& in, Random& random) override {
    constexpr double v = 0.12;  // m/s
    const double left = in.proximity(0) + in.proximity(1);   // 17° and 50°, front left
    const double right = in.proximity(7) + in.proximity(6);  // 343° and 310°, front right
    if (left + right > 0.1) return left > right ? Wheels{v, -v} : Wheels{-v, v};  // turn away
    if (turning_ > 0) {
      --turning_;
      return {-v, v};
    }
    if (random.bernoulli(0.02)) turning_ = 1 + random.below(15);  // up to 1.5 s of turning
    return {v, v};
  }

 private:
  int turning_ = 0;
};

AUTOMODE_CONTROLLER(ObstacleAvoidance)
