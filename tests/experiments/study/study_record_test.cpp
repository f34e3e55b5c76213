// schedule.csv and designs.csv: formats, torn last lines, errors.
#include "experiments/study/study_record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study_fixtures.h"

namespace automode {
namespace {

TEST(StudyRecord, DesignHash) {
  EXPECT_EQ(design_hash(""), "cbf29ce484222325");  // FNV-1a 64 offset basis
  EXPECT_EQ(design_hash("a"), "af63dc4c8601ec8c");  // FNV-1a 64 of "a" (reference value)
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
