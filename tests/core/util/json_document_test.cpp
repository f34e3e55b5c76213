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

}  // namespace
}  // namespace automode
