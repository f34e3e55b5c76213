#include "tasks/task_catalog.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/util/number_format.h"
#include "core/util/text_file.h"
#include "tasks/embedded_task_files.h"
#include "tasks/objectives/objective_factory.h"
#include "tasks/objectives/region_grid.h"
#include "tasks/task_file.h"
#include "tasks/task_validator.h"

namespace automode {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct BuiltinTask {
  std::string id;  // lower case
  Expected<TaskDefinition> task;
  std::string_view text;
};

// parsed once, read-only afterwards
const std::vector<BuiltinTask>& builtins() {
  static const std::vector<BuiltinTask> tasks = [] {
    static const std::vector<std::string> order = {"sca", "lcn", "cfa", "spc", "aac", "aggregation", "foraging", "smoke"};
    std::vector<BuiltinTask> out;
    for (const EmbeddedFile& f : embedded_task_files()) {
      Expected<TaskDefinition> t = parse_task_json(f.text, "builtin:" + std::string(f.name));
      std::string id = t ? lower(t->id) : lower(std::string(f.name.substr(0, f.name.rfind('.'))));
      out.push_back({std::move(id), std::move(t), f.text});
    }
    auto rank = [&](const std::string& id) {
      auto it = std::find(order.begin(), order.end(), id);
      return static_cast<size_t>(it - order.begin());
    };
    std::stable_sort(out.begin(), out.end(), [&](const BuiltinTask& a, const BuiltinTask& b) {
      const size_t ra = rank(a.id), rb = rank(b.id);
      return ra != rb ? ra < rb : a.id < b.id;
    });
    return out;
  }();
  return tasks;
}

std::string fmt(double v) { return format_stream_default(v); }

const char* color_name(PatchColor c) { return c == PatchColor::Black ? "black" : "white"; }

std::string floor_name(double luminance) {
  if (luminance == kLuminanceGray) return "gray";
  if (luminance == kLuminanceBlack) return "black";
  if (luminance == kLuminanceWhite) return "white";
  return fmt(luminance);
}

}  // namespace

Expected<std::string> find_task_text(const std::string& name_or_file) {
  const std::string key = lower(name_or_file);
  for (const BuiltinTask& b : builtins())
    if (b.id == key) return std::string(b.text);
  return read_text_file(name_or_file,
                        "unknown task \"" + name_or_file + "\": neither a built-in id nor a readable task file");
}

std::vector<std::string> builtin_task_ids() {
  std::vector<std::string> ids;
  for (const BuiltinTask& b : builtins()) ids.push_back(b.id);
  return ids;
}

Expected<TaskDefinition> find_task(const std::string& name_or_file) {
  const std::string key = lower(name_or_file);
  // a built-in whose file is named after the id needs no parse of the others (fast start-up for
  // irace's one-run-per-process target runner)
  for (const EmbeddedFile& f : embedded_task_files()) {
    if (lower(std::string(f.name)) != key + ".json") continue;
    Expected<TaskDefinition> t = parse_task_json(f.text, "builtin:" + std::string(f.name));
    if (t && lower(t->id) == key) return t;
  }
  if (key.find('/') != std::string::npos || (key.size() > 5 && key.substr(key.size() - 5) == ".json")) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(name_or_file, ec)) return load_task_file(name_or_file);
  }
  for (const BuiltinTask& b : builtins())
    if (b.id == key) return b.task;
  std::error_code ec;
  if (std::filesystem::is_regular_file(name_or_file, ec)) return load_task_file(name_or_file);
  std::string known;
  for (const BuiltinTask& b : builtins()) known += (known.empty() ? "" : ", ") + b.id;
  return Error{"unknown task \"" + name_or_file + "\": neither a built-in id (" + known + ") nor a task file"};
}

std::string describe_task(const TaskDefinition& t) {
  std::ostringstream s;
  const Dodecagon arena = t.dodecagon();
  s << t.id << " - " << t.name << "\n";
  if (!t.defined_by.empty()) s << "  defined by:  " << t.defined_by << "\n";
  if (!t.description.empty()) s << "  description: " << t.description << "\n";
  s << "  conformance: " << t.conformance << "\n";
  s << "  duration:    " << fmt(t.duration_s) << " s = " << t.ticks() << " ticks of " << fmt(t.tick_s) << " s\n";
  s << "  arena:       dodecagon side " << fmt(t.arena.side_m) << " m (apothem " << fmt(arena.apothem()) << " m, area "
    << fmt(arena.area()) << " m^2), walls " << fmt(t.arena.wall_thickness_m) << " m thick, " << fmt(t.arena.wall_height_m)
    << " m high\n";
  s << "  floor:       " << floor_name(t.floor_base) << "\n";
  if (t.patches.empty()) s << "  patches:     none\n";
  for (size_t i = 0; i < t.patches.size(); ++i)
    s << "  patch " << i << ":     " << color_name(t.patches[i].color) << " " << describe_region(t.patches[i].shape) << "\n";
  if (t.lights.empty()) s << "  lights:      none\n";
  for (const LightSource& l : t.lights)
    s << "  light:       (" << fmt(l.x) << ", " << fmt(l.y) << ", " << fmt(l.z) << ") intensity " << fmt(l.intensity) << "\n";
  if (t.obstacles.empty()) s << "  obstacles:   none\n";
  for (size_t i = 0; i < t.obstacles.size(); ++i) {
    const Obstacle& o = t.obstacles[i];
    s << "  obstacle " << i << ":  box " << fmt(o.footprint.size.x) << " x " << fmt(o.footprint.size.y) << " x "
      << fmt(o.height) << " @ (" << fmt(o.footprint.center.x) << ", " << fmt(o.footprint.center.y) << ")";
    if (o.footprint.yaw != 0) s << " yaw " << fmt(o.footprint.yaw * 180 / std::numbers::pi) << " deg";
    s << "\n";
  }
  s << "  robots:      " << t.robot_count << ", placed uniformly in the disc r " << fmt(t.placement.radius_m) << " m (max "
    << t.placement.max_tries << " tries)\n";
  s << "  rab:         range " << fmt(t.rab.range_m) << " m, loss " << fmt(t.rab.loss_probability) << "\n";
  s << "  objective:   " << t.objective.measure << ", " << (t.objective.direction == Direction::Max ? "maximise" : "minimise");
  if (t.objective.definition) s << ": " << describe_objective(*t.objective.definition);
  s << "\n";
  for (const TaskIssue& issue : check_paper_constraints(t))
    s << "  " << (issue.error ? "4.1.1 error: " : "warning:     ") << issue.field << ": " << issue.message << "\n";
  return s.str();
}

}  // namespace automode
