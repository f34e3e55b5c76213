// `automode study run | check | schedule` as a user runs them: a small study end to end, kill -9
// and --resume, --max-runs, bad input (exit 2, the place named, nothing overwritten), the
// schedule sheet, and the bundled study files.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_runner.h"

namespace automode {
namespace {

using testing::run_cli;
using testing::slurp;
namespace fs = std::filesystem;

const char* kF4 =
    "--nstates 4 --s0 4 --att0 3.25 --n0 2 --n0x0 0 --c0x0 0 --p0x0 1 --n0x1 1 --c0x1 0 --p0x1 1 --s1 2 --n1 1 --n1x0 0 --c1x0 5 "
    "--p1x0 0.69 --w1x0 5.64 --s2 0 --rwm2 60 --n2 2 --n2x0 1 --c2x0 5 --p2x0 0.47 --w2x0 7.91 --n2x1 2 --c2x1 1 --p2x1 0.1 --s3 0 "
    "--rwm3 3 --n3 1 --n3x0 2 --c3x0 0 --p3x0 0.76";

std::string fresh(const std::string& name) {
  const std::string d = ::testing::TempDir() + "study_cli_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void spit(const std::string& path, const std::string& content) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << content;
}

nlohmann::json small_study(int chocolate_budget = 900) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "format": "automode-studio-study/1", "name": "small", "seed": 5, "tasks": ["smoke"],
    "methods": [
      {"name": "Vanilla", "kind": "vanilla", "budget": 12},
      {"name": "Chocolate", "kind": "chocolate", "budget": 900},
      {"name": "C-Human", "kind": "c-human", "designer": "tester", "designs": {"smoke": "designs/c-human-smoke.txt"}}],
    "assessment": {"runs": 3, "environments": ["simulation", "pseudo-reality"]}})");
  j["methods"][1]["budget"] = chocolate_budget;
  return j;
}

// the study file and its C-Human design in `dir`
std::string write_small(const std::string& dir, const nlohmann::json& j = small_study()) {
  spit(dir + "/designs/c-human-smoke.txt", std::string(kF4) + "\n");
  spit(dir + "/small.json", j.dump(2));
  return dir + "/small.json";
}

std::map<std::string, std::string> tree(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
  return out;
}

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

TEST(StudyCli, KillNineInTheDesignPhaseThenResumeGivesTheUninterruptedRecord) {
  const std::string d = fresh("kill");
  const std::string file = write_small(d, small_study(3000));
  auto whole = run_cli("study run " + file + " --out " + d + "/whole --jobs 2 --quiet");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.out.find("18/18 assessment runs recorded"), std::string::npos) << whole.out;
  EXPECT_NE(whole.out.find("automode study analyze " + d + "/whole"), std::string::npos);
  EXPECT_EQ(lines(slurp(d + "/whole/runs.csv")), 1 + 18);
  EXPECT_EQ(lines(slurp(d + "/whole/designs.csv")), 1 + 3);

  const std::string killed = d + "/killed";
  // killed with SIGKILL right after row 300 of the first design's ledger: a known moment in the design phase
  const auto k = run_cli("study run " + file + " --out " + killed + " --jobs 2 --quiet", "AUTOMODE_TEST_KILL_AT_LEDGER_ROW=300");
  EXPECT_TRUE(k.exit_code == -1 || k.exit_code == 128 + 9) << "not killed: " << k.exit_code << " " << k.err;
  ASSERT_FALSE(fs::exists(killed + "/designs/chocolate-smoke/design.json"));
  EXPECT_FALSE(fs::exists(killed + "/runs.csv"));
  auto resumed = run_cli("study run --resume " + killed + " --jobs 1");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("Chocolate on smoke"), std::string::npos) << resumed.err;  // the live display
  EXPECT_EQ(slurp(killed + "/runs.csv"), slurp(d + "/whole/runs.csv"));
  EXPECT_EQ(slurp(killed + "/designs.csv"), slurp(d + "/whole/designs.csv"));
  EXPECT_EQ(slurp(killed + "/designs/chocolate-smoke/design.json"), slurp(d + "/whole/designs/chocolate-smoke/design.json"));
}

