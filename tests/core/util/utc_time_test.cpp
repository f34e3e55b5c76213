// The wall-clock stamp of session records and study logs: ISO-8601 UTC to the second.
#include "core/util/utc_time.h"

#include <gtest/gtest.h>

#include <ctime>

namespace automode {
namespace {

TEST(UtcTime, IsIso8601UtcToTheSecondAndNow) {
  const std::time_t before = std::time(nullptr);
  const std::string s = iso8601_utc_now();
  const std::time_t after = std::time(nullptr);
  ASSERT_EQ(s.size(), 20u) << s;  // 2024-05-01T12:00:00Z
  std::tm tm{};
  const char* end = strptime(s.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm);
  ASSERT_NE(end, nullptr) << s;
  EXPECT_EQ(*end, '\0') << s;
  const std::time_t t = timegm(&tm);
  EXPECT_GE(t, before);
  EXPECT_LE(t, after);
}

}  // namespace
}  // namespace automode
