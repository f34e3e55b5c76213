// Running a study end to end on the smoke task: the files it writes, independence of the number
// of threads, interruption and resume, and refusal of a directory holding another study.
#include "core/version.h"
#include "experiments/study/study_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "experiments/study/study_record.h"
#include "study_test_support.h"

namespace automode {
namespace {

using namespace automode::testing;
namespace fs = std::filesystem;

LoadedStudy loaded(const std::string& path) {
  StudyLoad load = load_study(path);
  EXPECT_TRUE(load.ok()) << load.first_error();
  return std::move(*load.study);
}

// every file of a directory tree with its content
std::map<std::string, std::string> tree(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = slurp(e.path().string());
  return out;
}

// one uninterrupted run of the tiny study, shared by the tests (about two seconds)
class StudyRunnerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = fresh_dir("runner_base");
    study_path_ = write_study(base_, study_json());
    out_ = base_ + "/out";
    StudyRunOptions o;
    o.jobs = 1;
    auto r = run_study(loaded(study_path_), out_, o);
    ASSERT_TRUE(r) << r.error().message;
    summary_ = *r;
  }
  static nlohmann::json study_json() {
    nlohmann::json j = tiny_study();
    j["assessment"]["environments"] = {"simulation", "pseudo-reality"};
    return j;
  }
  static std::string base_, study_path_, out_;
  static StudyRunSummary summary_;
};
std::string StudyRunnerTest::base_, StudyRunnerTest::study_path_, StudyRunnerTest::out_;
StudyRunSummary StudyRunnerTest::summary_;

TEST_F(StudyRunnerTest, WritesEveryFileOfTheOutputDirectory) {
  EXPECT_EQ(summary_.designs_total, 2);
  EXPECT_EQ(summary_.designs_made, 2);
  EXPECT_EQ(summary_.runs_total, 12);  // 3 methods × 2 runs × 2 environments
  EXPECT_TRUE(summary_.complete());
  for (const char* f : {"study.json", "schedule.csv", "designs.csv", "runs.csv", "log.jsonl", "designs/vanilla-smoke/design.json",
                        "designs/vanilla-smoke/evaluations.csv", "designs/chocolate-smoke/design.json"})
    EXPECT_TRUE(fs::exists(out_ + "/" + f)) << f;
  auto designs = parse_designs_csv(slurp(out_ + "/designs.csv"), "designs.csv");
  ASSERT_TRUE(designs) << designs.error().message;
  ASSERT_EQ(designs->size(), 3u);
  EXPECT_EQ((*designs)[0].method, "Vanilla");
  EXPECT_EQ((*designs)[0].source, "designs/vanilla-smoke/design.json");
  EXPECT_EQ((*designs)[2].kind, "c-human");
  auto csv = parse_runs_csv(slurp(out_ + "/runs.csv"), "runs.csv");
  ASSERT_TRUE(csv) << csv.error().message;
  EXPECT_FALSE(csv->torn);
  EXPECT_TRUE(csv->canonical_header);
  const std::vector<RunRecord>* runs = &csv->runs;
  auto schedule = parse_schedule_csv(slurp(out_ + "/schedule.csv"), "schedule.csv");
  ASSERT_TRUE(schedule);
  ASSERT_EQ(runs->size(), schedule->size());
  for (size_t i = 0; i < runs->size(); ++i) {
    const RunRecord& r = (*runs)[i];
    const ScheduledRun& s = (*schedule)[i];
    EXPECT_EQ(r.order, s.order);
    EXPECT_EQ(r.method, s.method);
    EXPECT_EQ(r.seed, s.seed);
    EXPECT_EQ(r.environment, s.environment);
    EXPECT_EQ(r.cost, -r.score);  // smoke is maximised
    EXPECT_EQ(r.version, kAutomodeVersion);
    const DesignRow* d = nullptr;
    for (const DesignRow& row : *designs)
      if (row.method == r.method) d = &row;
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(r.design_hash, d->design_hash);
  }
  // the runs of one run index share their seed across methods and environments
  EXPECT_EQ((*runs)[0].seed, (*runs)[1].seed);
}

