#include "tasks/task_catalog.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tasks/embedded_task_files.h"
#include "tasks/objectives/area_perimeter_coverage.h"
#include "tasks/objectives/count_in_region.h"
#include "tasks/objectives/foraging_deliveries.h"
#include "tasks/objectives/largest_component_coverage.h"
#include "tasks/objectives/max_region_fraction.h"
#include "tasks/objectives/mean_distance_to_allowed_robot.h"
#include "tasks/task_file.h"
#include "tasks/task_validator.h"

namespace automode {
namespace {

namespace fs = std::filesystem;

TaskDefinition task(const std::string& id) {
  Expected<TaskDefinition> t = find_task(id);
  EXPECT_TRUE(t.ok()) << id << ": " << t.error().message;
  return t.ok() ? *t : TaskDefinition{};
}

std::vector<fs::path> task_files_on_disk() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(AUTOMODE_SOURCE_DIR) / "resources" / "tasks"))
    if (e.path().extension() == ".json") out.push_back(e.path());
  return out;
}

TEST(TaskCatalog, EveryTaskFileLoadsAndPassesItsConformance) {
  const auto files = task_files_on_disk();
  EXPECT_GE(files.size(), 12u);
  for (const fs::path& f : files) {
    Expected<TaskDefinition> t = load_task_file(f.string());
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(f.stem().string(), [&] {
      std::string id = t->id;
      for (char& c : id) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return id;
    }()) << "file name = lower-case id";
    if (t->conformance != "paper-4.1.1") continue;
    for (const TaskIssue& i : check_paper_constraints(*t)) {
      EXPECT_FALSE(i.error) << f << ": " << i.field << ": " << i.message;
    }
  }
  EXPECT_EQ(embedded_task_files().size(), files.size());
  for (const EmbeddedFile& e : embedded_task_files()) {
    Expected<TaskDefinition> t = parse_task_json(e.text, std::string(e.name));
    EXPECT_TRUE(t.ok()) << t.error().message;
  }
}

TEST(TaskCatalog, BuiltinIdsInOrder) {
  const std::vector<std::string> ids = builtin_task_ids();
  ASSERT_FALSE(ids.empty());
  EXPECT_EQ(ids[0], "sca");
  const std::vector<std::string> fixed = {"sca", "lcn", "cfa", "spc", "aac", "aggregation", "foraging", "smoke"};
  ASSERT_GE(ids.size(), 12u);
  EXPECT_EQ(std::vector<std::string>(ids.begin(), ids.begin() + 8), fixed);
  EXPECT_EQ(std::vector<std::string>(ids.begin() + 8, ids.end()),
            (std::vector<std::string>{"aggregation-250s", "foraging-250s", "lcn-reference", "sca-walls-0.2"}));
}

TEST(TaskCatalog, IdsAreCaseInsensitive) {
  for (const char* name : {"sca", "SCA", "Sca"}) {
    Expected<TaskDefinition> t = find_task(name);
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_EQ(t->id, "SCA");
  }
}

TEST(TaskCatalog, UnknownNameListsTheKnownIds) {
  Expected<TaskDefinition> t = find_task("shelter");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.error().message.rfind("unknown task \"shelter\": neither a built-in id (sca", 0), 0u) << t.error().message;
}

TEST(TaskCatalog, FallsBackToAFile) {
  const fs::path p = fs::temp_directory_path() / "automode_catalog_test_task.json";
  {
    std::ifstream in(AUTOMODE_SOURCE_DIR "/resources/tasks/sca.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("\"id\": \"SCA\""), 11, "\"id\": \"MyShelter\"");
    std::ofstream(p) << text;
  }
  Expected<TaskDefinition> t = find_task(p.string());
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->id, "MyShelter");
  fs::remove(p);
}