TEST(StudyCli, MaxRunsStopsAndResumeFinishes) {
  const std::string d = fresh("max_runs");
  const std::string file = write_small(d);
  auto whole = run_cli("study run " + file + " --out " + d + "/whole --quiet");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  auto part = run_cli("study run " + file + " --out " + d + "/part --max-runs 7 --quiet");
  ASSERT_EQ(part.exit_code, 0) << part.err;
  EXPECT_NE(part.out.find("7/18 assessment runs recorded"), std::string::npos) << part.out;
  EXPECT_NE(part.out.find("automode study run --resume " + d + "/part"), std::string::npos) << part.out;
  EXPECT_EQ(lines(slurp(d + "/part/runs.csv")), 1 + 7);
  // the same command again continues the same study
  auto more = run_cli("study run " + file + " --out " + d + "/part --max-runs 4 --quiet");
  ASSERT_EQ(more.exit_code, 0) << more.err;
  EXPECT_EQ(lines(slurp(d + "/part/runs.csv")), 1 + 11);
  auto rest = run_cli("study run --resume " + d + "/part --jobs 2");
  ASSERT_EQ(rest.exit_code, 0) << rest.err;
  EXPECT_NE(rest.err.find("assessment (resumed after 11 of 18)"), std::string::npos) << rest.err;
  EXPECT_EQ(slurp(d + "/part/runs.csv"), slurp(d + "/whole/runs.csv"));
}

TEST(StudyCli, ADirectoryHoldingAnotherStudyIsRefusedAndNothingIsOverwritten) {
  const std::string d = fresh("other");
  auto first = run_cli("study run " + write_small(d) + " --out " + d + "/out --quiet");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto before = tree(d + "/out");
  nlohmann::json j = small_study();
  j["assessment"]["runs"] = 4;
  const std::string other = fresh("other_b");
  auto r = run_cli("study run " + write_small(other, j) + " --out " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(d + "/out holds a different study (\"small\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the study file differs at assessment.runs (3 then, 4 now)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing was changed"), std::string::npos) << r.err;
  EXPECT_EQ(tree(d + "/out"), before);
  // and a directory that holds something else
  spit(d + "/mine/notes.txt", "precious");
  auto mine = run_cli("study run " + d + "/small.json --out " + d + "/mine");
  EXPECT_EQ(mine.exit_code, 2);
  EXPECT_NE(mine.err.find("holds no study.json"), std::string::npos) << mine.err;
  EXPECT_EQ(slurp(d + "/mine/notes.txt"), "precious");
  auto resume = run_cli("study run --resume " + d + "/mine");
  EXPECT_EQ(resume.exit_code, 2);
  EXPECT_NE(resume.err.find(d + "/mine/study.json: cannot read"), std::string::npos) << resume.err;
}

