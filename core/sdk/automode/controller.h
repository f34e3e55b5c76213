/* automode/controller.h — AutoMoDe Studio's U-Human controller SDK (robot-model.md §10).
 *
 * A U-Human controller is one C++ class that derives from automode::sdk::Controller and reads the
 * robot's RM1 inputs each control step (0.1 s):
 *   proximity(i), light(i)   i = 0..7, the raw noisy readings of the 8 sensors (index i is RM1's i+1),
 *                            at 17°, 50°, 90°, 150°, 210°, 270°, 310°, 343° from the robot's front
 *   ground(j)                j = 0..2, Ground::Black / Gray / White (all three equal: RM1.1's decision)
 *   neighbour_count()        distinct robots heard this step (range-and-bearing)
 *   neighbour(m)             m < neighbour_count(): range in metres (body to body), bearing in [0, 2π)
 * and returns the two wheel speeds in m/s, each within [−0.16, 0.16]. Random numbers must come from
 * the `Random` passed to step(): it is the robot's own CONTROL stream, so runs are reproducible from
 * their seed. The class is exported with AUTOMODE_CONTROLLER(ClassName) in exactly one .cpp file.
 *
 * One instance is created per robot when the library is loaded (init), reset() is called at the
 * start of every run, step() at every control step. The studio runs the library in a separate
 * process: a crash, a hang, a NaN or an out-of-range speed stops that run and is reported with its
 * seed; it never takes the studio or a study down.
 *
 * The C part below is the binary interface the loader checks: the library exports one data symbol,
 * `automode_controller_entry`, whose first field is the ABI version. Nothing in the library is
 * called before that version has been checked. C++17 or later; no other dependency.
 */
#ifndef AUTOMODE_CONTROLLER_H
#define AUTOMODE_CONTROLLER_H

#include <stdint.h>

#define AUTOMODE_CONTROLLER_ABI_VERSION 1u
#define AUTOMODE_CONTROLLER_ENTRY_SYMBOL "automode_controller_entry"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct automode_neighbour {
  double range_m;      /* body-to-body gap in metres */
  double bearing_rad;  /* direction of the sender in the receiver's frame, [0, 2π), counter-clockwise */
} automode_neighbour;

typedef struct automode_rm1_inputs {
  double proximity[8];
  double light[8];
  int32_t ground[3];  /* 0 black, 1 gray, 2 white */
  int32_t neighbour_count;
  const automode_neighbour* neighbours;
} automode_rm1_inputs;

typedef struct automode_wheels {
  double left;   /* m/s */
  double right;  /* m/s */
} automode_wheels;

typedef struct automode_random {
  void* state;
  double (*uniform)(void* state); /* u in [0, 1) */
  double (*normal)(void* state);  /* N(0, 1) */
} automode_random;

typedef struct automode_robot_info {
  int32_t id;            /* 1..robot_count */
  int32_t robot_count;
  double control_step_s; /* 0.1 */
  double max_wheel_speed; /* 0.16 m/s */
} automode_robot_info;

typedef struct automode_controller_exports {
  uint32_t abi_version; /* AUTOMODE_CONTROLLER_ABI_VERSION of the header the library was built with */
  uint32_t entry_size;  /* sizeof(automode_controller_exports) */
  const char* name;
  void* (*create)(const automode_robot_info* info); /* constructs and init()s one robot's controller */
  void (*destroy)(void* controller);
  void (*reset)(void* controller);
  automode_wheels (*step)(void* controller, const automode_rm1_inputs* inputs, const automode_random* random);
  /* the message of an exception the last call threw (then its result is meaningless), or NULL */
  const char* (*take_error)(void* controller);
} automode_controller_exports;

#ifdef __cplusplus
}  // extern "C"

#include <cmath>
#include <exception>
#include <string>

