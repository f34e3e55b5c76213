// The C-Human session record (design-methods.md §10): every line type, read back after every
// write (a crash loses nothing), resume, over budget, refusals and errors naming the line.
#include <gtest/gtest.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/records/session_record.h"
#include "core/version.h"

using namespace automode;

namespace {
const std::string kFsmA = "--nstates 1 --s0 0 --rwm0 50";
const std::string kFsmB = "--nstates 1 --s0 1";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}
int line_count(const std::string& path) {
  const std::string s = slurp(path);
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}
}  // namespace

class SessionRecordTest : public ::testing::Test {
 protected:
  // one directory per test, removed after it (gtest_discover_tests runs tests in parallel)
  std::filesystem::path tmp_ = std::filesystem::temp_directory_path() /
      ("session-record-" + std::to_string(::getpid()) + "-" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  double now_ = 1000;  // the injected clock
  void SetUp() override { std::filesystem::create_directories(tmp_); }
  void TearDown() override { std::filesystem::remove_all(tmp_); }
  SessionRecord::Clock clock() {
    return [this] { return now_; };
  }
  std::string path(const char* name) { return (tmp_ / name).string(); }
};

TEST_F(SessionRecordTest, EveryLineIsOnDiskAsSoonAsItIsRecorded) {
  const std::string p = path("sub/dir/a.jsonl");  // parent directories are created
  now_ = 1000;
  auto rec = SessionRecord::create(p, "smoke", "Ada", kSessionBudgetSeconds, clock());
  ASSERT_TRUE(rec.ok()) << (rec.ok() ? "" : rec.error().message);
  auto s = SessionRecord::read(p);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s->task_id, std::string("smoke"));
  ASSERT_EQ(s->designer, std::string("Ada"));
  ASSERT_EQ(s->budget_s, 14400.0);
  ASSERT_EQ(s->version, std::string(kAutomodeVersion));
  ASSERT_TRUE(s->task_text.find("\"smoke\"") != std::string::npos);  // the built-in task's JSON
  ASSERT_EQ(s->started.size(), size_t(20));                         // 2024-05-01T12:00:00Z
  ASSERT_EQ(s->started.back(), 'Z');
  ASSERT_EQ(s->edits, 0);
  ASSERT_FALSE(s->submitted);

  now_ = 1012.5;
  ASSERT_EQ(*rec->record_edit(kFsmA), true);
  s = SessionRecord::read(p);
  ASSERT_EQ(s->edits, 1);
  ASSERT_EQ(s->last_fsm, kFsmA);
  ASSERT_EQ(s->elapsed_s, 12.5);

  now_ = 1013;
  ASSERT_EQ(*rec->record_edit(kFsmA), false);  // a repeat is not a new FSM
  ASSERT_EQ(line_count(p), 2);

  now_ = 1030;
  SessionTest t;
  t.design = kFsmA;
  t.seeds = {1, 2, 3};
  t.scores = {0.2, std::nan(""), 0.6};
  t.mean = 0.4;
  t.median = 0.4;
  ASSERT_TRUE(rec->record_test(t).ok());
  s = SessionRecord::read(p);
  ASSERT_EQ(s->tests.size(), size_t(1));
  ASSERT_EQ(s->tests[0].t, 30.0);
  ASSERT_EQ(s->tests[0].design, kFsmA);
  ASSERT_EQ(s->tests[0].seeds, (std::vector<uint64_t>{1, 2, 3}));
  ASSERT_EQ(s->tests[0].scores[0], 0.2);
  ASSERT_TRUE(std::isnan(s->tests[0].scores[1]));  // a failed run stays a failed run
  ASSERT_EQ(s->tests[0].mean, 0.4);
  ASSERT_EQ(s->tests[0].median, 0.4);

  now_ = 1040;
  ASSERT_TRUE(*rec->record_edit(kFsmB));
  ASSERT_EQ(SessionRecord::read(p)->edits, 2);

  now_ = 1100;
  ASSERT_EQ(rec->remaining_s(), 14400.0 - 100);
  ASSERT_TRUE(rec->submit(kFsmB).ok());
  s = SessionRecord::read(p);
  ASSERT_TRUE(s->submitted);
  ASSERT_EQ(s->submitted_fsm, kFsmB);
  ASSERT_EQ(s->submitted_t, 100.0);
  ASSERT_FALSE(s->over_budget);
  ASSERT_EQ(s->elapsed_s, 100.0);
  // a submitted session is closed
  ASSERT_FALSE(rec->record_edit(kFsmA).ok());
  ASSERT_FALSE(rec->submit(kFsmA).ok());
  ASSERT_FALSE(SessionRecord::resume(p, clock()).ok());
}