TEST_F(StudyRunnerTest, JobsDoNotChangeTheRecord) {
  const std::string two = base_ + "/out-jobs2";
  fs::remove_all(two);
  StudyRunOptions o;
  o.jobs = 2;
  auto r = run_study(loaded(study_path_), two, o);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(slurp(two + "/runs.csv"), slurp(out_ + "/runs.csv"));
  EXPECT_EQ(slurp(two + "/designs.csv"), slurp(out_ + "/designs.csv"));
  EXPECT_EQ(slurp(two + "/schedule.csv"), slurp(out_ + "/schedule.csv"));
}

TEST_F(StudyRunnerTest, StoppedMidwayAndResumedGivesTheSameRecord) {
  const std::string dir = base_ + "/out-stopped";
  fs::remove_all(dir);
  StudyRunOptions o;
  o.jobs = 2;
  o.max_runs = 5;
  auto first = run_study(loaded(study_path_), dir, o);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(first->runs_recorded, 5);
  EXPECT_FALSE(first->complete());
  // a kill in the middle of writing row 6
  { std::ofstream(dir + "/runs.csv", std::ios::app) << "6,smoke,pseudo-rea"; }
  StudyRunOptions rest;
  int last_done = 0;
  rest.progress = [&](const StudyProgress& p) {
    if (p.phase == "assessment") last_done = p.done;
  };
  auto second = resume_study(dir, rest);
  ASSERT_TRUE(second) << second.error().message;
  EXPECT_EQ(second->runs_before, 5);
  EXPECT_EQ(second->runs_recorded, 7);
  EXPECT_EQ(second->designs_made, 0);
  EXPECT_TRUE(second->complete());
  EXPECT_EQ(last_done, 12);
  EXPECT_EQ(slurp(dir + "/runs.csv"), slurp(out_ + "/runs.csv"));
  EXPECT_EQ(slurp(dir + "/designs.csv"), slurp(out_ + "/designs.csv"));
}

TEST_F(StudyRunnerTest, AnInterruptedDesignIsResumed) {
  const std::string dir = base_ + "/out-design-cut";
  fs::remove_all(dir);
  fs::copy(out_, dir, fs::copy_options::recursive);
  // as if killed during the Chocolate design: no design.json, half the ledger, nothing assessed
  const std::string d = dir + "/designs/chocolate-smoke";
  fs::remove(d + "/design.json");
  fs::remove(dir + "/designs.csv");
  fs::remove(dir + "/runs.csv");
  const std::string ledger = slurp(d + "/evaluations.csv");
  spit(d + "/evaluations.csv", ledger.substr(0, ledger.size() / 2));
  auto r = resume_study(dir, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->designs_made, 1);
  EXPECT_EQ(slurp(d + "/design.json"), slurp(out_ + "/designs/chocolate-smoke/design.json"));
  EXPECT_EQ(slurp(dir + "/runs.csv"), slurp(out_ + "/runs.csv"));
}