namespace automode::sdk {

enum class Ground { Black = 0, Gray = 1, White = 2 };

struct Neighbour {
  double range = 0;    ///< metres, body to body
  double bearing = 0;  ///< radians in [0, 2π)
};

struct Wheels {
  double left = 0;   ///< m/s, within [−0.16, 0.16]
  double right = 0;
};

struct RobotInfo {
  int id = 0;
  int robot_count = 0;
  double control_step = 0.1;
  double max_wheel_speed = 0.16;
};

/// The robot's CONTROL stream. Draws follow robot-model.md §12, so they are the same in every build.
class Random {
 public:
  explicit Random(const automode_random& r) : r_(r) {}
  double uniform() { return r_.uniform(r_.state); }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal() { return r_.normal(r_.state); }
  /// integer in {0, …, m−1}
  int below(int m) { return m <= 0 ? 0 : static_cast<int>(std::floor(uniform() * m)); }
  bool bernoulli(double p) { return uniform() < p; }

 private:
  const automode_random& r_;
};

/// The RM1 variables of this control step.
class Inputs {
 public:
  explicit Inputs(const automode_rm1_inputs& in) : in_(in) {}
  double proximity(int i) const { return in_.proximity[i]; }
  double light(int i) const { return in_.light[i]; }
  Ground ground(int j) const { return static_cast<Ground>(in_.ground[j]); }
  int neighbour_count() const { return in_.neighbour_count; }
  Neighbour neighbour(int m) const { return {in_.neighbours[m].range_m, in_.neighbours[m].bearing_rad}; }

 private:
  const automode_rm1_inputs& in_;
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// once per robot, when the library is loaded
  virtual void init(const RobotInfo&) {}
  /// at the start of every run
  virtual void reset() {}
  /// every control step: read the inputs, return the wheel speeds
  virtual Wheels step(const Inputs& inputs, Random& random) = 0;
};

namespace detail {

/// One robot's controller with the message of the last exception it threw.
template <class C>
struct Holder {
  C controller;
  std::string error;
  bool failed = false;
};

template <class F>
void guard(std::string& error, bool& failed, F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    error = e.what();
    failed = true;
  } catch (...) {
    error = "an exception that is not a std::exception";
    failed = true;
  }
}

template <class C>
void* create(const automode_robot_info* info) {
  Holder<C>* h = nullptr;
  try {
    h = new Holder<C>();
  } catch (...) {
    return nullptr;
  }
  RobotInfo ri{info->id, info->robot_count, info->control_step_s, info->max_wheel_speed};
  guard(h->error, h->failed, [&] { h->controller.init(ri); });
  return h;
}
template <class C>
void destroy(void* p) { delete static_cast<Holder<C>*>(p); }
template <class C>
void reset(void* p) {
  auto* h = static_cast<Holder<C>*>(p);
  guard(h->error, h->failed, [&] { h->controller.reset(); });
}
template <class C>
automode_wheels step(void* p, const automode_rm1_inputs* in, const automode_random* r) {
  auto* h = static_cast<Holder<C>*>(p);
  Wheels w;
  guard(h->error, h->failed, [&] {
    Inputs inputs(*in);
    Random random(*r);
    w = h->controller.step(inputs, random);
  });
  return {w.left, w.right};
}
template <class C>
const char* take_error(void* p) {
  auto* h = static_cast<Holder<C>*>(p);
  if (!h->failed) return nullptr;
  h->failed = false;
  return h->error.c_str();
}

}  // namespace detail
}  // namespace automode::sdk

/// Exports ClassName (default-constructible, derived from automode::sdk::Controller) as the
/// library's controller. Use it once, at namespace scope, in one .cpp file.
#define AUTOMODE_CONTROLLER(ClassName)                                                              \
  extern "C" {                                                                                      \
  extern __attribute__((visibility("default"))) const automode_controller_exports automode_controller_entry; \
  const automode_controller_exports automode_controller_entry = {                                  \
      AUTOMODE_CONTROLLER_ABI_VERSION,                                                              \
      sizeof(automode_controller_exports),                                                          \
      #ClassName,                                                                                   \
      &automode::sdk::detail::create<ClassName>,                                                    \
      &automode::sdk::detail::destroy<ClassName>,                                                   \
      &automode::sdk::detail::reset<ClassName>,                                                     \
      &automode::sdk::detail::step<ClassName>,                                                      \
      &automode::sdk::detail::take_error<ClassName>};                                               \
  }

#endif /* __cplusplus */

#endif /* AUTOMODE_CONTROLLER_H */
