#include "headless/controller_skeleton.h"

#include <cctype>

namespace automode::cli {

namespace {

std::string replace_all(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

const char* kCmake = R"skeleton(cmake_minimum_required(VERSION 3.16)
project(@NAME@ LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)  # optimised, and gdb and valgrind still show source lines
endif()

# automode/controller.h: the studio that generated this project, an installed studio, or
# -DAUTOMODE_SDK_DIR=<studio>/core/sdk (or the environment variable AUTOMODE_SDK_DIR)
find_path(AUTOMODE_SDK_DIR automode/controller.h
  HINTS ENV AUTOMODE_SDK_DIR @SDK_DIRS@
  DOC "directory holding automode/controller.h")
if(NOT AUTOMODE_SDK_DIR)
  message(FATAL_ERROR "automode/controller.h not found: configure with -DAUTOMODE_SDK_DIR=<studio>/core/sdk")
endif()

# a plug-in loaded by the studio's controller host: build/lib@NAME@.so
add_library(@NAME@ MODULE @NAME@.cpp)
target_include_directories(@NAME@ PRIVATE ${AUTOMODE_SDK_DIR})
target_compile_options(@NAME@ PRIVATE -Wall -Wextra)
set_target_properties(@NAME@ PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
)skeleton";

const char* kSource = R"skeleton(// @NAME@: a U-Human controller for one e-puck of the swarm (AutoMoDe Studio, RM1).
//
// Build, score and watch it with ./run.sh (see README.md). As generated, every robot stands still.
// Write your behaviour in step(); keep any state you need as members (one object per robot).
#include <automode/controller.h>

#include <algorithm>
#include <cmath>

using automode::sdk::Ground;
using automode::sdk::Inputs;
using automode::sdk::Random;
using automode::sdk::RobotInfo;
using automode::sdk::Wheels;

class @NAME@ : public automode::sdk::Controller {
 public:
  // Called once per robot when the library is loaded. info.id is 1..info.robot_count.
  void init(const RobotInfo& info) override { id_ = info.id; }

  // Called at the start of every run: forget what the previous run left behind.
  void reset() override {}

  // Called every control step (0.1 s). Read the RM1 inputs, return the wheel speeds in m/s.
  Wheels step(const Inputs& in, Random& random) override {
    // Proximity, 8 sensors, i = 0..7 at 17°, 50°, 90°, 150°, 210°, 270°, 310°, 343° (0° = front,
    // counter-clockwise): 0 = nothing within ~5 cm, up to 1 = touching.
    //   double front = std::max(in.proximity(0), in.proximity(7));
    //
    // Light, the same 8 directions: 0 (dark) up to 1 (facing the light from close).
    //   double light_left = in.light(1) + in.light(2);
    //
    // Ground, 3 sensors j = 0..2 (left, centre, right): Ground::Black, Ground::Gray or Ground::White.
    //   bool on_black = in.ground(0) == Ground::Black;
    //
    // Neighbours heard this step by range-and-bearing (up to 0.7 m): their number, and for each the
    // range in metres (body to body) and the bearing in radians, [0, 2π), 0 = straight ahead.
    //   int n = in.neighbour_count();
    //   for (int m = 0; m < n; ++m) { double r = in.neighbour(m).range, b = in.neighbour(m).bearing; }
    //
    // Random numbers: only from `random`, the robot's own stream, so that every run can be
    // reproduced from its seed. random.uniform() in [0, 1), random.uniform(a, b), random.normal(),
    // random.below(m) in {0..m-1}, random.bernoulli(p).
    //
    // Wheels: {left, right} in m/s, each within [-0.16, 0.16]. A speed outside that range, a NaN,
    // a crash or a step that hangs stops the run and is reported with its seed.
    //   return {0.1, 0.1};                           // straight ahead
    //   if (front > 0.1) return {-0.1, 0.1};         // turn on the spot, to the left
    (void)in;
    (void)random;
    return {0.0, 0.0};
  }

 private:
  int id_ = 0;
};

AUTOMODE_CONTROLLER(@NAME@)
)skeleton";

const char* kRun = R"skeleton(#!/bin/sh
# Build @NAME@, score it on a task and show it in the studio: the U-Human loop.
#   ./run.sh [TASK] [RUNS]     TASK: a built-in task id or a task file (default @TASK@), RUNS (default 10)
#   NO_SHOW=1 ./run.sh         score only, do not open the studio
# Every build and every scoring is appended to log.jsonl; the scores and the source scored are kept in runs/.
set -eu
cd "$(dirname "$0")"
task=${1:-@TASK@}
runs=${2:-10}
automode=${AUTOMODE:-@AUTOMODE@}
studio=${AUTOMODE_STUDIO:-@STUDIO@}
now() { date -u +%Y-%m-%dT%H:%M:%SZ; }

[ -f build/CMakeCache.txt ] || cmake -S . -B build > /dev/null
if cmake --build build; then
  printf '{"event":"build","time":"%s","ok":true}\n' "$(now)" >> log.jsonl
else
  printf '{"event":"build","time":"%s","ok":false}\n' "$(now)" >> log.jsonl
  exit 1
fi

# the scores, with a copy of the source that produced them
mkdir -p runs
stamp="runs/$(date -u +%Y%m%dT%H%M%SZ)-$task"
if ! "$automode" evaluate --controller build/lib@NAME@.so --task "$task" --runs "$runs" --format json > "$stamp.json.tmp"; then
  rm -f "$stamp.json.tmp"
  printf '{"event":"evaluate","time":"%s","task":"%s","runs":%s,"ok":false}\n' "$(now)" "$task" "$runs" >> log.jsonl
  exit 1
fi
mv "$stamp.json.tmp" "$stamp.json"
cp @NAME@.cpp "$stamp-@NAME@.cpp"
printf '{"event":"evaluate","time":"%s","task":"%s","runs":%s,"ok":true,"result":"%s.json"}\n' "$(now)" "$task" "$runs" "$stamp" >> log.jsonl
echo "@NAME@ on $task, seeds 1..$runs ($stamp.json):"
grep -E '"(mean|median)"' "$stamp.json"

if [ -z "${NO_SHOW:-}" ] && [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$studio" --task "$task" --controller "$PWD"   # the project: its Build & play rebuilds it
fi
)skeleton";

const char* kReadme = R"skeleton(# @NAME@ — a U-Human controller

Generated by `automode controller new @NAME@`. The class in `@NAME@.cpp` is one e-puck's
controller, written against the RM1 interface of AutoMoDe Studio (`automode/controller.h`). As
generated it compiles, runs and leaves every robot motionless.

