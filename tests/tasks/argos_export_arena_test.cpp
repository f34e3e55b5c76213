// The .argos export runs unchanged (issue 13): ARGoS indexes every entity in grids spanning the arena
// box, centre ± size/2 (CSpace, CGrid::PositionToCell stops on a position outside), and
// AutoMoDeController::Init asks for a camera that must be declared. Every built-in task is exported
// and every position the file declares (lights, boxes, e-pucks, the loop function's placement disc
// and shelter, <distribute> ranges) is checked against the box the file itself declares.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/fsm/reference_fsms.h"
#include "mini_xml.h"
#include "tasks/argos_export.h"
#include "tasks/task_catalog.h"

namespace automode {
namespace {

using testing::parse_xml;
using testing::XmlDocument;
using testing::XmlElement;

// the tallest part of an e-puck ARGoS indexes: its omnidirectional camera
// (argos3-epuck CEPuckEntity::OMNIDIRECTIONAL_CAMERA_ELEVATION = 0.122 m); its body radius 0.035 m
constexpr double kEpuckTop = 0.122, kEpuckRadius = 0.035;

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

Vec3 vec3(const std::string& csv, const std::string& where) {
  std::vector<double> v = testing::attribute_numbers(csv);
  EXPECT_EQ(v.size(), 3u) << where << ": \"" << csv << "\"";
  v.resize(3, 0.0);
  return {v[0], v[1], v[2]};
}

// the arena box as ARGoS builds it from <arena size center>
struct Box {
  Vec3 lo, hi;
  // strictly inside: a position on the boundary is where grids round differently
  bool contains(Vec3 p) const {
    return p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y && p.z > lo.z && p.z < hi.z;
  }
};

std::string shown(Vec3 p) {
  return "<" + std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z) + ">";
}

class ArenaChecker {
 public:
  ArenaChecker(const XmlElement& arena, std::string task) : task_(std::move(task)) {
    const Vec3 size = vec3(arena.attr("size"), task_ + " arena size");
    const Vec3 center = vec3(arena.attr("center"), task_ + " arena center");
    box_ = {{center.x - size.x / 2, center.y - size.y / 2, center.z - size.z / 2},
            {center.x + size.x / 2, center.y + size.y / 2, center.z + size.z / 2}};
  }

  void point(Vec3 p, const std::string& what) {
    ++checked_;
    EXPECT_TRUE(box_.contains(p)) << task_ << ": " << what << " at " << shown(p) << " outside the arena box "
                                  << shown(box_.lo) << " .. " << shown(box_.hi);
  }
  // a yawed box resting at `base`: its four footprint corners at its bottom and top
  void box(Vec3 base, double yaw_deg, Vec3 size, const std::string& what) {
    const double c = std::cos(yaw_deg * std::numbers::pi / 180), s = std::sin(yaw_deg * std::numbers::pi / 180);
    for (double u : {-0.5, 0.5})
      for (double v : {-0.5, 0.5})
        for (double h : {0.0, size.z}) {
          const double dx = u * size.x, dy = v * size.y;
          point({base.x + c * dx - s * dy, base.y + s * dx + c * dy, base.z + h}, what);
        }
  }
  // a disc on the floor with something `height` tall anywhere on it
  void disc(double x, double y, double radius, double height, const std::string& what) {
    for (int k = 0; k < 16; ++k) {
      const double a = k * std::numbers::pi / 8;
      point({x + radius * std::cos(a), y + radius * std::sin(a), 0}, what);
      point({x + radius * std::cos(a), y + radius * std::sin(a), height}, what);
    }
  }
  int checked() const { return checked_; }

