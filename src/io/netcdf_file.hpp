// NetcdfFile: a move-only RAII handle on a netCDF-C file id, with the metadata helpers the CF
// readers need. Private to src/io (and reused by tests and benchmarks to write synthetic files):
// no netCDF type leaks into a public header.
//
// Every failure is an auvplan::Error that names the file and, where there is one, the variable or
// attribute: missing file -> file_not_found, not NetCDF / truncated / corrupt -> file_format,
// permission -> file_unreadable.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/expected.hpp"

namespace auvplan::io::detail {

struct NcDimension {
  int id = -1;
  std::string name;
  std::size_t length = 0;
  bool unlimited = false;
};

struct NcAttribute {
  std::string name;
  int type = 0;                 // nc_type
  std::size_t length = 0;
  std::string text;             // NC_CHAR / NC_STRING attributes
  std::vector<double> numbers;  // numeric attributes, converted to double
};

struct NcVariable {
  int id = -1;
  std::string name;
  int type = 0;  // nc_type
  std::vector<int> dim_ids;
  std::vector<NcAttribute> attributes;

  [[nodiscard]] const NcAttribute* attribute(const std::string& attr_name) const noexcept;
  // Text of a text attribute, or empty.
  [[nodiscard]] std::string text(const std::string& attr_name) const;
  // First number of a numeric attribute.
  [[nodiscard]] std::optional<double> number(const std::string& attr_name) const;
};

class NetcdfFile {
 public:
  // Opens read-only. Checks that the path exists first, so a missing file is file_not_found.
  static Expected<NetcdfFile> open(const std::string& path);
  // Creates (clobbers) a file for writing; `cmode` is an nc_create mode (NC_CLOBBER | NC_64BIT_OFFSET...).
  static Expected<NetcdfFile> create(const std::string& path, int cmode);

  NetcdfFile(const NetcdfFile&) = delete;
  NetcdfFile& operator=(const NetcdfFile&) = delete;
  NetcdfFile(NetcdfFile&& other) noexcept;
  NetcdfFile& operator=(NetcdfFile&& other) noexcept;
  ~NetcdfFile();

  [[nodiscard]] int id() const noexcept { return ncid_; }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::vector<NcDimension>& dimensions() const noexcept { return dims_; }
  [[nodiscard]] const std::vector<NcVariable>& variables() const noexcept { return vars_; }
  [[nodiscard]] const std::vector<NcAttribute>& global_attributes() const noexcept { return globals_; }
  // "netCDF-3 classic", "netCDF-3 64-bit offset", "netCDF-4", ...
  [[nodiscard]] std::string format_name() const;

  [[nodiscard]] const NcVariable* find_variable(const std::string& name) const noexcept;
  [[nodiscard]] const NcDimension& dimension(int dim_id) const;
  // Names and lengths of a variable's dimensions, in its storage order.
  [[nodiscard]] std::vector<std::string> dimension_names(const NcVariable& var) const;
  [[nodiscard]] std::vector<std::size_t> shape(const NcVariable& var) const;

  // Raw values (no unpacking, no fill handling) converted to double. `start`/`count` select a
  // hyperslab (empty = the whole variable). `imap` (optional, in elements of `out`) places the values
  // in another memory order (nc_get_varm); `out` must be large enough.
  Expected<void> read_raw(const NcVariable& var, const std::vector<std::size_t>& start,
                          const std::vector<std::size_t>& count, double* out,
                          const std::vector<std::ptrdiff_t>& imap = {}) const;
  Expected<std::vector<double>> read_all_raw(const NcVariable& var) const;

  // An Error naming this file and `field`, for a netCDF status code.
  [[nodiscard]] Error status_error(int status, const std::string& what, const std::string& field) const;

  // Writing helpers for tests and benchmarks (synthetic files).
  Expected<int> define_dimension(const std::string& name, std::size_t length);
  Expected<int> define_variable(const std::string& name, int type, const std::vector<int>& dim_ids);
  Expected<void> put_text_attribute(int var_id, const std::string& name, const std::string& value);
  Expected<void> put_double_attribute(int var_id, const std::string& name, int type, const std::vector<double>& values);
  Expected<void> end_definitions();
  Expected<void> write_doubles(int var_id, const std::vector<std::size_t>& start,
                               const std::vector<std::size_t>& count, const double* values);
  // nc_close, reporting its status (the destructor closes silently).
  Expected<void> close();

 private:
  NetcdfFile(int ncid, std::string path) noexcept : ncid_(ncid), path_(std::move(path)) {}
  Expected<void> load_metadata();

  int ncid_ = -1;
  std::string path_;
  std::vector<NcDimension> dims_;
  std::vector<NcVariable> vars_;
  std::vector<NcAttribute> globals_;
};

}  // namespace auvplan::io::detail
