#include "auvplan/output/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

namespace auvplan {

namespace {

Unexpected write_error(const std::filesystem::path& path, const std::string& what) {
  return fail(ErrorCode::io_write_failed, what + ": " + std::strerror(errno), path.string());
}

// Keeps the temporary file's name and removes it unless released (failure paths).
class TemporaryFile {
 public:
  explicit TemporaryFile(std::string path) : path_(std::move(path)) {}
  ~TemporaryFile() {
    if (!released_) ::unlink(path_.c_str());
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  void release() { released_ = true; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool released_ = false;
};

}  // namespace

Expected<void> write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  if (path.empty() || !path.has_filename()) {
    return fail(ErrorCode::io_write_failed, "output path has no file name", path.string());
  }
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // Built with append: GCC 12 reports a false -Wrestrict on "." + std::string (GCC bug 105329).
  std::string temporary_name(".");
  temporary_name.append(path.filename().string()).append(".tmp-XXXXXX");
  std::string pattern = (directory / temporary_name).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return write_error(path, "cannot create a temporary file beside the output");
  TemporaryFile temporary(pattern);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      return write_error(path, "writing the temporary file failed");
    }
    written += static_cast<std::size_t>(n);
  }
  // Readable by others like an ordinary file (mkstemp creates it 0600).
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) {
    ::close(fd);
    return write_error(path, "flushing the temporary file failed");
  }
  if (::close(fd) != 0) return write_error(path, "closing the temporary file failed");
  if (::rename(temporary.path().c_str(), path.c_str()) != 0) {
    return write_error(path, "renaming the temporary file over the output failed");
  }
  temporary.release();
  return {};
}

Expected<void> ensure_directory(const std::filesystem::path& directory) {
  std::error_code ec;
  if (std::filesystem::exists(directory, ec)) {
    if (!std::filesystem::is_directory(directory, ec)) {
      return fail(ErrorCode::io_write_failed, "exists and is not a directory", directory.string());
    }
    return {};
  }
  std::filesystem::create_directories(directory, ec);
  if (ec) return fail(ErrorCode::io_write_failed, "cannot create the directory: " + ec.message(), directory.string());
  return {};
}

}  // namespace auvplan
