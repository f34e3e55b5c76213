#include "core/design/design_job.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fake_evaluator.h"

namespace automode {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "design_job_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

DesignSettings settings(const std::string& method, long budget) {
  DesignSettings s;
  s.method = method;
  s.task_name = "test";
  s.task_text = R"({"id": "T", "objective": {"direction": "max"}})";
  s.budget = budget;
  s.seed = 11;
  s.version = "test";
  return s;
}

TEST(DesignJob, RefusesBadSettingsWithTheMinimum) {
  auto low = DesignJob::create(fresh_dir("low"), settings("chocolate", 899));
  ASSERT_FALSE(low.ok());
  EXPECT_NE(low.error().message.find("900"), std::string::npos) << low.error().message;
  auto vanilla = DesignJob::create(fresh_dir("v"), settings("vanilla", 11));
  ASSERT_FALSE(vanilla.ok());
  EXPECT_NE(vanilla.error().message.find("12"), std::string::npos);
  auto evo = DesignJob::create(fresh_dir("e"), settings("evostick", 1999));
  ASSERT_FALSE(evo.ok());
  EXPECT_NE(evo.error().message.find("2000"), std::string::npos);
  auto unknown = DesignJob::create(fresh_dir("u"), settings("irace", 5000));
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown method"), std::string::npos);
}

TEST(DesignJob, ExistingDirectoryIsNeverOverwritten) {
  const std::string dir = fresh_dir("exists");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/precious.txt") << "keep";
  auto job = DesignJob::create(dir, settings("vanilla", 600));
  ASSERT_FALSE(job.ok());
  EXPECT_NE(job.error().message.find("--resume"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/precious.txt"), "keep");
}

// a kill at any moment (here: in the middle of a batch) and a resume give the uninterrupted result
TEST(DesignJob, ResumeAfterAKillIsIdenticalToAnUninterruptedRun) {
  for (const std::string method : {"vanilla", "chocolate", "evostick"}) {
    const long budget = method == "evostick" ? 3000 : 3000;
    const std::string whole = fresh_dir(method + "_whole"), broken = fresh_dir(method + "_broken");
    {
      auto job = DesignJob::create(whole, settings(method, budget));
      ASSERT_TRUE(job.ok());
      testing::FakeEvaluator eval;
      ASSERT_TRUE(job->run(eval).ok());
    }
    for (long kill_at : {7L, 1234L}) {
      std::filesystem::remove_all(broken);
      {
        auto job = DesignJob::create(broken, settings(method, budget));
        ASSERT_TRUE(job.ok());
        testing::FakeEvaluator eval;
        eval.fail_after = kill_at;
        EXPECT_THROW((void)job->run(eval), std::runtime_error);
      }
      // a torn last line, as a kill -9 during a write leaves it
      std::ofstream(broken + "/evaluations.csv", std::ios::app) << "99999,vanilla,1,race,3";
      auto job = DesignJob::resume(broken);
      ASSERT_TRUE(job.ok()) << job.error().message;
      testing::FakeEvaluator eval;
      auto r = job->run(eval);
      ASSERT_TRUE(r.ok()) << r.error().message;
      EXPECT_GT(job->replayed(), 0) << method;
      EXPECT_EQ(slurp(whole + "/design.json"), slurp(broken + "/design.json")) << method << " kill at " << kill_at;
      EXPECT_EQ(slurp(whole + "/log.jsonl"), slurp(broken + "/log.jsonl")) << method;
    }
  }
}

TEST(DesignJob, CorruptedLedgerIsAnErrorNamingTheLine) {
  const std::string dir = fresh_dir("corrupt");
  {
    auto job = DesignJob::create(dir, settings("vanilla", 600));
    ASSERT_TRUE(job.ok());
    testing::FakeEvaluator eval;
    eval.fail_after = 50;
    EXPECT_THROW((void)job->run(eval), std::runtime_error);
  }
  std::string ledger = slurp(dir + "/evaluations.csv");
  const size_t third = ledger.find('\n', ledger.find('\n', ledger.find('\n') + 1) + 1);
  ledger.insert(third + 1, "garbage,row\n");
  std::ofstream(dir + "/evaluations.csv") << ledger;
  auto job = DesignJob::resume(dir);
  ASSERT_TRUE(job.ok());
  testing::FakeEvaluator eval;
  auto r = job->run(eval);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("evaluations.csv:4"), std::string::npos) << r.error().message;
}

TEST(DesignJob, LedgerHasOneRowPerSimulation) {
  const std::string dir = fresh_dir("ledger");
  auto job = DesignJob::create(dir, settings("vanilla", 600));
  ASSERT_TRUE(job.ok());
  testing::FakeEvaluator eval;
  auto r = job->run(eval);
  ASSERT_TRUE(r.ok());
  std::ifstream in(dir + "/evaluations.csv");
  std::string line;
  long rows = -1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, eval.runs);
  EXPECT_EQ(rows, r->runs_used);
}

}  // namespace
}  // namespace automode
