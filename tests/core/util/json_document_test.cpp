#include "core/util/json_document.h"

#include <gtest/gtest.h>

namespace automode {
namespace {

std::string message(std::string_view text) {
  auto d = parse_json_document(text, "f.json");
  EXPECT_FALSE(d.ok()) << text;
  return d.ok() ? "" : d.error().message;
}

TEST(JsonDocument, ParsesAValidDocument) {
  auto d = parse_json_document(R"({"a": [1, 2.5, "x"]})", "f.json");
  ASSERT_TRUE(d.ok());
  EXPECT_EQ((*d)["a"][1], 2.5);
}

TEST(JsonDocument, SyntaxErrorNamesLineAndColumn) {
  EXPECT_EQ(message("{\n  \"a\": 1,\n  \"b\": }").rfind("f.json: line 3, column 8: malformed JSON: ", 0), 0u);
}

// issue 14 F2: a number beyond a double was an uncaught exception (SIGABRT)
TEST(JsonDocument, NumberBeyondADoubleIsAMessageWithItsPlace) {
  EXPECT_EQ(message("{\"a\": 1,\n \"duration_s\": 1e999}"),
            "f.json: line 2, column 16: number out of range: 1e999 (expected a number a double can hold)");
  EXPECT_NE(message("[-1e400]").find("number out of range: -1e400"), std::string::npos);
}

TEST(JsonDocument, LongOutOfRangeTokensAreShortened) {
  const std::string big = "1" + std::string(400, '0');
  const std::string m = message("[" + big + "]");
  EXPECT_NE(m.find("number out of range: "), std::string::npos);
  EXPECT_LT(m.size(), 160u) << m;
}

TEST(JsonDocument, EmptyAndTruncatedInputsAreMalformed) {
  EXPECT_NE(message("").find("malformed JSON"), std::string::npos);
  EXPECT_NE(message("{\"a\": [1, 2").find("malformed JSON"), std::string::npos);
}

// issue 14 F1: 100 000 levels parsed, then dumped into an error message, overflowed the stack
TEST(JsonDocument, DeepNestingIsRefusedWithItsPlace) {
  const int deep = 100000;
  const std::string arrays = "{\"a\":\n" + std::string(deep, '[') + std::string(deep, ']') + "}";
  EXPECT_EQ(message(arrays), "f.json: line 2, column " + std::to_string(kMaxJsonDepth) +
                                 ": nested deeper than 256 levels (expected at most 256 arrays and objects inside each other)");
  std::string objects;
  for (int i = 0; i < deep; ++i) objects += "{\"k\":";
  objects += "1" + std::string(deep, '}');
  EXPECT_NE(message(objects).find("nested deeper than 256 levels"), std::string::npos);
  EXPECT_TRUE(parse_json_or_discarded(arrays).is_discarded());
}

TEST(JsonDocument, NestingUpToTheLimitAndBracketsInStringsAreAccepted) {
  const std::string at_limit = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(parse_json_document(at_limit, "f.json").ok());
  const std::string brackets = "{\"a\": \"" + std::string(1000, '[') + "\\\"{{{\"}";
  auto d = parse_json_document(brackets, "f.json");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ((*d)["a"].get<std::string>().size(), 1004u);
}

TEST(JsonDocument, OrDiscardedRefusesWhatTheDocumentParserRefuses) {
  EXPECT_TRUE(parse_json_or_discarded("{\"a\": 1e999}").is_discarded());
  EXPECT_TRUE(parse_json_or_discarded("{\"a\": ").is_discarded());
  EXPECT_EQ(parse_json_or_discarded("{\"a\": [1]}")["a"][0], 1);
}

TEST(JsonDocument, ValueOrFallsBackOnAFieldOfAnotherKind) {
  const nlohmann::json j = nlohmann::json::parse(R"({"name": 5, "on": true, "n": 3})");
  EXPECT_EQ(json_value_or(j, "name", "none"), "none");  // nlohmann's value() throws type_error here
  EXPECT_EQ(json_value_or(j, "missing", "none"), "none");
  EXPECT_TRUE(json_value_or(j, "on", false));
  EXPECT_EQ(json_value_or(j, "n", 0), 3);
  EXPECT_EQ(json_value_or(nlohmann::json::array(), "n", 0), 0);
}

}  // namespace
}  // namespace automode
