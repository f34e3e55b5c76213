// Parsing study files: the fields, defaults, paths, and every error's place.
#include "experiments/study/study.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "study_fixtures.h"

namespace automode {
namespace {

using testing::table2_study;
using json = nlohmann::json;

std::string error_of(const json& j, const std::string& source = "study-b.json") {
  auto s = parse_study(j.dump(), source);
  return s ? std::string("(parsed)") : s.error().message;
}

TEST(Study, ParsesTable2WithDefaultsAndResolvedPaths) {
  auto s = parse_study(table2_study().dump(), "resources/studies/study-b.json");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->name, "study-b-test");
  EXPECT_EQ(s->seed, 2015u);
  ASSERT_EQ(s->tasks.size(), 5u);
  EXPECT_EQ(s->tasks[0].key, "sca");
  EXPECT_FALSE(s->tasks[0].is_file());
  EXPECT_EQ(s->roles.at("lcn").u_human, "E1");
  ASSERT_EQ(s->methods.size(), 3u);
  EXPECT_TRUE(s->methods[0].automatic());
  EXPECT_EQ(s->methods[0].budget.at("aac"), 5000);
  EXPECT_EQ(s->methods[2].designs.at("spc"), "resources/studies/designs/spc.fsm");
  EXPECT_TRUE(s->methods[2].by_experts(s->experts));
  EXPECT_EQ(s->assessment.runs, 10);
  EXPECT_EQ(s->assessment.order, "rounds");
  EXPECT_EQ(s->human_seconds, 14400);
}

TEST(Study, DefaultsWhenOmitted) {
  json j = table2_study();
  j.erase("assessment");
  j["methods"][0].erase("budget");
  auto s = parse_study(j.dump(), "s.json");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->methods[0].budget.at("sca"), 200000);
  EXPECT_EQ(s->assessment.runs, 10);
  EXPECT_EQ(s->assessment.environments, (std::vector<std::string>{"simulation", "pseudo-reality"}));
  j["budgets"] = {{"automatic_runs", 3000}, {"human_seconds", 1800}};
  s = parse_study(j.dump(), "s.json");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->methods[0].budget.at("sca"), 3000);
  EXPECT_EQ(s->methods[1].budget.at("sca"), 5000);
  EXPECT_EQ(s->human_seconds, 1800);
}

TEST(Study, TaskFilesAreKeyedByTheirStemAndResolvedAgainstTheStudy) {
  json j = table2_study();
  j["tasks"] = {"SCA", "../tasks/my-task.json"};
  j.erase("roles");
  j.erase("experts");
  j["methods"][2]["designs"] = {{"sca", "a.fsm"}, {"my-task", "/abs/b.fsm"}};
  auto s = parse_study(j.dump(), "dir/study.json");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->tasks[0].key, "sca");
  EXPECT_EQ(s->tasks[1].key, "my-task");
  EXPECT_EQ(s->tasks[1].path, "tasks/my-task.json");
  EXPECT_EQ(s->methods[2].designs.at("sca"), "dir/a.fsm");
  EXPECT_EQ(s->methods[2].designs.at("my-task"), "/abs/b.fsm");
}

TEST(Study, PerTaskBudgetsAndSettings) {
  json j = table2_study();
  j["methods"][0]["budget"] = {{"sca", 4000}, {"lcn", 4000}, {"cfa", 4000}, {"spc", 4000}, {"aac", 4500}};
  j["methods"][0]["settings"] = {{"elitist", true}, {"min_survival", 3}};
  auto s = parse_study(j.dump(), "s.json");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_TRUE(s->methods[0].budget_per_task);
  EXPECT_EQ(s->methods[0].budget.at("aac"), 4500);
  EXPECT_TRUE(s->methods[0].settings.elitist);
  EXPECT_EQ(s->methods[0].settings.min_survival, 3);
}

TEST(Study, ReuseMarksTheMethods) {
  json j = table2_study();
  j["methods"][2].erase("designs");
  j["reuse"] = json::array({{{"from", "../../runs/study-a"}, {"methods", {"Vanilla", "C-Human"}}}});
  auto s = parse_study(j.dump(), "resources/studies/study-b.json");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->reuse[0].path, "runs/study-a");
  EXPECT_FALSE(s->methods[0].reused);
  EXPECT_TRUE(s->methods[1].reused);
  EXPECT_TRUE(s->methods[2].reused);
}

