// Loading a study: its tasks (check 4), human design files, reuse, the snapshot it freezes.
#include "experiments/study/study_loader.h"

#include <gtest/gtest.h>

#include "study_test_support.h"
#include "tasks/task_catalog.h"

namespace automode {
namespace {

using namespace automode::testing;

std::vector<std::string> errors_of(const StudyLoad& load) {
  std::vector<std::string> out;
  for (const StudyIssue& i : load.issues)
    if (i.error) out.push_back(format_issue(load.source, i));
  return out;
}

TEST(StudyLoader, LoadsTasksDesignsAndFreezesThemInTheSnapshot) {
  const std::string dir = fresh_dir("loader_ok");
  const StudyLoad load = load_study(write_study(dir, tiny_study()));
  ASSERT_TRUE(load.ok()) << load.first_error();
  const LoadedStudy& s = *load.study;
  ASSERT_EQ(s.tasks.size(), 1u);
  EXPECT_EQ(s.tasks[0].definition.id, "smoke");
  EXPECT_EQ(s.snapshot.task_texts.at("smoke"), *find_task_text("smoke"));
  ASSERT_EQ(s.snapshot.fixed_designs.size(), 1u);
  EXPECT_EQ(s.snapshot.fixed_designs[0].method, "C-Human");
  EXPECT_EQ(s.snapshot.fixed_designs[0].design_hash, design_hash(s.snapshot.fixed_designs[0].design));
  EXPECT_TRUE(s.snapshot.pseudo_reality_profile.empty());  // no pseudo-reality environment
  // no experts, budgets that differ, a legacy task: said, not refused
  std::vector<std::string> warnings;
  for (const StudyIssue& w : s.warnings) warnings.push_back(w.place + ": " + w.message);
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0], "experts: no experts listed: the human designers are not experts, so the role checks (checks 1–3) do not apply");
  EXPECT_EQ(warnings[1].rfind("methods: the automatic methods' budgets differ (Vanilla 12, Chocolate 900 runs per task)", 0), 0u);
  EXPECT_EQ(warnings[2].rfind("tasks[0]: smoke has conformance \"legacy\": the paper's task constraints are not enforced", 0), 0u) << warnings[2];
}

TEST(StudyLoader, AMissingDesignFileIsNamed) {
  const std::string dir = fresh_dir("loader_missing");
  const StudyLoad load = load_study(write_study(dir, tiny_study(), false));
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(errors_of(load), (std::vector<std::string>{dir + "/tiny.json: methods[2].designs.smoke: " + dir +
                                                       "/designs/c-human-smoke.fsm: missing design file"}));
}

TEST(StudyLoader, ATaskThatDoesNotValidateIsRefused) {
  const std::string dir = fresh_dir("loader_task");
  // the smoke task claimed as a paper task: 5 robots break §4.1.1
  nlohmann::json task = nlohmann::json::parse(*find_task_text("smoke"));
  task["conformance"] = "paper-4.1.1";
  task["id"] = "bad";
  spit(dir + "/bad.json", task.dump());
  nlohmann::json j = tiny_study();
  j["tasks"] = {"bad.json"};
  j["methods"][2]["designs"] = {{"bad", "designs/c-human-smoke.fsm"}};
  const StudyLoad load = load_study(write_study(dir, j));
  ASSERT_FALSE(load.ok());
  const auto e = errors_of(load);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind(dir + "/tiny.json: tasks[0]: task bad does not validate (check 4): " + dir + "/bad.json: ", 0), 0u) << e[0];
  EXPECT_NE(e[0].find("robots.count: expected 20 robots"), std::string::npos) << e[0];
}

TEST(StudyLoader, AnUnknownTaskIsNamed) {
  const std::string dir = fresh_dir("loader_unknown");
  nlohmann::json j = tiny_study();
  j["tasks"] = {"nosuchtask"};
  j["methods"][2]["designs"] = {{"nosuchtask", "designs/c-human-smoke.fsm"}};
  const StudyLoad load = load_study(write_study(dir, j));
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.first_error().rfind(dir + "/tiny.json: tasks[0]: ", 0), 0u) << load.first_error();
}

TEST(StudyLoader, ReuseNeedsTheOtherStudysDesigns) {
  const std::string dir = fresh_dir("loader_reuse");
  nlohmann::json j = tiny_study();
  j["reuse"] = nlohmann::json::array({{{"from", "runs/a"}, {"methods", {"Vanilla"}}}});
  const StudyLoad load = load_study(write_study(dir, j));
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.first_error(), dir + "/tiny.json: reuse[0].from: " + dir +
                                    "/runs/a/designs.csv: missing: the study in runs/a has not finished its design phase (run it first, "
                                    "or fix \"from\")");
}

TEST(StudyLoader, UHumanControllersAreLoadedAndCheckedWithTheirPlace) {
  const std::string dir = fresh_dir("loader_uhuman");
  nlohmann::json j = tiny_study();
  j["methods"].push_back({{"name", "U-Human"}, {"kind", "u-human"}, {"designer", "x"}, {"controllers", {{"smoke", "libsmoke.so"}}}});
  const std::string path = write_study(dir, j);
  const StudyLoad missing = load_study(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.first_error().rfind(dir + "/tiny.json: methods[3].controllers.smoke: controller " + dir + "/libsmoke.so: no such file", 0), 0u)
      << missing.first_error();

  std::filesystem::copy_file(std::string(AUTOMODE_LIB_DIR) + "/libcontroller_no_entry.so", dir + "/libsmoke.so");
  const StudyLoad no_entry = load_study(path);
  ASSERT_FALSE(no_entry.ok());
  EXPECT_NE(no_entry.first_error().find("no symbol automode_controller_entry"), std::string::npos) << no_entry.first_error();

  std::filesystem::copy_file(std::string(AUTOMODE_LIB_DIR) + "/libcontroller_still.so", dir + "/libsmoke.so",
                             std::filesystem::copy_options::overwrite_existing);
  const StudyLoad good = load_study(path);
  ASSERT_TRUE(good.ok()) << good.first_error();
  const auto& fixed = good.study->snapshot.fixed_designs;
  auto row = std::find_if(fixed.begin(), fixed.end(), [](const DesignRow& r) { return r.method == "U-Human"; });
  ASSERT_NE(row, fixed.end());
  EXPECT_EQ(row->kind, "u-human");
  EXPECT_EQ(row->design, "controller:" + dir + "/libsmoke.so");

  // a rebuilt library is another design: its hash covers the bytes
  std::filesystem::copy_file(std::string(AUTOMODE_LIB_DIR) + "/libcontroller_every_input.so", dir + "/libsmoke.so",
                             std::filesystem::copy_options::overwrite_existing);
  const StudyLoad rebuilt = load_study(path);
  ASSERT_TRUE(rebuilt.ok()) << rebuilt.first_error();
  const auto& again = rebuilt.study->snapshot.fixed_designs;
  auto row2 = std::find_if(again.begin(), again.end(), [](const DesignRow& r) { return r.method == "U-Human"; });
  EXPECT_NE(row2->design_hash, row->design_hash);
}

}  // namespace
}  // namespace automode
