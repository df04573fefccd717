// Writes small synthetic NetCDF files at test time (netCDF-C through src/io's RAII wrapper), so
// that bad-input and layout tests need no committed data files.
#pragma once

#include <netcdf.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/expected.hpp"
#include "io/netcdf_file.hpp"

namespace auvplan::testing {

struct SyntheticAttribute {
  std::string name;
  std::string text;             // used when numbers is empty
  int type = NC_DOUBLE;         // type of numeric attributes
  std::vector<double> numbers;
};

struct SyntheticVariable {
  std::string name;
  int type = NC_DOUBLE;
  std::vector<std::string> dims;
  std::vector<SyntheticAttribute> attributes;
  std::vector<double> values;  // all values in C order (may be empty: left as fill)
};

struct SyntheticFile {
  std::vector<std::pair<std::string, std::size_t>> dims;
  std::vector<SyntheticVariable> variables;
  int cmode = NC_CLOBBER | NC_64BIT_OFFSET;
};

inline Expected<void> write_synthetic(const std::string& path, const SyntheticFile& spec) {
  auto created = io::detail::NetcdfFile::create(path, spec.cmode);
  if (!created) return Unexpected(created.error());
  io::detail::NetcdfFile& f = *created;
  std::vector<std::pair<std::string, int>> dim_ids;
  for (const auto& [name, len] : spec.dims) {
    auto id = f.define_dimension(name, len);
    if (!id) return Unexpected(id.error());
    dim_ids.emplace_back(name, *id);
  }
  std::vector<int> var_ids;
  for (const auto& v : spec.variables) {
    std::vector<int> ids;
    for (const auto& d : v.dims) {
      for (const auto& [n, id] : dim_ids) {
        if (n == d) ids.push_back(id);
      }
    }
    auto id = f.define_variable(v.name, v.type, ids);
    if (!id) return Unexpected(id.error());
    for (const auto& a : v.attributes) {
      auto ok = a.numbers.empty() ? f.put_text_attribute(*id, a.name, a.text)
                                  : f.put_double_attribute(*id, a.name, a.type, a.numbers);
      if (!ok) return ok;
    }
    var_ids.push_back(*id);
  }
  if (auto ok = f.end_definitions(); !ok) return ok;
  for (std::size_t k = 0; k < spec.variables.size(); ++k) {
    const auto& v = spec.variables[k];
    if (v.values.empty()) continue;
    std::vector<std::size_t> start, count;
    for (const auto& d : v.dims) {
      for (const auto& [n, len] : spec.dims) {
        if (n == d) {
          start.push_back(0);
          count.push_back(len);
        }
      }
    }
    if (auto ok = f.write_doubles(var_ids[k], start, count, v.values.data()); !ok) return ok;
  }
  return f.close();
}

// A fresh scratch directory under the system temp dir, removed by the destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("auvplan_" + tag + "_" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace auvplan::testing
