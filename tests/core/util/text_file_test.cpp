#include "core/util/text_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace automode {
namespace {

std::filesystem::path scratch() {
  const auto dir = std::filesystem::temp_directory_path() / ("text_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(TextFile, ReadsTheWholeFileByteForByte) {
  const auto path = scratch() / "a.txt";
  const std::string bytes("line 1\r\nline 2\0tail", 19);
  std::ofstream(path, std::ios::binary) << bytes;
  auto text = read_text_file(path.string());
  ASSERT_TRUE(text.ok()) << text.error().message;
  EXPECT_EQ(*text, bytes);
}

TEST(TextFile, MissingFileGivesTheCallersMessageOrTheReason) {
  EXPECT_EQ(read_text_file("/nonexistent/x.json", "x.json: cannot open the task file").error().message,
            "x.json: cannot open the task file");
  EXPECT_EQ(read_text_file("/nonexistent/x.json").error().message, "/nonexistent/x.json: cannot open: No such file or directory");
}

// issue 14 F3: an ifstream opens a directory, and its first read threw (SIGABRT)
TEST(TextFile, DirectoryIsRefusedWithAMessage) {
  const std::string dir = scratch().string();
  auto text = read_text_file(dir, dir + ": cannot open the study file");
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error().message, dir + ": is a directory, not a file");
}

}  // namespace
}  // namespace automode
