#include "core/util/file_write.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/util/text_file.h"

namespace automode {
namespace {

std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "file_write_" + name;
  std::filesystem::remove_all(d);
  return d;
}

TEST(FileWrite, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const std::string d = fresh_dir("replace");
  ASSERT_TRUE(ensure_directory(d).ok());
  const std::string path = d + "/out.csv";
  ASSERT_TRUE(write_file_atomically(path, "a,b\n1,2\n").ok());
  ASSERT_TRUE(write_file_atomically(path, "a\n").ok());
  EXPECT_EQ(*read_text_file(path), "a\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(d), std::filesystem::directory_iterator{}), 1);
}

TEST(FileWrite, AFailureNamesTheFileAndTheReasonAndKeepsTheOldFile) {
  const std::string d = fresh_dir("fail");
  auto missing = write_file_atomically(d + "/no/such/dir/out.csv", "x");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, d + "/no/such/dir/out.csv: cannot write: No such file or directory");
  // what is there stays when the rename fails, and no temporary is left beside it
  ASSERT_TRUE(ensure_directory(d + "/busy/inside").ok());
  auto busy = write_file_atomically(d + "/busy", "x");
  ASSERT_FALSE(busy.ok());
  EXPECT_EQ(busy.error().message.rfind(d + "/busy: cannot replace: ", 0), 0u) << busy.error().message;
  EXPECT_TRUE(std::filesystem::is_directory(d + "/busy/inside"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(d), std::filesystem::directory_iterator{}), 1);
}

TEST(FileWrite, EnsureDirectoryMakesParentsAndNamesAFileInTheWay) {
  const std::string d = fresh_dir("dirs");
  ASSERT_TRUE(ensure_directory(d + "/a/b/c").ok());
  EXPECT_TRUE(std::filesystem::is_directory(d + "/a/b/c"));
  EXPECT_TRUE(ensure_directory(d + "/a/b/c").ok());  // already there
  std::ofstream(d + "/file") << "x";
  auto blocked = ensure_directory(d + "/file/sub");
  ASSERT_FALSE(blocked.ok());
  EXPECT_EQ(blocked.error().message.rfind(d + "/file/sub: cannot create the directory: ", 0), 0u) << blocked.error().message;
}

}  // namespace
}  // namespace automode
