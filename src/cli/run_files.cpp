#include "cli/run_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <system_error>

#include "auvplan/output/atomic_file.hpp"

namespace auvplan::cli {

const std::vector<std::string>& plan_output_names() {
  static const std::vector<std::string> names = {
      "result.json",   "routes.geojson", "route.gpx",    "waypoints.csv",   "route.uncertified.gpx",
      "waypoints.uncertified.csv", "certificate.json", "map.png", "route_3d.png", "pareto.png", "robustness.json"};
  return names;
}

const std::vector<std::string>& plan_figure_names() {
  static const std::vector<std::string> names = {"map.png", "route_3d.png", "pareto.png"};
  return names;
}

Expected<void> replace_all_or_none(const RunFiles& files) {
  std::vector<std::filesystem::path> staged;
  const auto remove_staged = [&staged] {
    std::error_code ignored;
    for (const std::filesystem::path& p : staged) std::filesystem::remove(p, ignored);
  };
  for (const auto& [path, content] : files) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      remove_staged();
      return fail(ErrorCode::io_write_failed, "a directory of that name is in the way", path.string());
    }
    std::string staging_name(".");
    staging_name.append(path.filename().string()).append(".staged-").append(std::to_string(::getpid()));
    const std::filesystem::path staging = path.parent_path() / staging_name;
    if (auto written = write_file_atomically(staging, content); !written) {
      remove_staged();
      return fail(ErrorCode::io_write_failed, written.error().message, path.string());
    }
    staged.push_back(staging);
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::error_code ec;
    std::filesystem::rename(staged[k], files[k].first, ec);
    if (ec) {
      remove_staged();
      return fail(ErrorCode::io_write_failed, "renaming the staged file failed: " + ec.message(),
                  files[k].first.string());
    }
  }
  return {};
}

Expected<void> remove_stale(const std::filesystem::path& folder, const std::vector<std::string>& names,
                            const std::vector<std::string>& kept) {
  for (const std::string& name : names) {
    if (std::find(kept.begin(), kept.end(), name) != kept.end()) continue;
    const std::filesystem::path path = folder / name;
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) continue;
    if (std::filesystem::is_directory(path, ec)) {
      return fail(ErrorCode::io_write_failed,
                  "a directory named like a file of an earlier run is in the way; remove it", path.string());
    }
    std::filesystem::remove(path, ec);
    if (ec) {
      return fail(ErrorCode::io_write_failed,
                  "a file of an earlier run could not be removed (" + ec.message() +
                      "); it would be taken for this run's",
                  path.string());
    }
  }
  return {};
}

void remove_if_created_and_empty(const std::filesystem::path& folder, bool created) noexcept {
  if (!created) return;
  std::error_code ec;
  if (std::filesystem::is_directory(folder, ec) && std::filesystem::is_empty(folder, ec)) {
    std::filesystem::remove(folder, ec);
  }
}

}  // namespace auvplan::cli
