// The .argos export (tasks.md §1–§4, README quirk C24): the file parses back to the task's arena,
// lights, obstacles, swarm, RAB medium and FSM, and names the demiurge loop function of the paper's tasks.
#include "tasks/argos_export.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/fsm/reference_fsms.h"
#include "mini_xml.h"
#include "tasks/task_catalog.h"

namespace automode {
namespace {

using testing::parse_xml;
using testing::XmlDocument;
using testing::XmlElement;

TaskDefinition task(const std::string& id) {
  auto t = find_task(id);
  EXPECT_TRUE(t.ok()) << id;
  return *t;
}

std::vector<Pose> poses(int n) {
  std::vector<Pose> p;
  for (int i = 0; i < n; ++i) p.push_back({0.1 * (i % 5) - 0.2, 0.1 * (i / 5) - 0.2, 0.3 * i});
  return p;
}

ArgosExport exported(const TaskDefinition& t, uint32_t seed = 7) {
  ArgosExportOptions o;
  o.fsm = kFig2Fsm;
  o.random_seed = seed;
  o.initial_poses = poses(t.robot_count);
  auto e = export_argos(t, o);
  EXPECT_TRUE(e.ok()) << (e.ok() ? "" : e.error().message);
  return *e;
}

using testing::attribute_numbers;

bool any_contains(const std::vector<std::string>& texts, const std::string& needle) {
  for (const auto& t : texts)
    if (t.find(needle) != std::string::npos) return true;
  return false;
}

TEST(ArgosExport, ScaFileHasTheDemiurgeStructure) {
  const XmlDocument doc = parse_xml(exported(task("sca")).xml);
  const XmlElement& root = *doc.root;
  EXPECT_EQ(root.name, "argos-configuration");
  std::vector<std::string> sections;
  for (const auto& c : root.children) sections.push_back(c->name);
  EXPECT_EQ(sections, (std::vector<std::string>{"framework", "loop_functions", "controllers", "arena", "physics_engines",
                                                "media", "visualization"}));
  const XmlElement* experiment = root.child("framework")->child("experiment");
  EXPECT_EQ(experiment->attr("length"), "120");
  EXPECT_EQ(experiment->attr("ticks_per_second"), "10");
  EXPECT_EQ(experiment->attr("random_seed"), "7");
  EXPECT_NE(root.child("physics_engines")->child("dynamics2d"), nullptr);
  EXPECT_NE(root.child("media")->child("led"), nullptr);
  EXPECT_EQ(root.child("media")->child("range_and_bearing")->attr("id"), "rab");
}

TEST(ArgosExport, TwelveWallsWithTheirInnerFacesOnTheApothem) {
  const TaskDefinition t = task("sca");
  const XmlDocument doc = parse_xml(exported(t).xml);
  const double a = 0.66 / (2 * std::tan(std::numbers::pi / 12));  // 1.2316 m (tasks.md §1)
  int walls = 0;
  for (const XmlElement* box : doc.root->child("arena")->all("box")) {
    if (box->attr("id").rfind("wall_", 0) != 0) continue;
    const int k = std::stoi(box->attr("id").substr(5)) - 1;
    ++walls;
    const auto size = attribute_numbers(box->attr("size"));
    EXPECT_DOUBLE_EQ(size[0], 0.01);
    EXPECT_NEAR(size[1], 0.6654, 1e-4);  // the outer side, so the corners close
    EXPECT_DOUBLE_EQ(size[2], 0.08);
    EXPECT_EQ(box->attr("movable"), "false");
    const auto p = attribute_numbers(box->child("body")->attr("position"));
    const auto yaw = attribute_numbers(box->child("body")->attr("orientation"));
    EXPECT_NEAR(std::hypot(p[0], p[1]) - 0.005, a, 1e-9) << box->attr("id");
    const double r = a + 0.005, angle = k * std::numbers::pi / 6;  // outward normal u(30°·k)
    EXPECT_NEAR(p[0], r * std::cos(angle), 1e-9);
    EXPECT_NEAR(p[1], r * std::sin(angle), 1e-9);
    EXPECT_DOUBLE_EQ(yaw[0], 30.0 * k);  // the box's thin x side along the outward normal
  }
  EXPECT_EQ(walls, 12);
}

TEST(ArgosExport, SwarmControllerAndFsm) {
  const TaskDefinition t = task("sca");
  const XmlDocument doc = parse_xml(exported(t).xml);
  const auto epucks = doc.root->child("arena")->all("e-puck");
  ASSERT_EQ(epucks.size(), 20u);
  const auto expected = poses(20);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(epucks[i]->attr("id"), "epuck" + std::to_string(i + 1));  // C24: AutoMoDe parses the id from character 5
    EXPECT_EQ(epucks[i]->child("controller")->attr("config"), "automode");
    const auto p = attribute_numbers(epucks[i]->child("body")->attr("position"));
    EXPECT_DOUBLE_EQ(p[0], expected[i].x);
    EXPECT_DOUBLE_EQ(p[1], expected[i].y);
    EXPECT_NEAR(attribute_numbers(epucks[i]->child("body")->attr("orientation"))[0], expected[i].theta * 180 / std::numbers::pi, 1e-8);
  }
  const XmlElement* controller = doc.root->child("controllers")->child("automode_controller");
  ASSERT_NE(controller, nullptr);
  EXPECT_EQ(controller->attr("id"), "automode");
  EXPECT_EQ(controller->child("params")->attr("fsm-config"), kFig2Fsm);
  // the sensors and actuators AutoMoDeController::Init asks for
  for (const char* s : {"epuck_proximity", "epuck_light", "epuck_ground", "epuck_range_and_bearing"})
    EXPECT_NE(controller->child("sensors")->child(s), nullptr) << s;
  for (const char* a : {"epuck_wheels", "epuck_range_and_bearing"})
    EXPECT_NE(controller->child("actuators")->child(a), nullptr) << a;
  const XmlElement* rab_sensor = controller->child("sensors")->child("epuck_range_and_bearing");
  EXPECT_DOUBLE_EQ(std::stod(rab_sensor->attr("loss_probability")), t.rab.loss_probability);
  EXPECT_EQ(rab_sensor->attr("medium"), "rab");
  EXPECT_DOUBLE_EQ(std::stod(controller->child("actuators")->child("epuck_range_and_bearing")->attr("range")), t.rab.range_m);
  EXPECT_EQ(controller->child("sensors")->child("epuck_ground")->attr("implementation"), "rot_z_only");
}

TEST(ArgosExport, ScaLightLoopFunctionAndShelter) {
  const ArgosExport e = exported(task("sca"));
  const XmlDocument doc = parse_xml(e.xml);
  const auto lights = doc.root->child("arena")->all("light");
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(attribute_numbers(lights[0]->attr("position")), (std::vector<double>{0, 1.25, 0.75}));  // tasks.md §4.1
  EXPECT_EQ(std::stod(lights[0]->attr("intensity")), 2.0);
  const XmlElement* loop = doc.root->child("loop_functions");
  EXPECT_EQ(loop->attr("label"), "chocolate_sca_loop_functions");
  EXPECT_NE(loop->attr("library").find("libchocolate_sca_loopfunc.so"), std::string::npos);
  EXPECT_EQ(loop->child("params")->attr("dist_radius"), "1.2");
  EXPECT_EQ(loop->child("params")->attr("number_robots"), "20");
  // the loop function adds the three shelter boxes itself: none in the file, and their 0.2 m height is a difference
  for (const XmlElement* box : doc.root->child("arena")->all("box")) EXPECT_EQ(box->attr("id").rfind("wall_", 0), 0u);
  EXPECT_TRUE(any_contains(e.notes, "0.2 m high, the task's 0.05 m"));
  EXPECT_TRUE(any_contains(doc.comments, "0.2 m high, the task's 0.05 m"));  // the notes are in the file too
  EXPECT_TRUE(any_contains(e.notes, "chocolate_sca_visu.xml"));
  // the floor of the loop function is the task's: no floor difference
  EXPECT_FALSE(any_contains(e.notes, "floor:"));
}

TEST(ArgosExport, DifferencesAreComparedNotRecited) {
  // the variant with 0.2 m walls is what the loop function builds
  EXPECT_FALSE(any_contains(exported(task("sca-walls-0.2")).notes, "m high, the task's"));
  // LCN: the loop function swaps the radii and clips to the disc; the reference variant does the same
  const auto lcn = exported(task("lcn")).notes;
  EXPECT_TRUE(any_contains(lcn, "0.35 m and covers 0.25 m"));
  EXPECT_TRUE(any_contains(lcn, "clips the covered area"));
  const auto reference = exported(task("lcn-reference")).notes;
  EXPECT_FALSE(any_contains(reference, "0.35 m and covers 0.25 m"));
  EXPECT_FALSE(any_contains(reference, "clips the covered area"));
  EXPECT_TRUE(any_contains(reference, "Monte Carlo"));
  // a task file whose floor differs from the loop function's
  TaskDefinition cfa = task("cfa");
  cfa.patches.pop_back();
  EXPECT_TRUE(any_contains(exported(cfa).notes, "the loop function paints a black circle r 0.3 @ (-0.5, 0)"));
}

TEST(ArgosExport, EveryPaperTaskNamesItsLoopFunction) {
  for (const auto& [id, label] : std::vector<std::pair<std::string, std::string>>{
           {"sca", "chocolate_sca_loop_functions"}, {"lcn", "chocolate_lcn_loop_functions"},
           {"cfa", "chocolate_cfa_loop_functions"}, {"spc", "chocolate_spc_loop_functions"},
           {"aac", "chocolate_aac_loop_functions"}}) {
    const ArgosExport e = exported(task(id));
    ASSERT_NE(e.loop_function, nullptr) << id;
    EXPECT_EQ(e.loop_function->label, label);
    EXPECT_EQ(parse_xml(e.xml).root->child("loop_functions")->attr("label"), label);
    EXPECT_TRUE(any_contains(e.notes, "placement: CoreLoopFunctions"));
    EXPECT_TRUE(any_contains(e.notes, "up to 1000 tries per robot"));  // CoreLoopFunctions::MoveRobots
  }
  EXPECT_TRUE(any_contains(exported(task("aac")).notes, "(0, -1.5, 0.4), I = 3"));
  EXPECT_TRUE(any_contains(exported(task("cfa")).notes, "assigns instead of accumulating"));
  EXPECT_TRUE(any_contains(exported(task("spc")).notes, "1000 random points"));
}

TEST(ArgosExport, OtherTasksHaveNoLoopFunctionAndSaySo) {
  for (const char* id : {"aggregation", "foraging", "smoke"}) {
    const TaskDefinition t = task(id);
    const ArgosExport e = exported(t);
    EXPECT_EQ(e.loop_function, nullptr) << id;
    const XmlDocument doc = parse_xml(e.xml);
    EXPECT_EQ(doc.root->child("loop_functions"), nullptr) << id;
    EXPECT_TRUE(any_contains(doc.comments, "No loop function exists for task " + t.id)) << id;
    EXPECT_TRUE(any_contains(e.notes, "No loop function exists"));
    EXPECT_EQ(doc.root->child("arena")->all("e-puck").size(), static_cast<size_t>(t.robot_count));
    EXPECT_TRUE(any_contains(doc.comments, "white everywhere"));
  }
  // no light in the task: an intensity-0 light for ARGoS's light sensor
  const XmlDocument aggregation = parse_xml(exported(task("aggregation")).xml);  // the elements live in it
  const auto lights = aggregation.root->child("arena")->all("light");
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(std::stod(lights[0]->attr("intensity")), 0.0);
  EXPECT_EQ(parse_xml(exported(task("smoke")).xml).root->child("arena")->all("e-puck").size(), 5u);
}

TEST(ArgosExport, ObstaclesBecomeBoxesWhenNoLoopFunctionAddsThem) {
  TaskDefinition t = task("aggregation");
  t.obstacles.push_back(Obstacle{OrientedBox{{0.2, -0.3}, {0.4, 0.05}, std::numbers::pi / 4}, 0.1});
  const XmlDocument doc = parse_xml(exported(t).xml);
  const XmlElement* box = nullptr;
  for (const XmlElement* b : doc.root->child("arena")->all("box"))
    if (b->attr("id") == "obstacle_1") box = b;
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(attribute_numbers(box->attr("size")), (std::vector<double>{0.4, 0.05, 0.1}));
  EXPECT_EQ(attribute_numbers(box->child("body")->attr("position")), (std::vector<double>{0.2, -0.3, 0}));
  EXPECT_DOUBLE_EQ(attribute_numbers(box->child("body")->attr("orientation"))[0], 45);
}

TEST(ArgosExport, BadOptionsAreErrors) {
  ArgosExportOptions o;
  o.fsm = kFig2Fsm;
  o.initial_poses = poses(20);
  o.random_seed = 0;
  EXPECT_FALSE(export_argos(task("sca"), o).ok());
  o.random_seed = 3;
  o.initial_poses.pop_back();
  auto e = export_argos(task("sca"), o);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("19 initial poses for 20 robots"), std::string::npos);
}

TEST(ArgosExport, EscapingForAttributesAndComments) {
  EXPECT_EQ(xml_attribute_escape("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
  for (const std::string s : {"--fsm", "a---b", "end-", "--"}) {
    const std::string c = xml_comment_text(s);
    EXPECT_EQ(c.find("--"), std::string::npos) << c;
    EXPECT_NE(c.back(), '-') << c;
  }
  // an FSM with characters XML must escape still parses back to the same attribute
  TaskDefinition t = task("lcn");
  ArgosExportOptions o;
  o.fsm = "--nstates 1 --s0 1 <&\">";
  o.initial_poses = poses(20);
  auto e = export_argos(t, o);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(parse_xml(e->xml).root->child("controllers")->child("automode_controller")->child("params")->attr("fsm-config"),
            o.fsm);
}

}  // namespace
}  // namespace automode