TEST(StudyCli, BadStudiesAreExitTwoNamingThePlace) {
  const std::string d = fresh("bad");
  // roles that break check 1: E1 defines the task and solves it with C-Human
  nlohmann::json roles = small_study();
  roles["experts"] = {"E1"};
  roles["roles"] = {{"smoke", {{"defined_by", "E1"}, {"c_human", "E1"}}}};
  roles["methods"][2].erase("designer");
  auto r = run_cli("study run " + write_small(d, roles) + " --out " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(d + "/small.json: roles.smoke.c_human: E1 defined smoke and cannot solve it with C-Human"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
  // a missing design file
  nlohmann::json missing = small_study();
  missing["methods"][2]["designs"]["smoke"] = "designs/c-human-smoke.jsonl";
  r = run_cli("study run " + write_small(d, missing) + " --out " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("methods[2].designs.smoke: " + d + "/designs/c-human-smoke.jsonl: missing design file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
  // a task that does not validate (paper-4.1.1 claimed with 5 robots)
  auto task = nlohmann::json::parse(slurp(std::string(AUTOMODE_SOURCE_DIR) + "/resources/tasks/smoke.json"));
  task["conformance"] = "paper-4.1.1";
  spit(d + "/bad-task.json", task.dump());
  nlohmann::json bad_task = small_study();
  bad_task["tasks"] = {"bad-task.json"};
  bad_task["methods"][2]["designs"] = {{"bad-task", "designs/c-human-smoke.txt"}};
  r = run_cli("study run " + write_small(d, bad_task) + " --out " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("tasks[0]: task bad-task does not validate (check 4)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected 20 robots"), std::string::npos) << r.err;
  // a malformed file, a wrong kind, and contradictory arguments
  spit(d + "/broken.json", "{\"format\": ");
  r = run_cli("study run " + d + "/broken.json --out " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(d + "/broken.json: line 1, column"), std::string::npos) << r.err;
  nlohmann::json kind = small_study();
  kind["methods"][0]["kind"] = "strawberry";
  r = run_cli("study check " + write_small(d, kind));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("methods[0].kind: expected one of vanilla, chocolate, evostick, c-human, u-human, got \"strawberry\""),
            std::string::npos) << r.out;
  r = run_cli("study run " + d + "/small.json --resume " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  r = run_cli("study run " + d + "/small.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

TEST(StudyCli, ABadUHumanLibraryIsNamedAndTheRunRefusedUntouched) {
  const std::string d = fresh("check");
  nlohmann::json j = small_study();
  j["methods"].push_back({{"name", "U-Human"}, {"kind", "u-human"}, {"designer", "x"}, {"controllers", {{"smoke", "libsmoke.so"}}}});
  const std::string file = write_small(d, j);
  auto c = run_cli("study check " + file);
  EXPECT_EQ(c.exit_code, 2) << c.out;
  EXPECT_NE((c.out + c.err).find(file + ": methods[3].controllers.smoke: controller " + d + "/libsmoke.so: no such file"),
            std::string::npos) << c.out << c.err;
  fs::copy_file(std::string(AUTOMODE_LIB_DIR) + "/libcontroller_wrong_abi.so", d + "/libsmoke.so");
  auto abi = run_cli("study check " + file);
  EXPECT_EQ(abi.exit_code, 2);
  EXPECT_NE((abi.out + abi.err).find("ABI version 99, expected 1"), std::string::npos) << abi.out << abi.err;
  auto r = run_cli("study run " + file + " --out " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("methods[3].controllers.smoke"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

TEST(StudyCli, ScheduleSheet) {
  const std::string d = fresh("schedule");
  const std::string file = write_small(d);
  auto s = run_cli("study schedule " + file + " -o " + d + "/schedule.csv");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string sheet = slurp(d + "/schedule.csv");
  EXPECT_EQ(sheet.substr(0, sheet.find('\n')), "order,task,environment,round,method,run_index,seed");
  EXPECT_EQ(lines(sheet), 1 + 18);
  // the sheet is the one the run follows
  auto r = run_cli("study run " + file + " --out " + d + "/out --quiet --max-runs 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(d + "/out/schedule.csv"), sheet);
  auto pr = run_cli("study schedule " + file + " --environment pseudo-reality");
  ASSERT_EQ(pr.exit_code, 0) << pr.err;
  EXPECT_EQ(lines(pr.out), 1 + 9);
  EXPECT_EQ(pr.out.find(",simulation,"), std::string::npos);
  EXPECT_NE(pr.out.find("\n10,smoke,pseudo-reality,1,"), std::string::npos) << pr.out;  // orders keep their numbers
  auto bad = run_cli("study schedule " + file + " --environment moon");
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(StudyCli, TheBundledStudies) {
  const std::string dir = std::string(AUTOMODE_SOURCE_DIR) + "/resources/studies/";
  // the paper's sizes: Study A 4 methods, Study B 3, five tasks, 10 runs, two environments
  for (const auto& [name, rows] : std::vector<std::pair<std::string, int>>{
           {"study-a", 4 * 5 * 10 * 2}, {"study-b", 3 * 5 * 10 * 2}, {"study-a-reduced", 4 * 5 * 10 * 2}, {"study-b-reduced", 3 * 5 * 10 * 2}}) {
    auto s = run_cli("study schedule " + dir + name + ".json");
    ASSERT_EQ(s.exit_code, 0) << name << s.err;
    EXPECT_EQ(lines(s.out), 1 + rows) << name;
  }
  auto a = run_cli("study check " + dir + "study-a.json");
  // the experts' controllers are not in the repository: each missing library is named with its place
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_NE((a.out + a.err).find("study-a.json: methods[2].controllers.sca: controller " + dir + "controllers/study-a/u-human-sca.so: no such file"),
            std::string::npos) << a.out << a.err;
  auto b = nlohmann::json::parse(slurp(dir + "study-b.json"));
  EXPECT_EQ(b["reuse"][0]["methods"], nlohmann::json({"Vanilla", "C-Human"}));
  // reduced Study B stands alone; until its C-Human sessions are recorded it names the missing files
  auto reduced = run_cli("study check " + dir + "study-b-reduced.json");
  for (const char* task : {"sca", "lcn", "cfa", "spc", "aac"}) {
    const std::string record = dir + "designs/c-human-" + task + ".jsonl";
    if (!fs::exists(record)) {
      EXPECT_EQ(reduced.exit_code, 2);
      EXPECT_NE(reduced.out.find(record + ": missing design file"), std::string::npos) << reduced.out;
    }
  }
  EXPECT_EQ(reduced.out.find("reuse"), std::string::npos) << reduced.out;
}

}  // namespace
}  // namespace automode
