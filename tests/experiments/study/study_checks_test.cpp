// The protocol's role and budget rules (spec §2, checks 1–3 and 5): each rule broken gives its
// message naming the task and the expert.
#include "experiments/study/study_checks.h"

#include <gtest/gtest.h>

#include "study_fixtures.h"

namespace automode {
namespace {

using json = nlohmann::json;
using testing::parse_or_die;
using testing::table2_study;

json with_u_human(json j) {
  j["methods"].push_back({{"name", "U-Human"}, {"kind", "u-human"},
                          {"controllers", {{"sca", "a.so"}, {"lcn", "b.so"}, {"cfa", "c.so"}, {"spc", "d.so"}, {"aac", "e.so"}}}});
  return j;
}

std::vector<std::string> errors(const json& j) {
  std::vector<std::string> out;
  for (const StudyIssue& i : check_study(parse_or_die(j)))
    if (i.error) out.push_back(i.place + ": " + i.message);
  return out;
}

std::vector<std::string> warnings(const json& j) {
  std::vector<std::string> out;
  for (const StudyIssue& i : check_study(parse_or_die(j)))
    if (!i.error) out.push_back(i.place + ": " + i.message);
  return out;
}

TEST(StudyChecks, Table2PassesWithoutIssues) {
  EXPECT_TRUE(errors(table2_study()).empty());
  EXPECT_TRUE(warnings(table2_study()).empty());
}

TEST(StudyChecks, Check1NobodySolvesTheTaskTheyDefined) {
  json j = table2_study();
  j["roles"]["sca"]["c_human"] = "E1";  // E1 defined SCA
  j["roles"]["cfa"]["c_human"] = "E4";  // keep one C-Human task per expert
  EXPECT_EQ(errors(j), (std::vector<std::string>{
                           "roles.sca.c_human: E1 defined sca and cannot solve it with C-Human: nobody designs for the task they "
                           "defined (check 1)"}));
  j = with_u_human(table2_study());
  j["roles"]["lcn"]["u_human"] = "E2";  // E2 defined LCN
  j["roles"]["cfa"]["u_human"] = "E1";
  ASSERT_FALSE(errors(j).empty());
  EXPECT_EQ(errors(j)[0], "roles.lcn.u_human: E2 defined lcn and cannot solve it with U-Human: nobody designs for the task they defined (check 1)");
}

TEST(StudyChecks, Check2AnExpertsUAndCTasksDiffer) {
  json j = with_u_human(table2_study());
  // E4 solves SCA with C-Human; make E4 also its U-Human designer (and give AAC's U-Human to E5)
  j["roles"]["sca"]["u_human"] = "E4";
  j["roles"]["aac"]["u_human"] = "E1";
  j["roles"]["lcn"]["u_human"] = "E5";
  j["roles"]["lcn"]["c_human"] = "E3";
  j["roles"]["aac"]["c_human"] = "E2";
  j["roles"]["spc"]["c_human"] = "E5";
  const auto e = errors(j);
  ASSERT_EQ(e.size(), 1u) << e[1];
  EXPECT_EQ(e[0], "roles.sca: E4 solves sca with both U-Human and C-Human: an expert's U-Human task and C-Human task differ (check 2)");
}

TEST(StudyChecks, Check3OneDefinerAndOneDesignerPerTaskAndRole) {
  json j = table2_study();
  j["roles"]["lcn"].erase("defined_by");
  EXPECT_EQ(errors(j), (std::vector<std::string>{"roles.lcn.defined_by: missing: each task has exactly one definer (check 3)"}));

  j = table2_study();
  j["roles"].erase("spc");
  ASSERT_EQ(errors(j).size(), 1u);
  EXPECT_EQ(errors(j)[0].rfind("roles.spc: missing: each task has exactly one definer, one C-Human designer (check 3)", 0), 0u) << errors(j)[0];

  j = table2_study();
  j["roles"]["cfa"].erase("c_human");
  EXPECT_EQ(errors(j), (std::vector<std::string>{
                           "roles.cfa.c_human: missing: the study has C-Human designed by its experts, so each task has exactly one "
                           "C-Human designer (check 3)"}));

  j = table2_study();
  j["roles"]["spc"]["defined_by"] = "E1";  // E1 defines SCA already
  EXPECT_EQ(errors(j), (std::vector<std::string>{"roles.spc.defined_by: E1 already defines sca: each expert defines at most one task (check 3)"}));
  EXPECT_EQ(warnings(j), (std::vector<std::string>{
                             "experts: E4 defines no task: the paper has each expert define one task and solve one per manual method (check 3)"}));

  j = table2_study();
  j["roles"]["lcn"]["c_human"] = "E4";  // E4 solves SCA with C-Human already
  EXPECT_EQ(errors(j), (std::vector<std::string>{
                           "roles.lcn.c_human: E4 already solves sca with C-Human: each expert solves at most one task with C-Human (check 3)"}));
  // and E5 now solves nothing with C-Human: a warning, not an error
  const auto w = warnings(j);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("E5 solves no task with C-Human"), std::string::npos) << w[0];
}

TEST(StudyChecks, Check3CountsOffThePaperPatternAreWarnings) {
  json j = table2_study();
  j["experts"].push_back("E6");
  const auto w = warnings(j);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "experts: E6 defines no task, solves no task with C-Human: the paper has each expert define one task and solve one "
                  "per manual method (check 3)");
  EXPECT_EQ(w[1], "experts: 6 experts for 5 tasks: the paper's pattern has one expert per task (check 3)");
  EXPECT_TRUE(errors(j).empty());
}

TEST(StudyChecks, ANonExpertDesignerIsExemptFromTheExpertRoles) {
  json j = table2_study();
  for (auto& [task, roles] : j["roles"].items()) roles.erase("c_human");
  EXPECT_FALSE(errors(j).empty());  // the experts design C-Human: each task needs one
  j["methods"][2]["designer"] = "non-expert";
  EXPECT_TRUE(errors(j).empty()) << errors(j)[0];
  EXPECT_TRUE(warnings(j).empty());
}

TEST(StudyChecks, Check5SameBudgetOnEveryTaskAndWarningWhenMethodsDiffer) {
  json j = table2_study();
  j["methods"][0]["budget"] = {{"sca", 4000}, {"lcn", 4000}, {"cfa", 4500}, {"spc", 4000}, {"aac", 4000}};
  EXPECT_EQ(errors(j), (std::vector<std::string>{
                           "methods[0].budget.cfa: Chocolate has 4500 runs on cfa but 4000 on sca: an automatic method has the same "
                           "budget on every task (check 5)"}));
  j = table2_study();
  j["methods"][1]["budget"] = 4000;
  EXPECT_TRUE(errors(j).empty());
  EXPECT_EQ(warnings(j), (std::vector<std::string>{
                             "methods: the automatic methods' budgets differ (Chocolate 5000, Vanilla 4000 runs per task): the protocol "
                             "gives every automatic method the same budget (check 5)"}));
}

TEST(StudyChecks, BudgetBelowTheMethodMinimum) {
  json j = table2_study();
  j["methods"][0]["budget"] = 100;
  j["methods"][1]["budget"] = 100;
  const auto e = errors(j);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("methods[0].budget: Chocolate: budget 100 is below Chocolate's minimum of 900", 0), 0u) << e[0];
}

TEST(StudyChecks, UHumanWithItsRolesIsRunnable) {
  // the controllers themselves are loaded and checked by experiments/study/study_loader
  const Study s = parse_or_die(with_u_human(table2_study()));
  EXPECT_TRUE(check_study(s).empty());
  EXPECT_TRUE(check_study(s).empty());
}

}  // namespace
}  // namespace automode
