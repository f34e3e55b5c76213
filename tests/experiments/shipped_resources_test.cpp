// What we ship reads without a warning we did not expect: every built-in task through its reader
// and the paper's constraints, every study file through its checks, the C-Human design records
// through the design-file reader, and the FSMs of the reference and the benchmark mix through the
// strict FSM reader (the warning-strict floor, tests/support/warning_strict.h).
#include <gtest/gtest-spi.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/fsm/fsm_reader.h"
#include "core/fsm/reference_fsms.h"
#include "core/util/csv.h"
#include "core/util/text_file.h"
#include "experiments/records/design_file.h"
#include "experiments/study/study.h"
#include "experiments/study/study_checks.h"
#include "tasks/task_catalog.h"
#include "tasks/task_file.h"
#include "tasks/task_validator.h"
#include "tests/support/warning_strict.h"

namespace automode {
namespace {

namespace fs = std::filesystem;
const std::string kResources = std::string(AUTOMODE_SOURCE_DIR) + "/resources";

using ShippedResources = testing::WarningStrictTest;

TEST_F(ShippedResources, EveryBuiltInTaskReadsAndMeetsItsConformance) {
  // SCA's side walls overlap the shelter's white rectangle by the spec (tasks.md §4.1)
  expect_warning("sca: the obstacle overlaps patches[0]");
  const auto ids = builtin_task_ids();
  ASSERT_GE(ids.size(), 12u);
  for (const std::string& id : ids) {
    auto text = find_task_text(id);
    ASSERT_TRUE(text) << text.error().message;
    auto task = parse_task_json(*text, id);
    ASSERT_TRUE(task) << task.error().message;
    // the paper's tasks must meet its constraints; the legacy ones (smoke, aggregation, foraging,
    // the 0.2 m SCA variant) are reported only, and those reports are the known ones below
    if (text->find("\"paper-4.1.1\"") != std::string::npos) collect_issues(id, check_paper_constraints(*task));
  }
}

TEST_F(ShippedResources, EveryStudyFilePassesItsChecks) {
  int studies = 0;
  for (const auto& entry : fs::directory_iterator(kResources + "/studies")) {
    if (entry.path().extension() != ".json") continue;
    auto study = load_study_file(entry.path().string());
    ASSERT_TRUE(study) << study.error().message;
    collect_issues(entry.path().filename().string(), check_study(*study));
    ++studies;
  }
  EXPECT_EQ(studies, 4);
}

TEST_F(ShippedResources, EveryCHumanDesignRecordGivesItsDesign) {
  int records = 0;
  for (const auto& entry : fs::directory_iterator(kResources + "/studies/designs")) {
    if (entry.path().extension() != ".jsonl") continue;
    auto design = load_design_file(entry.path().string());
    ASSERT_TRUE(design) << design.error().message;
    EXPECT_EQ(design->kind, "session");
    collect(entry.path().filename().string(), design->warnings);
    ++records;
  }
  EXPECT_EQ(records, 5);
}

TEST_F(ShippedResources, TheReferenceAndBenchmarkFsmsReadStrictly) {
  for (const std::string& fsm : {kFig2Fsm, kF4Fsm}) {
    auto read = read_fsm(fsm);
    ASSERT_TRUE(read) << read.error().message;
    collect("reference FSM", read->warnings);
  }
  auto mix = read_text_file(kResources + "/bench/mix.csv");
  ASSERT_TRUE(mix) << mix.error().message;
  std::istringstream lines(*mix);
  std::string line;
  std::getline(lines, line);  // header: id,source,fsm
  int fsms = 0;
  std::vector<std::string> f;
  while (std::getline(lines, line)) {
    ASSERT_TRUE(split_csv_line(line, f) && f.size() == 3) << line;
    auto read = read_fsm(f[2]);
    ASSERT_TRUE(read) << f[0] << ": " << read.error().message;
    collect("bench/mix.csv " + f[0], read->warnings);
    ++fsms;
  }
  EXPECT_EQ(fsms, 400);
}

// the floor itself: an unannounced warning fails a test, an announced one that never came too
class WarningFloor : public testing::WarningStrictTest {
 public:
  void TestBody() override {}
  using testing::WarningStrictTest::collect;
  using testing::WarningStrictTest::expect_warning;
  using testing::WarningStrictTest::TearDown;
};

TEST(WarningStrictTest, FailsOnAnUnexpectedWarningAndOnAMissingExpectedOne) {
  {
    WarningFloor floor;
    floor.collect("x", {"a warning"});
    EXPECT_NONFATAL_FAILURE(floor.TearDown(), "unexpected warning: x: a warning");
  }
  {
    WarningFloor floor;
    floor.expect_warning("overlaps");
    EXPECT_NONFATAL_FAILURE(floor.TearDown(), "expected a warning containing \"overlaps\", none came");
  }
  {
    WarningFloor floor;
    floor.expect_warning("overlaps");
    floor.collect("task", {"patches[0] overlaps patches[1]"});
    floor.TearDown();  // nothing to report
  }
}

}  // namespace
}  // namespace automode
