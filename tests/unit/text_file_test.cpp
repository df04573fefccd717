// read_text_file (include/auvplan/io/text_file.hpp): the bytes of a file, or an error that says
// whether the path is absent or a directory (an ifstream opens a directory on Linux and reads
// nothing, which the scenario parser then called "not valid JSON").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "auvplan/io/text_file.hpp"

namespace auvplan {
namespace {

namespace fs = std::filesystem;

TEST(TextFile, ReadsTheBytesAndNamesAbsentPathsAndDirectories) {
  const fs::path dir = fs::temp_directory_path() / ("auvplan-text-file-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "folder");
  const std::string bytes = std::string("{\"a\": 1}\n") + '\0' + "tail";
  std::ofstream(dir / "file.json", std::ios::binary) << bytes;
  std::ofstream(dir / "empty.json", std::ios::binary).close();

  const auto read = read_text_file((dir / "file.json").string(), "scenario file");
  ASSERT_TRUE(read) << read.error().describe();
  EXPECT_EQ(*read, bytes);  // every byte, the NUL included
  const auto empty = read_text_file((dir / "empty.json").string(), "scenario file");
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->empty());

  const auto absent = read_text_file((dir / "absent.json").string(), "route file");
  ASSERT_FALSE(absent);
  EXPECT_EQ(absent.error().code, ErrorCode::file_not_found);
  EXPECT_EQ(absent.error().source, (dir / "absent.json").string());
  EXPECT_EQ(absent.error().message, "route file not found");

  const auto folder = read_text_file((dir / "folder").string(), "sweep file");
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().code, ErrorCode::file_unreadable);
  EXPECT_EQ(folder.error().message, "is a directory, not a sweep file");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvplan
