#include "cli/output_directory.hpp"

#include <unistd.h>

#include "auvplan/error.hpp"
#include "auvplan/output/atomic_file.hpp"

namespace auvplan::cli {

Expected<void> prepare_output_directory(const std::filesystem::path& out) {
  if (out.empty()) return fail(ErrorCode::invalid_argument, "expected a directory path, got an empty one", "--out");
  if (auto made = ensure_directory(out); !made) return made;
  if (::access(out.c_str(), W_OK | X_OK) != 0) {
    return fail(ErrorCode::io_write_failed, "output directory is not writable", out.string());
  }
  return {};
}

std::filesystem::path directory_of_input(const std::string& input_file) {
  const std::filesystem::path parent = std::filesystem::path(input_file).parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace auvplan::cli