TEST_F(StudyRunnerTest, RunningTheSameStudyAgainChangesNothing) {
  const auto before = tree(out_);
  auto r = run_study(loaded(study_path_), out_, {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->runs_recorded, 0);
  EXPECT_EQ(r->designs_made, 0);
  auto after = tree(out_);
  after["log.jsonl"] = before.at("log.jsonl");  // the log says it was continued; nothing else moves
  EXPECT_EQ(after, before);
}

TEST_F(StudyRunnerTest, ADirectoryHoldingAnotherStudyIsRefusedAndLeftAlone) {
  const auto before = tree(out_);
  nlohmann::json other = study_json();
  other["seed"] = 78;
  const std::string other_path = base_ + "/other/tiny.json";
  fs::create_directories(base_ + "/other");
  write_study(base_ + "/other", other);
  auto r = run_study(loaded(other_path), out_, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind(out_ + " holds a different study (\"tiny\", started from " + fs::absolute(study_path_).string() +
                                        "): the study file differs at seed (77 then, 78 now)", 0),
            0u) << r.error().message;
  EXPECT_NE(r.error().message.find("(nothing was changed)"), std::string::npos);
  EXPECT_EQ(tree(out_), before);
  // a changed human design is another study too
  spit(base_ + "/designs/c-human-smoke.fsm", nlohmann::json{{"format", "automode-studio-fsm/1"}, {"fsm", "--nstates 1 --s0 1"}}.dump());
  auto changed = run_study(loaded(study_path_), out_, {});
  write_study(base_, study_json());  // restore the design for the other tests
  ASSERT_FALSE(changed);
  EXPECT_NE(changed.error().message.find("the design of C-Human on smoke differs"), std::string::npos) << changed.error().message;
  EXPECT_EQ(tree(out_), before);
}

TEST_F(StudyRunnerTest, ADirectoryThatIsNotAStudyIsRefused) {
  const std::string dir = base_ + "/not-a-study";
  fs::remove_all(dir);
  spit(dir + "/notes.txt", "mine");
  auto r = run_study(loaded(study_path_), dir, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, dir + ": exists, is not empty and holds no study.json: not a study output directory; choose another "
                                     "--out (nothing was changed)");
  EXPECT_EQ(tree(dir).size(), 1u);
  auto resumed = resume_study(dir, {});
  ASSERT_FALSE(resumed);
  EXPECT_EQ(resumed.error().message.rfind(dir + "/study.json: cannot read", 0), 0u);
}

TEST_F(StudyRunnerTest, ARecordFromAnotherScheduleIsRefused) {
  const std::string dir = base_ + "/out-foreign";
  fs::remove_all(dir);
  fs::copy(out_, dir, fs::copy_options::recursive);
  auto csv = parse_runs_csv(slurp(dir + "/runs.csv"), "runs.csv");
  ASSERT_TRUE(csv);
  std::vector<RunRecord>* records = &csv->runs;
  (*records)[0].seed += 1;
  std::string text = std::string(kRunsHeader) + "\n";
  for (const RunRecord& r : *records) text += format_run_row(r) + "\n";
  spit(dir + "/runs.csv", text);
  auto r = resume_study(dir, {});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, dir + "/runs.csv:2: order 1 does not match schedule.csv: the record belongs to another schedule");
}

// issue 14 F7: a deleted row was re-run at the end, out of schedule order; rows of another
// design of the same method and task were mixed in
TEST_F(StudyRunnerTest, ARemovedRowOrAnotherDesignsRowIsRefusedAndNothingChanges) {
  for (const std::string edit : {"remove", "design", "version"}) {
    const std::string dir = base_ + "/out-edited-" + edit;
    fs::remove_all(dir);
    fs::copy(out_, dir, fs::copy_options::recursive);
    auto csv = parse_runs_csv(slurp(dir + "/runs.csv"), "runs.csv");
    ASSERT_TRUE(csv);
    std::vector<RunRecord>* records = &csv->runs;
    ASSERT_GT(records->size(), 4u);
    if (edit == "remove") records->erase(records->begin() + 2);
    if (edit == "design") (*records)[3].design_hash = "0123456789abcdef";
    if (edit == "version") (*records)[3].version = "0.0.1";
    std::string text = std::string(kRunsHeader) + "\n";
    for (const RunRecord& r : *records) text += format_run_row(r) + "\n";
    spit(dir + "/runs.csv", text);
    auto before = tree(dir);
    auto r = resume_study(dir, {});
    ASSERT_FALSE(r) << edit;
    const std::string& m = r.error().message;
    if (edit == "remove") {
      EXPECT_NE(m.find(dir + "/runs.csv:4: order 4 where the schedule has order 3"), std::string::npos) << m;
    } else if (edit == "design") {
      EXPECT_NE(m.find(dir + "/runs.csv:5: design 0123456789abcdef of"), std::string::npos) << m;
    } else {
      EXPECT_NE(m.find(dir + "/runs.csv:5: recorded by automode 0.0.1"), std::string::npos) << m;
    }
    // the record is left as it was (the log says that the study was continued and stopped)
    auto after = tree(dir);
    before.erase("log.jsonl");
    after.erase("log.jsonl");
    EXPECT_TRUE(after == before) << edit;
  }
}

