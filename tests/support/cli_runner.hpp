// Running the built auvplan tool from the tests (AUVPLAN_CLI_PATH): a temporary directory per test,
// the command's exit code, stdout and stderr, and the shipped scenario files pointed at the shared
// data folder the build was configured with (AUVPLAN_SHARED_DATA_DIR).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace auvplan::testing::cli {

namespace fs = std::filesystem;

inline std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// A fresh directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("auvplan-cli-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Runs `auvplan ARGS` with stdout and stderr captured in files of `dir`.
inline RunResult run_cli(const std::string& args, const TempDir& dir) {
  const fs::path out = dir / "stdout.txt";
  const fs::path err = dir / "stderr.txt";
  const std::string command = quoted(AUVPLAN_CLI_PATH) + " " + args + " >" + quoted(out.string()) + " 2>" +
                              quoted(err.string()) + " </dev/null";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// The text of a shipped scenario with its data paths made absolute (the shared data folder), for
// tests that change it and write it elsewhere.
inline std::string shipped_scenario_text(const std::string& name) {
  const fs::path file = fs::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios" / (name + ".json");
  const std::string shared = fs::weakly_canonical(AUVPLAN_SHARED_DATA_DIR).string();
  std::string text = read_text(file);
  const std::string relative = "../../../shared/data";
  for (std::size_t at = text.find(relative); at != std::string::npos; at = text.find(relative, at)) {
    text.replace(at, relative.size(), shared);
    at += shared.size();
  }
  return text;
}

// A shipped scenario file (data/scenarios/NAME.json) whose "../../../shared/data" paths point at the
// configured shared data folder: the file itself when they already do, else a copy in `dir`.
inline fs::path shipped_scenario(const TempDir& dir, const std::string& name) {
  const fs::path file = fs::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios" / (name + ".json");
  if (fs::weakly_canonical(file.parent_path() / "../../../shared/data") == fs::weakly_canonical(AUVPLAN_SHARED_DATA_DIR)) {
    return file;
  }
  const fs::path copy = dir / (name + ".json");
  write_text(copy, shipped_scenario_text(name));
  return copy;
}

inline fs::path paria_scenario(const TempDir& dir) { return shipped_scenario(dir, "paria"); }


inline bool shared_data_present() { return fs::is_directory(AUVPLAN_SHARED_DATA_DIR); }

}  // namespace auvplan::testing::cli
