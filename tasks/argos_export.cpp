#include "tasks/argos_export.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/util/number_format.h"
#include "core/version.h"

namespace automode {

namespace {

std::string num(double v) { return format_shortest(std::fabs(v) < 1e-15 ? 0.0 : v); }
std::string deg(double rad) { return num(std::round(rad * 180 / std::numbers::pi * 1e9) / 1e9); }
std::string vec3(double x, double y, double z) { return num(x) + "," + num(y) + "," + num(z); }

class XmlOut {
 public:
  void line(int indent, const std::string& text) { out_ += std::string(2 * indent, ' ') + text + "\n"; }
  void comment(int indent, const std::string& text) { line(indent, "<!-- " + xml_comment_text(text) + " -->"); }
  void blank() { out_ += "\n"; }
  void banner(const std::string& title) {
    const std::string stars(title.size() + 4, '*');
    line(1, "<!-- " + stars + " -->");
    line(1, "<!-- * " + title + " * -->");
    line(1, "<!-- " + stars + " -->");
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

std::string attr(const std::string& name, const std::string& value) {
  return " " + name + "=\"" + xml_attribute_escape(value) + "\"";
}

void write_loop_functions(XmlOut& x, const TaskDefinition& task, const ArgosExport& e, const ArgosExportOptions& o) {
  x.banner("Loop functions");
  if (!e.loop_function) {
    for (const std::string& n : e.notes) x.comment(1, n);
    return;
  }
  const ArgosLoopFunction& l = *e.loop_function;
  x.comment(1, "Loop function of task " + task.id + ": " + std::string(l.source) + ". It paints the floor, " +
                   (l.adds_obstacles ? "adds its obstacles, " : "") + "places the robots and computes the objective.");
  x.comment(1, "Known differences between this loop function and the task " + task.id + ":");
  for (const std::string& n : e.notes) x.comment(1, "- " + n);
  const std::string library = o.loop_functions_build + "/loop-functions/chocolate/" + std::string(l.task_id) + "/" +
                              std::string(l.library);
  x.line(1, "<loop_functions" + attr("library", library) + attr("label", std::string(l.label)) + ">");
  x.line(2, "<params" + attr("dist_radius", num(task.placement.radius_m)) +
                attr("number_robots", std::to_string(task.robot_count)) + "/>");
  x.line(1, "</loop_functions>");
}

void write_controller(XmlOut& x, const TaskDefinition& task, const ArgosExportOptions& o) {
  x.banner("Controllers");
  const std::string range = num(task.rab.range_m);
  x.line(1, "<controllers>");
  x.line(2, "<automode_controller id=\"automode\"" + attr("library", o.automode_library) + ">");
  x.line(3, "<actuators>");
  x.line(4, "<epuck_wheels implementation=\"default\" noise_std_dev=\"0.05\"/>");
  x.line(4, "<epuck_rgb_leds implementation=\"default\" medium=\"leds\"/>");
  x.line(4, "<epuck_range_and_bearing implementation=\"medium\" medium=\"rab\" data_size=\"4\"" + attr("range", range) + "/>");
  x.line(3, "</actuators>");
  x.line(3, "<sensors>");
  x.line(4, "<epuck_proximity implementation=\"default\" show_rays=\"false\" noise_level=\"0.05\" calibrated=\"true\"/>");
  // no range noise: the demiurge files misspell its attribute, so ARGoS never applied any (robot-model.md §8)
  x.line(4, "<epuck_range_and_bearing implementation=\"medium\" medium=\"rab\" data_size=\"4\"" +
                attr("loss_probability", num(task.rab.loss_probability)) + " calibrated=\"true\"/>");
  x.line(4, "<epuck_light implementation=\"default\" show_rays=\"false\" noise_level=\"0.05\" calibrated=\"true\"/>");
  x.line(4, "<epuck_ground implementation=\"rot_z_only\" noise_level=\"0.05\" calibrated=\"true\"/>");
  // AutoMoDeController::Init asks for it with the other sensors; without it every robot logs
  // "Error while initializing a Sensor!" (declared as in the demiurge scenario files)
  x.line(4, "<epuck_omnidirectional_camera implementation=\"rot_z_only\" medium=\"leds\" show_rays=\"false\"/>");
  x.line(3, "</sensors>");
  x.line(3, "<params" + attr("fsm-config", o.fsm) + "/>");
  x.line(2, "</automode_controller>");
  x.line(1, "</controllers>");
}

void write_walls(XmlOut& x, const TaskDefinition& task) {
  const Dodecagon d = task.dodecagon();
  const double a = d.apothem(), t = task.arena.wall_thickness_m, h = task.arena.wall_height_m;
  const double length = 2 * (a + t) * std::tan(std::numbers::pi / 12);  // the outer side: corners close
  auto shown = [](double v) { return format_stream_default(v); };
  x.comment(2, "Dodecagonal arena, side " + shown(task.arena.side_m) + " m: 12 walls " + shown(t) + " m thick, " +
                   shown(h) + " m high, " + shown(length) + " m long, inner faces on the apothem " + shown(a) +
                   " m (tasks.md 1). The public scenario files centre 0.66 m walls at 1.231 m, so their inner faces "
                   "lie at 1.226 m.");
  for (int k = 0; k < 12; ++k) {
    const Vec2 c = d.normal(k) * (a + t / 2);
    x.line(2, "<box id=\"wall_" + std::to_string(k + 1) + "\"" + attr("size", vec3(t, length, h)) + " movable=\"false\">");
    x.line(3, "<body" + attr("position", vec3(c.x, c.y, 0)) + attr("orientation", num(30.0 * k) + ",0,0") + "/>");
    x.line(2, "</box>");
  }
}

void write_obstacle(XmlOut& x, int index, const Obstacle& ob, int indent) {
  const OrientedBox& b = ob.footprint;
  x.line(indent, "<box id=\"obstacle_" + std::to_string(index) + "\"" + attr("size", vec3(b.size.x, b.size.y, ob.height)) +
                     " movable=\"false\">");
  x.line(indent + 1, "<body" + attr("position", vec3(b.center.x, b.center.y, 0)) + attr("orientation", deg(b.yaw) + ",0,0") + "/>");
  x.line(indent, "</box>");
}

// A task without light still needs a light entity for ARGoS's light sensor: intensity 0 has the
// effect of none (tasks.md 2); far from the swarm, inside the arena box.
constexpr LightSource kUnlitLight{0, -4, 0.4, 0};

// ARGoS indexes every entity in grids spanning the arena box, centre ± size / 2, and stops on a
// position outside it (CGrid::PositionToCell). The box is centred on the origin, as in the demiurge
// files, so the floor (z = 0) lies mid-grid, and holds the walls, every light and obstacle (the loop
// function's own too), the placement disc and the e-pucks with a margin; at least the demiurge
// files' 10 m square.
struct ArenaBox {
  double side = 10;   // x and y
  double height = 2;  // z, from −height/2 to height/2
};

ArenaBox arena_box(const TaskDefinition& task, const ArgosExport& e, const ArgosExportOptions& o) {
  constexpr double kEpuckTop = 0.122;     // argos3-epuck: the omnidirectional camera's elevation
  constexpr double kEpuckRadius = 0.035;  // argos3-epuck: body radius
  constexpr double kMargin = 0.25;
  const double outer_apothem = task.dodecagon().apothem() + task.arena.wall_thickness_m;
  double reach = outer_apothem / std::cos(std::numbers::pi / 12);  // the walls' outer corners
  double top = std::max(task.arena.wall_height_m, kEpuckTop);
  auto light = [&](const LightSource& l) {
    reach = std::max({reach, std::fabs(l.x), std::fabs(l.y)});
    top = std::max(top, l.z);
  };
  auto obstacle = [&](const Obstacle& ob) {
    reach = std::max(reach, std::hypot(ob.footprint.center.x, ob.footprint.center.y) +
                                std::hypot(ob.footprint.size.x, ob.footprint.size.y) / 2);
    top = std::max(top, ob.height);
  };
  for (const LightSource& l : task.lights) light(l);
  if (task.lights.empty()) light(kUnlitLight);
  for (const Obstacle& ob : task.obstacles) obstacle(ob);
  if (e.loop_function)
    for (const Obstacle& ob : loop_function_obstacles(*e.loop_function)) obstacle(ob);
  reach = std::max(reach, task.placement.radius_m + kEpuckRadius);
  for (const Pose& p : o.initial_poses) reach = std::max(reach, std::hypot(p.x, p.y) + kEpuckRadius);
  auto half_metres_up = [](double v) { return std::ceil(v * 2) / 2; };  // readable sizes
  return {std::max(10.0, 2 * half_metres_up(reach + kMargin)), 2 * half_metres_up(top + kMargin)};
}

void write_arena(XmlOut& x, const TaskDefinition& task, const ArgosExport& e, const ArgosExportOptions& o) {
  x.banner("Arena");
  const ArenaBox box = arena_box(task, e, o);
  x.comment(1, "ARGoS's grids span the arena box, centre +/- size/2: it holds every light, wall, obstacle and "
               "e-puck with a margin (z from " + num(-box.height / 2) + " to " + num(box.height / 2) + " m).");
  x.line(1, "<arena" + attr("size", num(box.side) + ", " + num(box.side) + ", " + num(box.height)) +
                " center=\"0,0,0\">");
  x.line(2, "<floor id=\"floor\" source=\"loop_functions\" pixels_per_meter=\"300\"/>");
  if (task.patches.empty()) {
    x.comment(2, "Floor: uniform gray, no patch.");
  } else {
    x.comment(2, std::string("Floor patches of the task (a later one covers an earlier one); ") +
                     (e.loop_function ? "the loop function paints its own, see its differences above:"
                                      : "NOT painted: without a loop function ARGoS's floor is white everywhere:"));
    for (const FloorPatch& p : task.patches) x.comment(2, "  " + describe_patch(p));
  }

  if (task.lights.empty()) {
    x.comment(2, "The task has no light; ARGoS's light sensor needs one, so this one has intensity 0.");
    x.line(2, "<light id=\"light\"" + attr("position", vec3(kUnlitLight.x, kUnlitLight.y, kUnlitLight.z)) +
                  " orientation=\"0,0,0\" color=\"yellow\" intensity=\"0\" medium=\"leds\"/>");
  }
  for (size_t i = 0; i < task.lights.size(); ++i) {
    const LightSource& l = task.lights[i];
    x.line(2, "<light id=\"light_" + std::to_string(i + 1) + "\"" + attr("position", vec3(l.x, l.y, l.z)) +
                  " orientation=\"0,0,0\" color=\"yellow\"" + attr("intensity", num(l.intensity)) + " medium=\"leds\"/>");
  }

  write_walls(x, task);

  int index = 0;
  for (const Obstacle& ob : task.obstacles) {
    ++index;
    if (e.loop_function && added_by_loop_function(*e.loop_function, ob)) {
      x.comment(2, "obstacle_" + std::to_string(index) + ": " + describe_obstacle(ob) + ", added by the loop function");
      continue;
    }
    write_obstacle(x, index, ob, 2);
  }

  x.comment(2, "E-pucks epuck1..epuck" + std::to_string(task.robot_count) +
                   ": AutoMoDe reads a robot's id from character 5 of its name. Poses: the studio's placement for seed " +
                   std::to_string(o.random_seed) + (e.loop_function ? " (the loop function moves them at start)." : "."));
  for (int i = 0; i < task.robot_count; ++i) {
    const Pose& p = o.initial_poses[i];
    x.line(2, "<e-puck id=\"epuck" + std::to_string(i + 1) + "\">");
    x.line(3, "<body" + attr("position", vec3(p.x, p.y, 0)) + attr("orientation", deg(p.theta) + ",0,0") + "/>");
    x.line(3, "<controller config=\"automode\"/>");
    x.line(2, "</e-puck>");
  }
  x.line(1, "</arena>");
}

void write_engines_media_visualization(XmlOut& x, const ArgosExportOptions& o) {
  x.banner("Physics engines");
  x.line(1, "<physics_engines>");
  x.line(2, "<dynamics2d id=\"dyn2d\"/>");
  x.line(1, "</physics_engines>");
  x.blank();
  x.banner("Media");
  x.line(1, "<media>");
  x.line(2, "<led id=\"leds\" grid_size=\"1,1,1\"/>");
  x.line(2, "<range_and_bearing id=\"rab\"/>");
  x.line(1, "</media>");
  x.blank();
  x.banner("Visualization");
  if (!o.visualization) {
    x.comment(1, "Headless; export with visualization for a qt-opengl view.");
    x.line(1, "<visualization/>");
    return;
  }
  x.line(1, "<visualization>");
  x.line(2, "<qt-opengl>");
  x.line(3, "<camera>");
  x.line(4, "<placement idx=\"0\" position=\"0,0,4.5\" look_at=\"0,0,0\" lens_focal_length=\"30\"/>");
  x.line(3, "</camera>");
  x.line(2, "</qt-opengl>");
  x.line(1, "</visualization>");
}

}  // namespace

std::string xml_attribute_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\n': case '\t': case '\r': out += ' '; break;
      default: out += c;
    }
  }
  return out;
}

