// runs.csv: its format, fsync'ed appends, torn last lines, one reader for resume and analysis, errors.
#include "experiments/study/runs_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/study/study_record.h"

namespace automode {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RunRecord sample(int order) {
  RunRecord r;
  r.order = order;
  r.task = "spc";
  r.environment = "pseudo-reality";
  r.method = "C-Human";
  r.run_index = order;  // one run per (environment, task, method, run index)
  r.seed = 123456789;
  r.score = 0.25;
  r.cost = -0.25;
  r.design_hash = design_hash("--nstates 1 --s0 0");
  r.version = "0.5.0";
  return r;
}

void spit(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

TEST(RunsCsv, Cost) {
  EXPECT_EQ(run_cost(3, Direction::Max, {}), -3);
  EXPECT_EQ(run_cost(3, Direction::Min, {}), 3);
  EXPECT_TRUE(std::isinf(run_cost(3, Direction::Max, {"major_failure"})));
}

TEST(RunsCsv, RowFormat) {
  RunRecord r = sample(7);
  r.flags = {"major_failure", "x"};
  r.cost = INFINITY;
  EXPECT_EQ(format_run_row(r), "7,spc,pseudo-reality,C-Human,7,123456789,0.25,inf,major_failure;x," + r.design_hash + ",0.5.0");
}

TEST(RunsCsv, AppendThenReadBackAndTornLastLineIsCut) {
  const std::string path = ::testing::TempDir() + "study_record_runs.csv";
  std::filesystem::remove(path);
  {
    auto w = RunsWriter::open(path);
    ASSERT_TRUE(w) << w.error().message;
    ASSERT_TRUE((*w)->append(sample(1)));
    ASSERT_TRUE((*w)->append(sample(2)));
  }
  const std::string whole = slurp(path);
  EXPECT_EQ(whole.substr(0, whole.find('\n')), kRunsHeader);
  {
    std::ofstream out(path, std::ios::app);
    out << "3,spc,simul";  // a kill in the middle of a write
  }
  auto parsed = parse_runs_csv(slurp(path), path);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_TRUE(parsed->torn);
  EXPECT_EQ(parsed->warnings, (std::vector<std::string>{path + ":4: unfinished last line left out"}));
  EXPECT_EQ(parsed->complete_bytes, whole.size());
  ASSERT_EQ(parsed->runs.size(), 2u);
  EXPECT_EQ(parsed->runs[1].order, 2);
  EXPECT_EQ(parsed->runs[1].seed, 123456789u);
  EXPECT_EQ(parsed->runs[1].cost, -0.25);
  EXPECT_EQ(parsed->runs[1].line, 3);
  std::vector<RunRecord> existing;
  {
    auto w = RunsWriter::open(path, &existing);
    ASSERT_TRUE(w) << w.error().message;
    EXPECT_EQ(existing.size(), 2u);
    ASSERT_TRUE((*w)->append(sample(3)));
  }
  auto again = parse_runs_csv(slurp(path), path);
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->torn);
  ASSERT_EQ(again->runs.size(), 3u);
  EXPECT_EQ(slurp(path).substr(0, whole.size()), whole);  // the rows before the tear are untouched
  std::filesystem::remove(path);
}

TEST(RunsCsv, ATornHeaderStartsOver) {
  const std::string path = ::testing::TempDir() + "study_record_torn_header.csv";
  {
    std::ofstream out(path);
    out << "order,ta";
  }
  {
    auto w = RunsWriter::open(path);
    ASSERT_TRUE(w) << w.error().message;
  }
  EXPECT_EQ(slurp(path), std::string(kRunsHeader) + "\n");
  std::filesystem::remove(path);
}

TEST(RunsCsv, CorruptRowsAreErrorsNamingTheLine) {
  const std::string h = std::string(kRunsHeader) + "\n";
  auto bad = parse_runs_csv(h + "1,a,b\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "runs.csv:2: 3 fields, the header has 11");
  bad = parse_runs_csv(h + "x,sca,simulation,V,1,5,1,-1,,0123456789abcdef,v\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "runs.csv:2: order: \"x\" is not a whole number ≥ 0");
  bad = parse_runs_csv("a,b\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message.rfind("runs.csv:1: header lacks the column \"order\"", 0), 0u);
  // found by fuzz/runs_csv_fuzzer: a 20-digit seed above 2^64 was an uncaught out_of_range
  bad = parse_runs_csv(h + "1,sca,simulation,V,1,99999999999999999999,1,-1,,0123456789abcdef,v\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("runs.csv:2: seed"), std::string::npos) << bad.error().message;
  auto max = parse_runs_csv(h + "1,sca,simulation,V,1,18446744073709551615,1,-1,,0123456789abcdef,v\n", "runs.csv");
  ASSERT_TRUE(max) << max.error().message;
  EXPECT_EQ(max->runs.front().seed, 18446744073709551615ull);
}

// issue 14 item 2: the runner's resume and the analysis read runs.csv through one reader, so a
// file R or pandas rewrote (columns reordered, a BOM) still reads, but is not appended to
TEST(RunsCsv, AFileAnotherProgramRewroteReadsButIsNotAppendedTo) {
  const std::string path = ::testing::TempDir() + "study_record_rewritten.csv";
  const std::string text =
      "cost,score,task,environment,method,run_index,seed,order,flags,design_hash,version,extra\n"
      "-0.25,0.25,spc,simulation,V,1,5,1,,0123456789abcdef,v,x\n";
  spit(path, text);
  auto csv = parse_runs_csv(text, path);
  ASSERT_TRUE(csv) << csv.error().message;
  EXPECT_TRUE(csv->has_header);
  EXPECT_FALSE(csv->canonical_header);
  ASSERT_EQ(csv->runs.size(), 1u);
  EXPECT_EQ(csv->runs[0].cost, -0.25);
  auto w = RunsWriter::open(path);
  ASSERT_FALSE(w);
  EXPECT_EQ(w.error().message.rfind(path + ":1: the header is not ", 0), 0u) << w.error().message;
  EXPECT_EQ(slurp(path), text);  // refused without a change
  std::filesystem::remove(path);
}

}  // namespace automode
