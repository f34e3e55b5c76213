// U-Human controllers of the reduced Study A, written by a non-expert in about ten minutes per task
// (the paper's experts had four hours each). One source, one library per task: AUTOMODE_TASK_<ID>.
// Common parts: turn away from what the front sensors see, otherwise a random walk.
#include <automode/controller.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace automode::sdk;

namespace {

constexpr double kV = 0.12;  // m/s
constexpr double kPi = std::numbers::pi;

// wheel speeds that turn the robot toward `bearing` (radians, 0 ahead, counter-clockwise) while driving
[[maybe_unused]] Wheels toward(double bearing) {
  const double a = std::remainder(bearing, 2 * kPi);  // (−π, π]
  if (std::abs(a) > kPi / 2) return a > 0 ? Wheels{-kV, kV} : Wheels{kV, -kV};
  const double k = a / (kPi / 2);  // −1..1: the outer wheel at full speed, the inner one slower
  return {kV * std::min(1.0, 1 - k), kV * std::min(1.0, 1 + k)};
}

// the direction of the light, from the 8 sensors' readings as vectors
[[maybe_unused]] bool light_bearing(const Inputs& in, double& bearing) {
  static constexpr double kAngle[8] = {17, 50, 90, 150, 210, 270, 310, 343};
  double x = 0, y = 0;
  for (int i = 0; i < 8; ++i) {
    x += in.light(i) * std::cos(kAngle[i] * kPi / 180);
    y += in.light(i) * std::sin(kAngle[i] * kPi / 180);
  }
  if (std::hypot(x, y) < 1e-3) return false;
  bearing = std::atan2(y, x);
  return true;
}

[[maybe_unused]] int nearest(const Inputs& in) {
  int best = -1;
  for (int m = 0; m < in.neighbour_count(); ++m)
    if (best < 0 || in.neighbour(m).range < in.neighbour(best).range) best = m;
  return best;
}

}  // namespace

class UHumanNonExpert : public Controller {
 public:
  void reset() override { turning_ = 0; }

  Wheels step(const Inputs& in, Random& random) override {
    const double left = in.proximity(0) + in.proximity(1), right = in.proximity(7) + in.proximity(6);
    const bool blocked = left + right > 0.1;
    [[maybe_unused]] const Ground g = in.ground(1);  // LCN does not look at the floor
#if defined(AUTOMODE_TASK_SCA)
    // the shelter's floor is white: stay there
    if (g == Ground::White) return {0, 0};
#elif defined(AUTOMODE_TASK_AAC)
    // the black disc near the light: go to the light, stop on black
    if (g == Ground::Black) return {0, 0};
    double b = 0;
    if (!blocked && light_bearing(in, b)) return toward(b);
#elif defined(AUTOMODE_TASK_LCN)
    // spread out, but stop while someone is in range so the network holds
    const int n = nearest(in);
    if (n >= 0 && !blocked) return in.neighbour(n).range < 0.12 ? toward(in.neighbour(n).bearing + kPi) : Wheels{0, 0};
#elif defined(AUTOMODE_TASK_CFA)
    // leave black areas straight on; move away from neighbours closer than 0.3 m, else stay
    if (g == Ground::Black) return {kV, kV};
    const int n = nearest(in);
    if (!blocked) {
      if (n >= 0 && in.neighbour(n).range < 0.3) return toward(in.neighbour(n).bearing + kPi);
      if (n >= 0) return {0, 0};
    }
#elif defined(AUTOMODE_TASK_SPC)
    // stop on the black circle's edge; on the white square keep 0.1 m from each other
    if (g == Ground::Black) return {0, 0};
    if (g == Ground::White && !blocked) {
      const int n = nearest(in);
      if (n < 0 || in.neighbour(n).range > 0.1) return {0, 0};
      return toward(in.neighbour(n).bearing + kPi);
    }
#else
#error "define AUTOMODE_TASK_<ID>"
#endif
    if (blocked) return left > right ? Wheels{kV, -kV} : Wheels{-kV, kV};
    if (turning_ > 0) {
      --turning_;
      return {-kV, kV};
    }
    if (random.bernoulli(0.02)) turning_ = 1 + random.below(15);
    return {kV, kV};
  }

 private:
  int turning_ = 0;
};

AUTOMODE_CONTROLLER(UHumanNonExpert)
