// Output files are replaced only by complete new files; failures leave what was there.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "auvplan/output/atomic_file.hpp"

namespace auvplan {
namespace {

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("auvplan_atomic_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicFile, WritesContentAndReplacesAnExistingFile) {
  const auto dir = scratch_dir("replace");
  const auto file = dir / "result.json";
  ASSERT_TRUE(write_file_atomically(file, "first").has_value());
  EXPECT_EQ(read_all(file), "first");
  ASSERT_TRUE(write_file_atomically(file, "second, longer").has_value());
  EXPECT_EQ(read_all(file), "second, longer");
  // No temporary files are left behind.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, FailureInMissingDirectoryNamesThePathAndWritesNothing) {
  const auto dir = scratch_dir("missing");
  const auto file = dir / "no_such_subdir" / "result.json";
  const auto result = write_file_atomically(file, "x");
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::io_write_failed);
  EXPECT_NE(result.error().describe().find("result.json"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(file));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, FailedRenameOverADirectoryKeepsTheDirectory) {
  const auto dir = scratch_dir("dir_target");
  const auto target = dir / "occupied";
  std::filesystem::create_directories(target / "inner");
  const auto result = write_file_atomically(target, "x");
  EXPECT_FALSE(result.has_value());
  EXPECT_TRUE(std::filesystem::is_directory(target / "inner"));
  std::filesystem::remove_all(dir);
}

TEST(AtomicFile, EnsureDirectoryRejectsAFile) {
  const auto dir = scratch_dir("ensure");
  ASSERT_TRUE(write_file_atomically(dir / "plain", "x").has_value());
  EXPECT_FALSE(ensure_directory(dir / "plain").has_value());
  EXPECT_TRUE(ensure_directory(dir / "a" / "b").has_value());
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a" / "b"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace auvplan