TEST_F(SessionRecordTest, ACrashedSessionResumesWhereItsLastLineLeftOff) {
  const std::string p = path("crash.jsonl");
  now_ = 0;
  {
    auto rec = SessionRecord::create(p, "smoke", "Bo", 600, clock());
    ASSERT_TRUE(rec.ok());
    now_ = 50;
    ASSERT_TRUE(*rec->record_edit(kFsmA));
  }  // the studio dies here without a submit
  now_ = 99999;  // a new process: its clock has nothing to do with the old one
  auto rec = SessionRecord::resume(p, clock());
  ASSERT_TRUE(rec.ok()) << (rec.ok() ? "" : rec.error().message);
  ASSERT_EQ(rec->elapsed_s(), 50.0);
  ASSERT_EQ(rec->budget_s(), 600.0);
  ASSERT_EQ(rec->designer(), std::string("Bo"));
  ASSERT_EQ(*rec->record_edit(kFsmA), false);  // the last FSM is remembered across the crash
  now_ = 99999 + 10;
  ASSERT_TRUE(*rec->record_edit(kFsmB));
  auto s = SessionRecord::read(p);
  ASSERT_EQ(s->resumes, 1);
  ASSERT_EQ(s->edits, 2);
  ASSERT_EQ(s->elapsed_s, 60.0);
}

TEST_F(SessionRecordTest, ATornLastLineIsIgnoredAndCutOnResume) {
  const std::string p = path("torn.jsonl");
  now_ = 0;
  {
    auto rec = SessionRecord::create(p, "smoke", "Cy", 600, clock());
    now_ = 5;
    ASSERT_TRUE(*rec->record_edit(kFsmA));
  }
  spit(p, slurp(p) + "{\"type\":\"edit\",\"t\":7,\"fs");  // killed in the middle of a write
  auto s = SessionRecord::read(p);
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s->torn_last_line);
  ASSERT_EQ(s->edits, 1);
  auto rec = SessionRecord::resume(p, clock());
  ASSERT_TRUE(rec.ok());
  ASSERT_TRUE(rec->submit(kFsmA).ok());
  s = SessionRecord::read(p);
  ASSERT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  ASSERT_FALSE(s->torn_last_line);
  ASSERT_TRUE(s->submitted);
}

TEST_F(SessionRecordTest, AnExistingFileIsRefused) {
  const std::string p = path("exists.jsonl");
  spit(p, "precious\n");
  auto rec = SessionRecord::create(p, "smoke", "Di", 600, clock());
  ASSERT_FALSE(rec.ok());
  ASSERT_TRUE(rec.error().message.find(p) != std::string::npos);
  ASSERT_TRUE(rec.error().message.find("exists") != std::string::npos);
  ASSERT_EQ(slurp(p), std::string("precious\n"));
  ASSERT_FALSE(SessionRecord::create(path("unknown-task.jsonl"), "no-such-task", "Di", 600, clock()).ok());
}

TEST_F(SessionRecordTest, ASubmitAfterTheBudgetIsAcceptedAndMarked) {
  const std::string p = path("late.jsonl");
  now_ = 0;
  auto rec = SessionRecord::create(p, "smoke", "Ed", 60, clock());
  now_ = 59;
  ASSERT_FALSE(rec->over_budget());
  ASSERT_EQ(rec->remaining_s(), 1.0);
  now_ = 75;
  ASSERT_TRUE(rec->over_budget());
  ASSERT_EQ(rec->remaining_s(), -15.0);
  ASSERT_TRUE(rec->submit(kFsmA).ok());
  auto s = SessionRecord::read(p);
  ASSERT_TRUE(s->submitted);
  ASSERT_TRUE(s->over_budget);
  ASSERT_EQ(s->submitted_t, 75.0);
}

TEST_F(SessionRecordTest, ReadErrorsNameTheFileAndTheLine) {
  const std::string p = path("bad.jsonl");
  now_ = 0;
  {
    auto rec = SessionRecord::create(p, "smoke", "Fi", 600, clock());
    ASSERT_TRUE(*rec->record_edit(kFsmA));
  }
  const std::string good = slurp(p);
  const std::vector<std::string> bad_third_lines = {
      "not json\n{\"type\":\"edit\",\"t\":9,\"fsm\":\"x\"}\n",
      "{\"type\":\"dance\",\"t\":3}\n",
      "{\"type\":\"edit\",\"fsm\":\"x\"}\n",
      "{\"type\":\"test\",\"t\":3,\"design\":\"x\",\"seeds\":[1,2],\"scores\":[0.5]}\n",
      "{\"type\":\"edit\",\"t\":-1,\"fsm\":\"x\"}\n",
      "{\"type\":\"start\",\"t\":3}\n",
  };
  for (const auto& third : bad_third_lines) {
    spit(p, good + third);
    auto s = SessionRecord::read(p);
    ASSERT_FALSE(s.ok()) << third.c_str();
    ASSERT_TRUE(s.error().message.rfind(p + ":3: ", 0) == 0) << s.error().message.c_str();
  }
  spit(p, good + "{\"type\":\"submit\",\"t\":3,\"fsm\":\"x\",\"over_budget\":false}\n{\"type\":\"edit\",\"t\":4,\"fsm\":\"y\"}\n");
  auto after = SessionRecord::read(p);
  ASSERT_FALSE(after.ok());
  ASSERT_TRUE(after.error().message.rfind(p + ":4: ", 0) == 0);
  spit(p, "{\"type\":\"edit\",\"t\":1,\"fsm\":\"x\"}\n");
  auto first = SessionRecord::read(p);
  ASSERT_FALSE(first.ok());
  ASSERT_TRUE(first.error().message.rfind(p + ":1: ", 0) == 0);
  spit(p, "");
  ASSERT_FALSE(SessionRecord::read(p).ok());
  ASSERT_FALSE(SessionRecord::read(path("missing.jsonl")).ok());
}