TEST_F(StudyRunnerTest, ReusedDesignsAreCopiedFromTheOtherStudy) {
  const std::string dir = base_ + "/reuse";
  fs::remove_all(dir);
  fs::create_directories(dir);
  nlohmann::json b = nlohmann::json::parse(R"({
    "format": "automode-studio-study/1", "name": "tiny-b", "seed": 78, "tasks": ["smoke"],
    "methods": [{"name": "Vanilla-2", "kind": "vanilla", "budget": 12},
                {"name": "Vanilla", "kind": "vanilla", "budget": 12},
                {"name": "C-Human", "kind": "c-human", "designer": "tester"}],
    "reuse": [{"from": "../out", "methods": ["Vanilla", "C-Human"]}],
    "assessment": {"runs": 2, "environments": ["simulation"]}})");
  spit(dir + "/b.json", b.dump());
  auto r = run_study(loaded(dir + "/b.json"), dir + "/out-b", {});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->designs_total, 1);  // only Vanilla-2 is designed
  auto a_rows = parse_designs_csv(slurp(out_ + "/designs.csv"), "a");
  auto b_rows = parse_designs_csv(slurp(dir + "/out-b/designs.csv"), "b");
  ASSERT_TRUE(a_rows && b_rows);
  ASSERT_EQ(b_rows->size(), 3u);
  EXPECT_EQ((*b_rows)[1].method, "Vanilla");
  EXPECT_EQ((*b_rows)[1].design, (*a_rows)[0].design);
  EXPECT_EQ((*b_rows)[1].source, "reuse:../out:designs/vanilla-smoke/design.json");
  EXPECT_EQ((*b_rows)[2].design_hash, (*a_rows)[2].design_hash);
  EXPECT_FALSE(fs::exists(dir + "/out-b/designs/vanilla-smoke"));
  // designs made on another version of the task are not reused
  nlohmann::json task = nlohmann::json::parse(slurp(out_ + "/study.json"))["tasks"]["smoke"];
  task["duration_s"] = 30;
  spit(dir + "/smoke.json", task.dump());
  b["tasks"] = {"smoke.json"};
  spit(dir + "/b2.json", b.dump());
  StudyLoad load = load_study(dir + "/b2.json");
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.first_error(), dir + "/b2.json: reuse[0]: the task smoke of ../out differs from this study's: its designs cannot be reused");
}

TEST(StudyRunnerUHuman, ACrashingControllerFailsItsRunsNotTheStudy) {
  const std::string dir = fresh_dir("runner_uhuman");
  nlohmann::json j = tiny_study();
  j["methods"] = nlohmann::json::array(
      {j["methods"][2],
       {{"name", "U-Still"}, {"kind", "u-human"}, {"designer", "x"}, {"controllers", {{"smoke", "still.so"}}}},
       {{"name", "U-Crash"}, {"kind", "u-human"}, {"designer", "y"}, {"controllers", {{"smoke", "crash.so"}}}}});
  const std::string path = write_study(dir, j);
  std::filesystem::copy_file(std::string(AUTOMODE_LIB_DIR) + "/libcontroller_still.so", dir + "/still.so");
  std::filesystem::copy_file(std::string(AUTOMODE_LIB_DIR) + "/libcontroller_crash.so", dir + "/crash.so");
  StudyRunOptions o;
  o.jobs = 2;
  auto r = run_study(loaded(path), dir + "/out", o);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->complete());
  auto csv = parse_runs_csv(slurp(dir + "/out/runs.csv"), "runs.csv");
  ASSERT_TRUE(csv.ok()) << csv.error().message;
  const std::vector<RunRecord>* runs = &csv->runs;
  ASSERT_EQ(runs->size(), 6u);
  for (const RunRecord& run : *runs) {
    const bool crash = run.method == "U-Crash";
    EXPECT_EQ(crash, std::find(run.flags.begin(), run.flags.end(), "controller_failure") != run.flags.end()) << run.method;
    EXPECT_EQ(crash, std::isinf(run.cost)) << run.method;  // ranked as a major failure
  }
  // the log says why, with the seed
  const std::string log = slurp(dir + "/out/log.jsonl");
  EXPECT_NE(log.find("\"event\":\"controller_failure\""), std::string::npos);
  EXPECT_NE(log.find("while computing tick 5"), std::string::npos) << log;
}

}  // namespace
}  // namespace automode
