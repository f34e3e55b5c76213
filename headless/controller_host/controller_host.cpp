// automode-controller-host: loads one U-Human controller library and answers a run's requests on
// fd 3 (simulation/controller_wire.h). Started by simulation/controller_process.cpp, one per run, so
// that whatever the library does cannot harm the process that runs the simulation.
#include <dlfcn.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <string>
#include <vector>

#include "core/random/random_stream.h"
#include "core/sdk/automode/controller.h"
#include "simulation/controller_wire.h"

using namespace automode;

namespace {

constexpr int kFd = wire::kHostFd;

bool reply(wire::Reply code, const std::vector<unsigned char>& payload) {
  const wire::Header h{static_cast<uint32_t>(code), static_cast<uint32_t>(payload.size())};
  return wire::send_all(kFd, &h, sizeof h) && wire::send_all(kFd, payload.data(), payload.size());
}

bool fail(const std::string& message) {
  wire::Writer w;
  w.put_string(message);
  return reply(wire::Reply::Failed, w.bytes());
}

double draw_uniform(void* s) { return static_cast<RandomStream*>(s)->uniform(); }
double draw_normal(void* s) { return static_cast<RandomStream*>(s)->normal(); }

struct Host {
  const automode_controller_exports* entry = nullptr;
  std::vector<void*> robots;
  std::vector<RandomStream> control;
  std::vector<automode_neighbour> neighbours;

  ~Host() {
    if (entry)
      for (void* r : robots) entry->destroy(r);
  }

  /// the pending exception of robot i's last call, as an error message
  bool threw(int i, const char* during, std::string& message) const {
    const char* e = entry->take_error(robots[i]);
    if (!e) return false;
    message = "robot " + std::to_string(i + 1) + ": " + during + " threw: " + e;
    return true;
  }

  bool load(wire::Reader& r) {
    const auto magic = r.get<uint32_t>();
    const auto protocol = r.get<uint32_t>();
    const auto count = r.get<uint32_t>();
    const auto step_s = r.get<double>();
    const auto max_speed = r.get<double>();
    const std::string path = r.get_string();
    if (!r.ok() || magic != wire::kMagic || protocol != wire::kProtocol)
      return fail("automode-controller-host: the studio and its controller host are from different builds");
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) return fail(std::string("cannot load the library: ") + ::dlerror());
    const auto* e = static_cast<const automode_controller_exports*>(::dlsym(handle, AUTOMODE_CONTROLLER_ENTRY_SYMBOL));
    if (!e)
      return fail("no symbol " AUTOMODE_CONTROLLER_ENTRY_SYMBOL
                  ": not an AutoMoDe controller (include <automode/controller.h> and write "
                  "AUTOMODE_CONTROLLER(YourClass) in one .cpp file)");
    // the version is read before anything in the library is called
    if (e->abi_version != AUTOMODE_CONTROLLER_ABI_VERSION)
      return fail("controller ABI version " + std::to_string(e->abi_version) + ", expected " +
                  std::to_string(AUTOMODE_CONTROLLER_ABI_VERSION) +
                  ": rebuild it against this studio's automode/controller.h");
    if (e->entry_size < sizeof(automode_controller_exports) || !e->create || !e->destroy || !e->reset || !e->step ||
        !e->take_error)
      return fail("the entry point " AUTOMODE_CONTROLLER_ENTRY_SYMBOL " is incomplete");
    entry = e;
    for (uint32_t i = 0; i < count; ++i) {
      const automode_robot_info info{static_cast<int32_t>(i + 1), static_cast<int32_t>(count), step_s, max_speed};
      void* robot = e->create(&info);
      if (!robot) return fail("robot " + std::to_string(i + 1) + ": the controller could not be created");
      robots.push_back(robot);
      std::string message;
      if (threw(static_cast<int>(i), "init()", message)) return fail(message);
    }
    control.resize(count);
    wire::Writer w;
    w.put_string(e->name ? e->name : "");
    return reply(wire::Reply::Ok, w.bytes());
  }

  bool reset(wire::Reader& r) {
    for (size_t i = 0; i < robots.size(); ++i) {
      std::array<uint64_t, 4> s{};
      for (auto& word : s) word = r.get<uint64_t>();
      control[i] = RandomStream::from_state(s);
    }
    if (!r.ok()) return fail("short reset message");
    for (size_t i = 0; i < robots.size(); ++i) {
      entry->reset(robots[i]);
      std::string message;
      if (threw(static_cast<int>(i), "reset()", message)) return fail(message);
    }
    return reply(wire::Reply::Ok, {});
  }

  bool step(wire::Reader& r) {
    const auto tick = r.get<uint32_t>();
    wire::Writer out;
    for (size_t i = 0; i < robots.size(); ++i) {
      automode_rm1_inputs in{};
      for (double& v : in.proximity) v = r.get<double>();
      for (double& v : in.light) v = r.get<double>();
      for (int32_t& g : in.ground) g = r.get<int32_t>();
      in.neighbour_count = r.get<int32_t>();
      if (!r.ok() || in.neighbour_count < 0 || in.neighbour_count > 4096) return fail("malformed step message");
      neighbours.resize(static_cast<size_t>(in.neighbour_count));
      for (auto& n : neighbours) {
        n.range_m = r.get<double>();
        n.bearing_rad = r.get<double>();
      }
      if (!r.ok()) return fail("malformed step message");
      in.neighbours = neighbours.data();
      const automode_random random{&control[i], &draw_uniform, &draw_normal};
      const automode_wheels w = entry->step(robots[i], &in, &random);
      std::string message;
      if (threw(static_cast<int>(i), ("step() at tick " + std::to_string(tick)).c_str(), message)) return fail(message);
      out.put(w.left);
      out.put(w.right);
    }
    return reply(wire::Reply::Ok, out.bytes());
  }
};

}  // namespace

int main() {
  Host host;
  std::vector<unsigned char> payload;
  for (;;) {
    wire::Header h;
    if (!wire::recv_all(kFd, &h, sizeof h)) break;  // the run is over
    payload.resize(h.size);
    if (!wire::recv_all(kFd, payload.data(), payload.size())) break;
    wire::Reader r(payload.data(), payload.size());
    bool ok = false;
    switch (static_cast<wire::Op>(h.code)) {
      case wire::Op::Load: ok = host.load(r) && host.entry; break;
      case wire::Op::Reset: ok = host.entry && host.reset(r); break;
      case wire::Op::Step: ok = host.entry && host.step(r); break;
      default: fail("unknown request " + std::to_string(h.code)); break;
    }
    if (!ok) break;  // after a failure the run stops; so does the host
  }
  std::fflush(stdout);
  std::fflush(stderr);
  return 0;
}
