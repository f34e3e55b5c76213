// Human design files: session records, .fsm, design.json, plain strings; each bad input named.
#include "experiments/records/design_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/fsm/reference_fsms.h"

namespace automode {
namespace {

std::string write(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "design_file_" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

const std::string kCanonical = [] {
  auto c = canonical_design_text(kF4Fsm);
  return c ? *c : std::string("?");
}();

TEST(DesignFile, SessionRecordGivesTheSubmittedFsm) {
  const std::string path = write("s.jsonl",
      "{\"type\":\"start\",\"format\":\"automode-studio-session/1\",\"task\":\"sca\",\"designer\":\"non-expert\",\"budget_s\":1800,"
      "\"version\":\"0.3.1\",\"started\":\"2026-12-17T10:00:00Z\"}\n"
      "{\"type\":\"edit\",\"t\":3,\"fsm\":\"--nstates 1 --s0 0\"}\n"
      "{\"type\":\"submit\",\"t\":1700,\"fsm\":\"" + std::string(kF4Fsm) + "\",\"over_budget\":false}\n");
  auto f = load_design_file(path);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->kind, "session");
  EXPECT_EQ(f->text, kCanonical);
  EXPECT_EQ(f->task, "sca");
  EXPECT_EQ(f->designer, "non-expert");
  EXPECT_EQ(f->elapsed_s, 1700);
  EXPECT_TRUE(f->warnings.empty());
}

TEST(DesignFile, AnUnsubmittedSessionIsRefused) {
  const std::string path = write("open.jsonl",
      "{\"type\":\"start\",\"format\":\"automode-studio-session/1\",\"task\":\"sca\",\"designer\":\"x\",\"budget_s\":60,"
      "\"version\":\"0.3.1\",\"started\":\"2026-12-17T10:00:00Z\"}\n"
      "{\"type\":\"edit\",\"t\":3,\"fsm\":\"--nstates 1 --s0 0\"}\n{\"type\":\"sub");
  auto f = load_design_file(path);
  ASSERT_FALSE(f);
  EXPECT_EQ(f.error().message, path + ": the session has no \"submit\" line: the design was never submitted (finish the session in the studio)");
  const std::string other = write("other.jsonl", "{\"type\":\"edit\"}\n");
  f = load_design_file(other);
  ASSERT_FALSE(f);
  // read by the session record's own reader (experiments/records/session_record.h)
  EXPECT_EQ(f.error().message, other + ":1: expected the \"start\" line first, found \"edit\"");
}

TEST(DesignFile, FsmFileDesignJsonAndText) {
  auto f = load_design_file(write("a.fsm", "{\"format\":\"automode-studio-fsm/1\",\"fsm\":\"" + std::string(kF4Fsm) + "\",\"layout\":null}"));
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->kind, "fsm");
  EXPECT_EQ(f->text, kCanonical);
  f = load_design_file(write("design.json", "{\"format\":\"automode-studio-design/1\",\"task\":\"aac\",\"best\":{\"fsm\":\"" +
                                                std::string(kF4Fsm) + "\"}}"));
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->kind, "design");
  EXPECT_EQ(f->task, "aac");
  EXPECT_EQ(f->text, kCanonical);
  f = load_design_file(write("plain.txt", std::string(kF4Fsm) + "\n"));
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->kind, "text");
  EXPECT_EQ(f->text, kCanonical);
  std::string weights = "weights:";
  for (int i = 0; i < 50; ++i) weights += " 0.5";
  f = load_design_file(write("w.txt", weights));
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->text.rfind("weights:0.5 0.5", 0), 0u);
}

// found by fuzz/design_file_fuzzer: nlohmann's value() threw type_error on a field of another kind.
// Since the session record has one reader, such a field is an error naming the line and the field.
TEST(DesignFile, FieldsOfTheWrongKindAreErrorsNamingLineAndField) {
  const std::string submit = "{\"type\":\"submit\",\"t\":\"late\",\"fsm\":\"" + std::string(kF4Fsm) + "\",\"over_budget\":1}\n";
  auto session = parse_design_file(
      "{\"type\":\"start\",\"format\":\"automode-studio-session/1\",\"task\":7,\"designer\":5,\"budget_s\":\"x\"}\n" + submit,
      "s.jsonl");
  ASSERT_FALSE(session.ok());
  EXPECT_EQ(session.error().message, "s.jsonl:1: expected a string \"task\"");
  const std::string start =
      "{\"type\":\"start\",\"format\":\"automode-studio-session/1\",\"task\":\"sca\",\"designer\":\"x\",\"budget_s\":60,"
      "\"version\":\"0.3.1\",\"started\":\"2026-12-17T10:00:00Z\"}\n";
  session = parse_design_file(start + submit, "s.jsonl");
  ASSERT_FALSE(session.ok());
  EXPECT_EQ(session.error().message, "s.jsonl:2: expected a number \"t\"");
  auto wrong_format = parse_design_file("{\"type\":\"start\",\"format\":1}\n" + submit, "s.jsonl");
  ASSERT_FALSE(wrong_format.ok());
  EXPECT_EQ(wrong_format.error().message, "s.jsonl:1: expected \"format\": \"automode-studio-session/1\"");
  auto design = parse_design_file("{\"format\": [1], \"best\": 3}", "design.json");
  ASSERT_FALSE(design.ok());
  EXPECT_EQ(design.error().message.rfind("design.json: ", 0), 0u);
}

TEST(DesignFile, BadInputNamesThePath) {
  auto f = load_design_file("/nonexistent/c-human-sca.jsonl");
  ASSERT_FALSE(f);
  EXPECT_EQ(f.error().message, "/nonexistent/c-human-sca.jsonl: missing design file");
  const std::string bad = write("bad.fsm", "--nstates 1 --s0 99");
  f = load_design_file(bad);
  ASSERT_FALSE(f);
  EXPECT_EQ(f.error().message.rfind(bad + ": ", 0), 0u);
  const std::string wrong = write("wrong.json", "{\"format\":\"automode-studio-task/1\"}");
  f = load_design_file(wrong);
  ASSERT_FALSE(f);
  EXPECT_EQ(f.error().message.rfind(wrong + ": format: expected", 0), 0u);
}

// issue 14 F9: a weight token came back whole, control characters and all
TEST(DesignFile, AWeightTokenInAMessageIsPrintableAndShort) {
  auto bad = canonical_design_text("weights: 0.5 \x01" + std::string(1000000, '7'));
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("weight 2 '\\x01777", 0), 0u) << bad.error().message.substr(0, 100);
  EXPECT_LT(bad.error().message.size(), 200u);
}

}  // namespace
}  // namespace automode