 private:
  std::string task_;
  Box box_;
  int checked_ = 0;
};

// e-pucks on the rim of the placement disc: the studio's placement keeps them inside it
std::vector<Pose> rim_poses(const TaskDefinition& t) {
  std::vector<Pose> p;
  const double r = t.placement.radius_m - kEpuckRadius;
  for (int i = 0; i < t.robot_count; ++i) {
    const double a = 2 * std::numbers::pi * i / t.robot_count;
    p.push_back({r * std::cos(a), r * std::sin(a), a});
  }
  return p;
}

ArgosExport export_task(const TaskDefinition& t) {
  ArgosExportOptions o;
  o.fsm = kFig2Fsm;
  o.random_seed = 3;
  o.initial_poses = rim_poses(t);
  auto e = export_argos(t, o);
  EXPECT_TRUE(e.ok()) << t.id << ": " << (e.ok() ? "" : e.error().message);
  return e.ok() ? *e : ArgosExport{};
}

void check_positions_inside(const TaskDefinition& t, const XmlDocument& doc) {
  const XmlElement* arena = doc.root->child("arena");
  ASSERT_NE(arena, nullptr) << t.id;
  ArenaChecker check(*arena, t.id);

  for (const XmlElement* light : arena->all("light"))
    check.point(vec3(light->attr("position"), t.id + " " + light->attr("id")), "light " + light->attr("id"));
  for (const XmlElement* box : arena->all("box")) {
    const XmlElement* body = box->child("body");
    ASSERT_NE(body, nullptr) << t.id << " " << box->attr("id");
    const Vec3 orientation = vec3(body->attr("orientation"), t.id + " " + box->attr("id"));
    check.box(vec3(body->attr("position"), t.id + " " + box->attr("id")), orientation.x,
              vec3(box->attr("size"), t.id + " " + box->attr("id")), "box " + box->attr("id"));
  }
  for (const XmlElement* epuck : arena->all("e-puck")) {
    const Vec3 p = vec3(epuck->child("body")->attr("position"), t.id + " " + epuck->attr("id"));
    check.disc(p.x, p.y, kEpuckRadius, p.z + kEpuckTop, "e-puck " + epuck->attr("id"));
  }
  // <distribute><position method="uniform" min max/>: the whole range, top included
  for (const XmlElement* distribute : arena->all("distribute")) {
    const XmlElement* position = distribute->child("position");
    ASSERT_NE(position, nullptr) << t.id;
    if (position->attr("method") != "uniform") continue;
    const Vec3 lo = vec3(position->attr("min"), t.id + " distribute min");
    const Vec3 hi = vec3(position->attr("max"), t.id + " distribute max");
    check.point(lo, "distribute min");
    check.point({hi.x, hi.y, hi.z + kEpuckTop}, "distribute max");
  }
  // the loop function re-places the e-pucks in its disc and may add its own obstacles (SCA's shelter)
  if (const XmlElement* loop = doc.root->child("loop_functions")) {
    const double radius = std::stod(loop->child("params")->attr("dist_radius"));
    check.disc(0, 0, radius + kEpuckRadius, kEpuckTop, "the loop function's placement disc");
  }
  EXPECT_GT(check.checked(), 12 * 8) << t.id << ": at least the walls";
}

std::vector<std::string> every_builtin_task() {
  std::vector<std::string> ids = builtin_task_ids();
  for (const char* id : {"sca", "lcn", "cfa", "spc", "aac", "aggregation", "foraging"})
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id << " is no longer built in";
  return ids;
}

TEST(ArgosExportArena, EveryDeclaredPositionOfEveryBuiltInTaskIsInsideTheArena) {
  for (const std::string& id : every_builtin_task()) {
    const TaskDefinition t = *find_task(id);
    check_positions_inside(t, parse_xml(export_task(t).xml));
  }
}

TEST(ArgosExportArena, ObstaclesTheLoopFunctionAddsFitToo) {
  // SCA's loop function adds its shelter 0.2 m high whatever the file says (argos_loop_functions.h)
  for (const char* id : {"sca", "sca-walls-0.2"}) {
    const TaskDefinition t = *find_task(id);
    const ArgosExport e = export_task(t);
    ASSERT_NE(e.loop_function, nullptr);
    ArenaChecker check(*parse_xml(e.xml).root->child("arena"), t.id);
    for (const Obstacle& ob : loop_function_obstacles(*e.loop_function))
      check.box({ob.footprint.center.x, ob.footprint.center.y, 0}, ob.footprint.yaw * 180 / std::numbers::pi,
                {ob.footprint.size.x, ob.footprint.size.y, ob.height}, "the loop function's " + describe_obstacle(ob));
    EXPECT_EQ(check.checked(), 3 * 8);
  }
}

TEST(ArgosExportArena, TheBoxGrowsWithTheTask) {
  // a task file with a high light far out and a tall obstacle: the box follows them
  TaskDefinition t = *find_task("aggregation");
  t.lights.push_back({6.5, -0.2, 2.4, 1.0});
  t.obstacles.push_back(Obstacle{OrientedBox{{0.3, 0.2}, {0.4, 0.1}, 0.5}, 3.1});
  check_positions_inside(t, parse_xml(export_task(t).xml));
}

TEST(ArgosExportArena, TheControllerDeclaresEverySensorAutoModeAsksFor) {
  for (const std::string& id : every_builtin_task()) {
    const XmlDocument doc = parse_xml(export_task(*find_task(id)).xml);
    const XmlElement* controller = doc.root->child("controllers")->child("automode_controller");
    ASSERT_NE(controller, nullptr) << id;
    // AutoMoDeController::Init: one try block for the four sensors, so a missing camera logs
    // "Error while initializing a Sensor!" once per robot
    const XmlElement* camera = controller->child("sensors")->child("epuck_omnidirectional_camera");
    ASSERT_NE(camera, nullptr) << id;
    EXPECT_EQ(camera->attr("implementation"), "rot_z_only") << id;
    // every medium a sensor or actuator names is declared under <media>
    std::vector<std::string> media;
    for (const auto& m : doc.root->child("media")->children) media.push_back(m->attr("id"));
    for (const char* group : {"sensors", "actuators"}) {
      for (const auto& device : controller->child(group)->children) {
        if (!device->attributes.count("medium")) continue;
        EXPECT_NE(std::find(media.begin(), media.end(), device->attr("medium")), media.end())
            << id << ": " << device->name << " names the medium \"" << device->attr("medium") << "\"";
      }
    }
    EXPECT_EQ(camera->attr("medium"), "leds") << id;
  }
}

}  // namespace
}  // namespace automode
