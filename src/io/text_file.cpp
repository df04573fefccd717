// Whole-file reads of the text inputs (text_file.hpp).
#include "auvplan/io/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace auvplan {

Expected<std::string> read_text_file(const std::string& path, std::string_view what) {
  const std::string kind(what);
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return fail(ErrorCode::file_not_found, kind + " not found", path);
  if (std::filesystem::is_directory(status)) {
    return fail(ErrorCode::file_unreadable, "is a directory, not a " + kind, path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::file_unreadable, "cannot open the " + kind, path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail(ErrorCode::file_unreadable, "cannot read the " + kind, path);
  return text.str();
}

}  // namespace auvplan