TEST(TaskCatalog, PaperTasksAsTasksMdGivesThem) {
  const TaskDefinition lcn = task("lcn");
  EXPECT_TRUE(lcn.patches.empty() && lcn.lights.empty() && lcn.obstacles.empty());
  const auto* l = dynamic_cast<const LargestComponentCoverage*>(lcn.objective.definition.get());
  ASSERT_NE(l, nullptr);
  EXPECT_DOUBLE_EQ(l->params().connect_radius, 0.25);
  EXPECT_DOUBLE_EQ(l->params().cover_radius, 0.35);
  EXPECT_EQ(l->params().clip_disc_radius, 0);
  EXPECT_EQ(lcn.objective.direction, Direction::Max);

  const TaskDefinition cfa = task("cfa");
  ASSERT_EQ(cfa.patches.size(), 3u);
  EXPECT_EQ(std::get<Circle>(cfa.patches[2].shape).center, (Vec2{-0.5, 0}));
  const auto* c = dynamic_cast<const MeanDistanceToAllowedRobot*>(cfa.objective.definition.get());
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->points().size(), 48736u);
  EXPECT_NEAR(c->evaluate(std::vector<Pose>{{0, 0, 0}}).value, 0.8305, 0.00005);
  EXPECT_EQ(cfa.objective.direction, Direction::Min);

  const TaskDefinition spc = task("spc");
  EXPECT_EQ(spc.patches[0].color, PatchColor::White);
  const auto* s = dynamic_cast<const AreaPerimeterCoverage*>(spc.objective.definition.get());
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->square_points().size(), 3600u);
  EXPECT_EQ(spc.objective.direction, Direction::Min);

  const TaskDefinition aac = task("aac");
  EXPECT_EQ(std::get<Circle>(aac.patches[0].shape).center, (Vec2{0, 0.6}));
  EXPECT_EQ(aac.patches[0].color, PatchColor::Black);
  EXPECT_EQ(aac.patches[1].color, PatchColor::White);
  EXPECT_DOUBLE_EQ(aac.lights[0].y, 1.25);
  const auto* a = dynamic_cast<const CountInRegion*>(aac.objective.definition.get());
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(std::get<Circle>(a->params().region).center, (Vec2{0, 0.6}));
  for (const TaskDefinition* t : {&lcn, &cfa, &spc, &aac}) {
    EXPECT_EQ(t->ticks(), 1200);
    EXPECT_EQ(t->robot_count, 20);
    EXPECT_EQ(t->conformance, "paper-4.1.1");
  }
}

TEST(TaskCatalog, VanillaSmokeAndVariants) {
  const TaskDefinition agg = task("aggregation");
  EXPECT_EQ(agg.ticks(), 2400);
  EXPECT_EQ(agg.conformance, "legacy");
  EXPECT_NE(dynamic_cast<const MaxRegionFraction*>(agg.objective.definition.get()), nullptr);
  EXPECT_EQ(task("aggregation-250s").ticks(), 2500);

  const TaskDefinition forage = task("foraging");
  EXPECT_EQ(forage.ticks(), 2400);
  EXPECT_DOUBLE_EQ(forage.lights[0].y, -1.25);
  EXPECT_DOUBLE_EQ(forage.lights[0].intensity, 5);
  const auto* f = dynamic_cast<const ForagingDeliveries*>(forage.objective.definition.get());
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->params().sources.size(), 2u);
  EXPECT_EQ(task("foraging-250s").ticks(), 2500);

  const TaskDefinition smoke = task("smoke");
  EXPECT_EQ(smoke.robot_count, 5);
  EXPECT_EQ(smoke.ticks(), 600);
  EXPECT_EQ(dynamic_cast<const CountInRegion*>(smoke.objective.definition.get())->params().aggregate,
            CountAggregate::FinalFraction);

  const TaskDefinition walls = task("sca-walls-0.2");
  for (const Obstacle& o : walls.obstacles) EXPECT_DOUBLE_EQ(o.height, 0.2);
  EXPECT_EQ(walls.conformance, "legacy");

  const TaskDefinition ref = task("lcn-reference");
  const auto* l = dynamic_cast<const LargestComponentCoverage*>(ref.objective.definition.get());
  ASSERT_NE(l, nullptr);
  EXPECT_DOUBLE_EQ(l->params().connect_radius, 0.35);
  EXPECT_DOUBLE_EQ(l->params().cover_radius, 0.25);
  EXPECT_DOUBLE_EQ(l->params().clip_disc_radius, 1.2);
  EXPECT_EQ(l->params().tie_break, ComponentTieBreak::First);
}

TEST(TaskCatalog, DescribeSummarisesTheTask) {
  const std::string d = describe_task(task("sca"));
  EXPECT_NE(d.find("SCA - Shelter with constrained access"), std::string::npos);
  EXPECT_NE(d.find("1200 ticks"), std::string::npos);
  EXPECT_NE(d.find("white rectangle 0.6 x 0.15 @ (0, 0)"), std::string::npos);
  EXPECT_NE(d.find("light:       (0, 1.25, 0.75) intensity 2"), std::string::npos);
  EXPECT_NE(d.find("box 0.65 x 0.05 x 0.05 @ (0, -0.1)"), std::string::npos);
  EXPECT_NE(d.find("count_in_region, maximise: sum over ticks of robots in rectangle 0.6 x 0.15"), std::string::npos);
  EXPECT_NE(d.find("warning"), std::string::npos);
}

}  // namespace
}  // namespace automode
