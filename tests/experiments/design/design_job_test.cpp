#include "experiments/design/design_job.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/version.h"
#include "tests/core/design/fake_evaluator.h"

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
  s.version = kAutomodeVersion;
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

// issue 14 F10: a full disk was reported only at the end of a design, by design.json. A file size
// limit makes the ledger's writes fail as a full disk does (EFBIG instead of ENOSPC).
TEST(DesignJob, ALedgerRowThatCannotBeWrittenStopsTheDesignAtOnce) {
  const std::string dir = fresh_dir("full");
  auto job = DesignJob::create(dir, settings("vanilla", 3000));
  ASSERT_TRUE(job.ok());
  testing::FakeEvaluator eval;
  std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG instead of killing us
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;  // the ledger's rows are ~300 bytes: a few hundred fit
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  auto r = job->run(eval);
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, SIG_DFL);
  ASSERT_FALSE(r.ok());
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind(dir + "/evaluations.csv: cannot write row ", 0), 0u) << m;
  EXPECT_NE(m.find("File too large; the design stopped"), std::string::npos) << m;
  EXPECT_LT(eval.runs, 3000) << "the design went on after the ledger failed";
  EXPECT_FALSE(std::filesystem::exists(dir + "/design.json"));
  // what was written is a prefix: the design resumes from it to the uninterrupted result
  auto resumed = DesignJob::resume(dir);
  ASSERT_TRUE(resumed.ok()) << resumed.error().message;
  testing::FakeEvaluator again;
  auto done = resumed->run(again);
  ASSERT_TRUE(done.ok()) << done.error().message;
  EXPECT_GT(resumed->replayed(), 0);
  const std::string whole = fresh_dir("full_whole");
  auto uninterrupted = DesignJob::create(whole, settings("vanilla", 3000));
  ASSERT_TRUE(uninterrupted.ok());
  testing::FakeEvaluator third;
  ASSERT_TRUE(uninterrupted->run(third).ok());
  EXPECT_EQ(slurp(whole + "/design.json"), slurp(dir + "/design.json"));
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

// ---- tamper evidence (issue 14, F6) ----------------------------------------------------------

// an interrupted design directory: its ledger holds `runs` rows
std::string interrupted(const std::string& name, long runs) {
  const std::string dir = fresh_dir(name);
  auto job = DesignJob::create(dir, settings("vanilla", 600));
  EXPECT_TRUE(job.ok());
  testing::FakeEvaluator eval;
  eval.fail_after = runs;
  EXPECT_THROW((void)job->run(eval), std::runtime_error);
  return dir;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

void write_lines(const std::string& path, const std::vector<std::string>& rows) {
  std::ofstream out(path);
  for (const std::string& r : rows) out << r << "\n";
}

std::string resume_error(const std::string& dir) {
  auto job = DesignJob::resume(dir);
  if (!job) return job.error().message;
  testing::FakeEvaluator eval;
  auto r = job->run(eval);
  return r ? std::string() : r.error().message;
}

TEST(DesignJob, AnEditedScoreIsFoundAtItsLine) {
  const std::string dir = interrupted("edited_score", 40);
  auto rows = lines(slurp(dir + "/evaluations.csv"));
  ASSERT_GT(rows.size(), 10u);
  // row 7 of the file: the score (10th field) made better
  std::vector<std::string> f;
  std::string& row = rows[6];
  const size_t score_at = [&] { size_t p = 0; for (int i = 0; i < 9; ++i) p = row.find(',', p) + 1; return p; }();
  row.replace(score_at, row.find(',', score_at) - score_at, "9999");
  write_lines(dir + "/evaluations.csv", rows);
  const std::string m = resume_error(dir);
  EXPECT_NE(m.find("evaluations.csv:7: the row's check does not follow"), std::string::npos) << m;
}

TEST(DesignJob, ARemovedRowIsFoundAtTheRowAfterIt) {
  const std::string dir = interrupted("removed_row", 40);
  auto rows = lines(slurp(dir + "/evaluations.csv"));
  rows.erase(rows.begin() + 4);
  write_lines(dir + "/evaluations.csv", rows);
  EXPECT_NE(resume_error(dir).find("evaluations.csv:5: the row's check"), std::string::npos);
}

TEST(DesignJob, SettingsEditedAfterTheStartAreFoundAtTheFirstRow) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"\"seed\": 11", "\"seed\": 12"}, {"\"budget\": 600", "\"budget\": 900"}, {"\"id\": \"T\"", "\"id\": \"U\""}}) {
    const std::string dir = interrupted("edited_settings", 40);
    std::string settings_text = slurp(dir + "/settings.json");
    const size_t at = settings_text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " in " << settings_text;
    settings_text.replace(at, from.size(), to);
    std::ofstream(dir + "/settings.json") << settings_text;
    EXPECT_NE(resume_error(dir).find("evaluations.csv:2: the row's check"), std::string::npos) << to;
  }
}

TEST(DesignJob, AnotherEngineVersionIsRefused) {
  const std::string dir = interrupted("other_version", 40);
  std::string text = slurp(dir + "/settings.json");
  const std::string ours = "\"version\": \"" + std::string(kAutomodeVersion) + "\"";
  text.replace(text.find(ours), ours.size(), "\"version\": \"0.0.1\"");
  std::ofstream(dir + "/settings.json") << text;
  EXPECT_NE(resume_error(dir).find("started by automode 0.0.1, this is " + std::string(kAutomodeVersion)), std::string::npos);
}

TEST(DesignJob, ResumedRowsGoOnCountingAndTheResultIsVerified) {
  const std::string dir = interrupted("counting", 40);
  auto job = DesignJob::resume(dir);
  ASSERT_TRUE(job.ok()) << job.error().message;
  testing::FakeEvaluator eval;
  ASSERT_TRUE(job->run(eval).ok());
  const auto rows = lines(slurp(dir + "/evaluations.csv"));
  for (size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i].substr(0, rows[i].find(',')), std::to_string(i)) << i;
  // finished: resuming checks design.json against the ledger
  EXPECT_TRUE(DesignJob::resume(dir).ok());
  std::string design = slurp(dir + "/design.json");
  const size_t fsm = design.find("\"fsm\": \"");
  ASSERT_NE(fsm, std::string::npos);
  design.insert(fsm + 8, "--nstates 1 --s0 0 ");  // a forged best design
  std::ofstream(dir + "/design.json") << design;
  auto forged = DesignJob::resume(dir);
  ASSERT_FALSE(forged.ok());
  EXPECT_NE(forged.error().message.find("design.json: not the result of this directory's settings"), std::string::npos)
      << forged.error().message;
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