std::string xml_comment_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
    out += c;
  }
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

Expected<ArgosExport> export_argos(const TaskDefinition& task, const ArgosExportOptions& o) {
  if (o.random_seed == 0) return Error{"ARGoS seed 0 means \"from the clock\": give a seed of 1..4294967295"};
  // the RAB packet carries the id in one byte (AutoMoDeController::InitializeActuation)
  if (task.robot_count < 1 || task.robot_count > 255)
    return Error{"task " + task.id + ": " + std::to_string(task.robot_count) + " robots; AutoMoDe's ids fit in one byte (1..255)"};
  if (static_cast<int>(o.initial_poses.size()) != task.robot_count)
    return Error{"task " + task.id + ": " + std::to_string(o.initial_poses.size()) + " initial poses for " +
                 std::to_string(task.robot_count) + " robots"};

  ArgosExport e;
  e.loop_function = find_argos_loop_function(task);
  if (e.loop_function) {
    e.notes = loop_function_differences(*e.loop_function, task);
  } else {
    e.notes.push_back("No loop function exists for task " + task.id + ": only the paper's SCA, LCN, CFA, SPC and AAC "
                      "have one (demiurge-project/experiments-loop-functions, loop-functions/chocolate).");
    e.notes.push_back("Without one, ARGoS's default loop functions paint the floor white everywhere (the task's patches "
                      "are listed in the file as comments, not shown), leave the robots at the poses written here and compute no objective.");
  }

  XmlOut x;
  x.line(0, "<?xml version=\"1.0\" ?>");
  x.comment(0, "AutoMoDe Studio " + std::string(kAutomodeVersion) + " export: task " + task.id + " (" + task.name + "), " +
                   std::to_string(task.robot_count) + " e-pucks, " + num(task.duration_s) + " s, seed " +
                   std::to_string(o.random_seed) + ". Run with argos3 -c FILE; relative library paths are relative to the directory argos3 runs in.");
  x.line(0, "<argos-configuration>");
  x.blank();
  x.banner("Framework");
  x.line(1, "<framework>");
  x.line(2, "<system threads=\"0\"/>");
  x.line(2, "<experiment" + attr("length", num(task.duration_s)) +
                attr("ticks_per_second", num(std::round(1.0 / task.tick_s))) +
                attr("random_seed", std::to_string(o.random_seed)) + "/>");
  x.line(1, "</framework>");
  x.blank();
  write_loop_functions(x, task, e, o);
  x.blank();
  write_controller(x, task, o);
  x.blank();
  write_arena(x, task, e, o);
  x.blank();
  write_engines_media_visualization(x, o);
  x.blank();
  x.line(0, "</argos-configuration>");
  e.xml = x.take();
  return e;
}

}  // namespace automode
