// SPDX-License-Identifier: BSD-3-Clause
#include "garment/atomic_file.hpp"

#include "garment/errors.hpp"
#include "test_support.hpp"

#include <algorithm>

namespace nt {
namespace {

std::vector<std::string> entries(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, WritesAndReplaces) {
  test::ScratchDir dir;
  const auto file = dir.path() / "out.txt";
  write_file_atomic(file, "first");
  EXPECT_EQ(test::read_text(file), "first");
  const std::string big(1 << 20, 'x');
  write_file_atomic(file, big);
  EXPECT_EQ(test::read_text(file), big);
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"out.txt"}));  // no temporary left
}

TEST(AtomicFile, MissingFolderNamesPathAndReason) {
  test::ScratchDir dir;
  const auto file = dir.path() / "missing" / "out.txt";
  const std::string message = test::message_of<FileError>([&] { write_file_atomic(file, "x"); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
}

TEST(AtomicFile, FailedRenameRemovesTheTemporary) {
  test::ScratchDir dir;
  const auto target = dir.path() / "taken";
  std::filesystem::create_directories(target / "child");  // a non-empty folder cannot be renamed over
  const std::string message = test::message_of<FileError>([&] { write_file_atomic(target, "x"); });
  EXPECT_NE(message.find("renaming"), std::string::npos) << message;
  EXPECT_EQ(entries(dir.path()), (std::vector<std::string>{"taken"}));
  EXPECT_TRUE(std::filesystem::is_directory(target));
}

}  // namespace
}  // namespace nt