TEST(Study, ErrorsNameTheFileAndTheJsonPath) {
  json j = table2_study();
  j["methods"][2]["kind"] = "x-human";
  EXPECT_EQ(error_of(j), "study-b.json: methods[2].kind: expected one of vanilla, chocolate, evostick, c-human, u-human, got \"x-human\"");

  j = table2_study();
  j["format"] = "automode-studio-study/2";
  EXPECT_EQ(error_of(j), "study-b.json: format: expected \"automode-studio-study/1\", got \"automode-studio-study/2\"");

  j = table2_study();
  j.erase("seed");
  EXPECT_NE(error_of(j).find("study-b.json: seed: missing"), std::string::npos) << error_of(j);

  j = table2_study();
  j["seed"] = -3;
  EXPECT_NE(error_of(j).find("study-b.json: seed: expected an integer in [1, "), std::string::npos) << error_of(j);

  j = table2_study();
  j["colour"] = 1;
  EXPECT_NE(error_of(j).find("study-b.json: colour: unknown field"), std::string::npos) << error_of(j);

  j = table2_study();
  j["methods"][0]["budgett"] = 1;
  EXPECT_NE(error_of(j).find("study-b.json: methods[0].budgett: unknown field: expected one of name, kind, budget, settings"),
            std::string::npos) << error_of(j);

  j = table2_study();
  j["methods"][0]["budget"] = "lots";
  EXPECT_EQ(error_of(j), "study-b.json: methods[0].budget: expected an integer, got a string");

  j = table2_study();
  j["methods"][0]["budget"] = {{"sca", 10}};
  EXPECT_EQ(error_of(j), "study-b.json: methods[0].budget: no budget for task lcn (give one per task, or one number for all)");

  j = table2_study();
  j["methods"][0]["settings"] = {{"uniform_mutation", true}};
  EXPECT_NE(error_of(j).find("study-b.json: methods[0].settings.uniform_mutation: unknown field"), std::string::npos) << error_of(j);

  j = table2_study();
  j["methods"][1]["name"] = "Chocolate";
  EXPECT_EQ(error_of(j), "study-b.json: methods[1].name: \"Chocolate\" is already the name of methods[0]");

  j = table2_study();
  j["methods"][2]["designs"].erase("cfa");
  EXPECT_NE(error_of(j).find("study-b.json: methods[2].designs: no design for task cfa"), std::string::npos) << error_of(j);

  j = table2_study();
  j["methods"][2]["designs"]["xyz"] = "x.fsm";
  EXPECT_EQ(error_of(j), "study-b.json: methods[2].designs.xyz: \"xyz\" is not a task of the study (tasks: sca, lcn, cfa, spc, aac)");

  j = table2_study();
  j["roles"]["sca"]["u_human"] = "E9";
  EXPECT_EQ(error_of(j), "study-b.json: roles.sca.u_human: \"E9\" is not one of the experts (E1, E2, E3, E4, E5)");

  j = table2_study();
  j["roles"]["sca"]["designer"] = "E1";
  EXPECT_NE(error_of(j).find("study-b.json: roles.sca.designer: unknown field"), std::string::npos) << error_of(j);

  j = table2_study();
  j["tasks"][3] = "sca";
  EXPECT_EQ(error_of(j), "study-b.json: tasks[3]: the task \"sca\" is already tasks[0]");

  j = table2_study();
  j["assessment"]["environments"] = {"simulation", "reality"};
  EXPECT_EQ(error_of(j), "study-b.json: assessment.environments[1]: expected one of simulation, pseudo-reality, tracking-log, got \"reality\"");

  j = table2_study();
  j["assessment"]["order"] = "random";
  EXPECT_NE(error_of(j).find("study-b.json: assessment.order: expected \"rounds\""), std::string::npos) << error_of(j);

  j = table2_study();
  j["assessment"]["runs"] = 0;
  EXPECT_EQ(error_of(j), "study-b.json: assessment.runs: expected an integer in [1, 1000], got 0");

  j = table2_study();
  j["reuse"] = json::array({{{"from", "x"}, {"methods", {"Strawberry"}}}});
  EXPECT_EQ(error_of(j), "study-b.json: reuse[0].methods[0]: no method named \"Strawberry\" in the study (methods: Chocolate, Vanilla, C-Human)");

  j = table2_study();
  j["tasks"] = json::array();
  EXPECT_NE(error_of(j).find("study-b.json: tasks: expected a non-empty array"), std::string::npos) << error_of(j);
}

TEST(Study, MalformedJsonNamesLineAndColumn) {
  auto s = parse_study("{\n  \"format\": \"automode-studio-study/1\",\n  \"name\": \n}", "bad.json");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message.rfind("bad.json: line 4, column 1: malformed JSON", 0), 0u) << s.error().message;
  // issue 14 F2: 1e999 was an uncaught JSON exception (SIGABRT)
  auto huge = parse_study("{\n  \"format\": \"automode-studio-study/1\",\n  \"runs\": 1e999\n}", "huge.json");
  ASSERT_FALSE(huge);
  EXPECT_EQ(huge.error().message, "huge.json: line 3, column 11: number out of range: 1e999 (expected a number a double can hold)");
}

TEST(Study, MissingFileIsNamed) {
  auto s = load_study_file("/nonexistent/study.json");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "/nonexistent/study.json: cannot open the study file");
  // issue 14 F3: a directory was an uncaught read exception
  const std::string dir = std::filesystem::temp_directory_path().string();
  auto directory = load_study_file(dir);
  ASSERT_FALSE(directory);
  EXPECT_EQ(directory.error().message, dir + ": is a directory, not a file");
}

TEST(Study, SlugsAndKeys) {
  EXPECT_EQ(method_slug("C-Human"), "c-human");
  EXPECT_EQ(method_slug("  Chocolate (elitist) "), "chocolate-elitist");
  EXPECT_EQ(study_task_key("AAC"), "aac");
  EXPECT_EQ(study_task_key("tasks/Foo.json"), "Foo");
}

}  // namespace
}  // namespace automode
