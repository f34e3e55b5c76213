#include "core/util/message_text.h"

#include <gtest/gtest.h>

namespace automode {
namespace {

TEST(MessageText, ControlCharactersAndBytesThatAreNotUtf8AreWrittenAsHex) {
  EXPECT_EQ(message_excerpt("a\x01" "b\x7f"), "a\\x01b\\x7f");
  EXPECT_EQ(message_excerpt("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(message_excerpt("\xc3"), "\\xc3");                   // a sequence cut short
  EXPECT_EQ(message_excerpt("\xc0\xaf"), "\\xc0\\xaf");          // overlong
  EXPECT_EQ(message_excerpt("β=0.25 → ok"), "β=0.25 → ok");       // UTF-8 stays as it is
}

TEST(MessageText, LongTokensAreCutWithTheirSize) {
  const std::string big(10 * 1024 * 1024, '9');
  const std::string m = message_excerpt(big);
  EXPECT_EQ(m, std::string(60, '9') + "… (10485760 bytes)");
  EXPECT_EQ(message_excerpt(std::string(60, 'x')), std::string(60, 'x'));
}

}  // namespace
}  // namespace automode