    ./run.sh                 # build, score 10 runs on @TASK@, then open the studio on it
    ./run.sh sca 20          # another task, 20 runs
    NO_SHOW=1 ./run.sh       # build and score only

By hand:

    cmake -S . -B build && cmake --build build
    @AUTOMODE@ evaluate --controller build/lib@NAME@.so --task @TASK@ --runs 10
    @STUDIO@ --task @TASK@ --controller .

In the studio the Controller dock rebuilds the library, reloads it and plays it in the arena with
the objective value.

Debuggers: every run starts `automode-controller-host`, the process that loads the library. Put gdb
(or valgrind) in front of it with the environment variable `AUTOMODE_CONTROLLER_HOST`:

    printf '#!/bin/sh\nexec gdb -q -batch -ex run -ex bt --args @HOST@\n' > gdb-host.sh && chmod +x gdb-host.sh
    AUTOMODE_CONTROLLER_HOST=$PWD/gdb-host.sh @AUTOMODE@ evaluate --controller build/lib@NAME@.so \
        --task @TASK@ --runs 1 --controller-timeout 600

gdb prints the backtrace of the crashing `step()` (the first, normal exit is the library check).
For valgrind use `exec valgrind --error-exitcode=1 @HOST@` in the script.

Rules (robot-model.md §10 of the specification): read only the inputs given to `step()`; draw
random numbers only from its `Random`; return speeds within ±0.16 m/s. A crash, a hang (a tick
longer than 2 s, `--controller-timeout`), a NaN or an out-of-range speed stops the run and is
reported with its seed.

`log.jsonl` records every build and every scoring with its time; `runs/` keeps the scores.
)skeleton";

}  // namespace

std::string check_controller_name(const std::string& name) {
  if (name.empty()) return "expected a name";
  if (!std::isalpha(static_cast<unsigned char>(name[0])))
    return "'" + name + "': expected a C++ class name starting with a letter";
  for (char ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_')
      return "'" + name + "': expected letters, digits and '_' only (it becomes the class and the library name)";
  return "";
}

std::map<std::string, std::string> controller_skeleton(const SkeletonSettings& s) {
  auto fill = [&](const char* text) {
    std::string t = replace_all(text, "@NAME@", s.name);
    t = replace_all(t, "@TASK@", s.task);
    t = replace_all(t, "@SDK_DIRS@", s.sdk_dirs);
    t = replace_all(t, "@AUTOMODE@", s.automode);
    t = replace_all(t, "@HOST@", s.host);
    return replace_all(t, "@STUDIO@", s.studio);
  };
  return {{"CMakeLists.txt", fill(kCmake)},
          {s.name + ".cpp", fill(kSource)},
          {"run.sh", fill(kRun)},
          {"README.md", fill(kReadme)},
          {".gitignore", "build/\nruns/\n"}};
}

}  // namespace automode::cli
