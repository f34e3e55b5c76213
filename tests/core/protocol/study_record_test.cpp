// runs.csv, schedule.csv and designs.csv: formats, fsync'ed appends, torn last lines, errors.
#include "core/protocol/study_record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study_fixtures.h"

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
  r.run_index = 3;
  r.seed = 123456789;
  r.score = 0.25;
  r.cost = -0.25;
  r.design_hash = design_hash("--nstates 1 --s0 0");
  r.version = "0.5.0";
  return r;
}

TEST(StudyRecord, CostsAndHash) {
  EXPECT_EQ(run_cost(3, true, {}), -3);
  EXPECT_EQ(run_cost(3, false, {}), 3);
  EXPECT_TRUE(std::isinf(run_cost(3, true, {"major_failure"})));
  EXPECT_EQ(design_hash(""), "cbf29ce484222325");  // FNV-1a 64 offset basis
  EXPECT_EQ(design_hash("a"), "af63dc4c8601ec8c");  // FNV-1a 64 of "a" (reference value)
}

TEST(StudyRecord, RowFormat) {
  RunRecord r = sample(7);
  r.flags = {"major_failure", "x"};
  r.cost = INFINITY;
  EXPECT_EQ(format_run_row(r), "7,spc,pseudo-reality,C-Human,3,123456789,0.25,inf,major_failure;x," + r.design_hash + ",0.5.0");
}

TEST(StudyRecord, AppendThenReadBackAndTornLastLineIsCut) {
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
  bool torn = false;
  auto parsed = parse_runs_csv(slurp(path), path, &torn);
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_TRUE(torn);
  ASSERT_EQ(parsed->size(), 2u);
  EXPECT_EQ((*parsed)[1].order, 2);
  EXPECT_EQ((*parsed)[1].seed, 123456789u);
  EXPECT_EQ((*parsed)[1].cost, -0.25);
  std::vector<RunRecord> existing;
  {
    auto w = RunsWriter::open(path, &existing);
    ASSERT_TRUE(w) << w.error().message;
    EXPECT_EQ(existing.size(), 2u);
    ASSERT_TRUE((*w)->append(sample(3)));
  }
  auto again = parse_runs_csv(slurp(path), path, &torn);
  ASSERT_TRUE(again);
  EXPECT_FALSE(torn);
  ASSERT_EQ(again->size(), 3u);
  EXPECT_EQ(slurp(path).substr(0, whole.size()), whole);  // the rows before the tear are untouched
  std::filesystem::remove(path);
}

TEST(StudyRecord, ATornHeaderStartsOver) {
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

TEST(StudyRecord, CorruptRowsAreErrorsNamingTheLine) {
  const std::string h = std::string(kRunsHeader) + "\n";
  auto bad = parse_runs_csv(h + "1,a,b\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message.rfind("runs.csv:2: corrupted row: expected 11 fields", 0), 0u);
  bad = parse_runs_csv(h + "x,sca,simulation,V,1,5,1,-1,,0123456789abcdef,v\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "runs.csv:2: order \"x\": expected a positive integer");
  bad = parse_runs_csv("a,b\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message.rfind("runs.csv:1: not a runs.csv", 0), 0u);
  // found by fuzz/runs_csv_fuzzer: a 20-digit seed above 2^64 was an uncaught out_of_range
  bad = parse_runs_csv(h + "1,sca,simulation,V,1,99999999999999999999,1,-1,,0123456789abcdef,v\n", "runs.csv");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("runs.csv:2: seed"), std::string::npos) << bad.error().message;
  auto max = parse_runs_csv(h + "1,sca,simulation,V,1,18446744073709551615,1,-1,,0123456789abcdef,v\n", "runs.csv");
  ASSERT_TRUE(max) << max.error().message;
  EXPECT_EQ(max->front().seed, 18446744073709551615ull);
}

TEST(StudyRecord, ScheduleRoundTrip) {
  const auto schedule = build_schedule(testing::parse_or_die(testing::table2_study()));
  const std::string text = schedule_csv(schedule);
  EXPECT_EQ(text.substr(0, text.find('\n')), kScheduleHeader);
  auto back = parse_schedule_csv(text, "schedule.csv");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->size(), schedule.size());
  EXPECT_EQ((*back)[17].method, schedule[17].method);
  EXPECT_EQ((*back)[17].seed, schedule[17].seed);
  EXPECT_EQ((*back)[17].round, schedule[17].round);
  EXPECT_FALSE(parse_schedule_csv("order\n", "s.csv"));
}

TEST(StudyRecord, DesignsRoundTripAndAnEditedRowIsRefused) {
  const std::string fsm = "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1";
  std::vector<DesignRow> rows{{"Chocolate", "sca", "chocolate", "designs/chocolate-sca/design.json", design_hash(fsm), fsm},
                              {"C-Human", "sca", "c-human", "a, b.jsonl", design_hash("x"), "x"}};
  const std::string text = designs_csv(rows);
  EXPECT_NE(text.find(",\"" + fsm + "\"\n"), std::string::npos);  // the design is always quoted
  EXPECT_NE(text.find(",\"a, b.jsonl\","), std::string::npos);
  auto back = parse_designs_csv(text, "designs.csv");
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->size(), 2u);
  EXPECT_EQ((*back)[0].design, fsm);
  EXPECT_EQ((*back)[1].source, "a, b.jsonl");
  std::string edited = text;
  edited.replace(edited.find("--s1 1"), 6, "--s1 2");
  auto refused = parse_designs_csv(edited, "designs.csv");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message.rfind("designs.csv:2: design_hash ", 0), 0u) << refused.error().message;
}

TEST(StudyRecord, CsvFields) {
  std::vector<std::string> f;
  ASSERT_TRUE(split_csv_line("a,\"b,\"\"c\"\"\",d", f));
  EXPECT_EQ(f, (std::vector<std::string>{"a", "b,\"c\"", "d"}));
  EXPECT_FALSE(split_csv_line("a,\"b", f));
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("x", true), "\"x\"");
}

}  // namespace
}  // namespace automode
