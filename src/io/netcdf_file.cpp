#include "io/netcdf_file.hpp"

#include "io/classic_header_check.hpp"

#include <netcdf.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

namespace auvplan::io::detail {

const NcAttribute* NcVariable::attribute(const std::string& attr_name) const noexcept {
  for (const auto& a : attributes) {
    if (a.name == attr_name) return &a;
  }
  return nullptr;
}

std::string NcVariable::text(const std::string& attr_name) const {
  const NcAttribute* a = attribute(attr_name);
  return a == nullptr ? std::string{} : a->text;
}

std::optional<double> NcVariable::number(const std::string& attr_name) const {
  const NcAttribute* a = attribute(attr_name);
  if (a == nullptr || a->numbers.empty()) return std::nullopt;
  return a->numbers.front();
}

namespace {

// Maps a netCDF status to our error vocabulary. Positive statuses are errno values from the OS.
ErrorCode code_for_status(int status) {
  if (status == ENOENT) return ErrorCode::file_not_found;
  if (status == EACCES || status == EPERM) return ErrorCode::file_unreadable;
  if (status == NC_ENOTVAR || status == NC_ENOTATT || status == NC_EBADDIM) return ErrorCode::missing_variable;
  return ErrorCode::file_format;
}

Expected<std::vector<NcAttribute>> read_attributes(int ncid, int varid, int natts, const std::string& path,
                                                   const std::string& owner) {
  std::vector<NcAttribute> out;
  out.reserve(static_cast<std::size_t>(natts));
  for (int a = 0; a < natts; ++a) {
    char name[NC_MAX_NAME + 1] = {};
    int status = nc_inq_attname(ncid, varid, a, name);
    if (status != NC_NOERR) {
      return fail(ErrorCode::file_format, std::string("cannot read attribute name: ") + nc_strerror(status), path, owner);
    }
    NcAttribute att;
    att.name = name;
    nc_type type = 0;
    std::size_t len = 0;
    status = nc_inq_att(ncid, varid, name, &type, &len);
    if (status != NC_NOERR) {
      return fail(ErrorCode::file_format, std::string("cannot read attribute: ") + nc_strerror(status), path,
                  owner + ":" + att.name);
    }
    att.type = type;
    att.length = len;
    if (type == NC_CHAR) {
      std::string text(len, '\0');
      if (len > 0) status = nc_get_att_text(ncid, varid, name, text.data());
      // Trailing NULs are common in files written by C programs.
      while (!text.empty() && text.back() == '\0') text.pop_back();
      att.text = std::move(text);
    } else if (type == NC_STRING) {
      std::vector<char*> strings(len, nullptr);
      if (len > 0) status = nc_get_att_string(ncid, varid, name, strings.data());
      if (status == NC_NOERR) {
        for (std::size_t i = 0; i < len; ++i) {
          if (i > 0) att.text += ' ';
          if (strings[i] != nullptr) att.text += strings[i];
        }
        if (len > 0) nc_free_string(len, strings.data());
      }
    } else if (type >= NC_BYTE && type <= NC_UINT64 && type != NC_CHAR) {
      att.numbers.resize(len);
      if (len > 0) status = nc_get_att_double(ncid, varid, name, att.numbers.data());
    }
    if (status != NC_NOERR) {
      return fail(ErrorCode::file_format, std::string("cannot read attribute value: ") + nc_strerror(status), path,
                  owner + ":" + att.name);
    }
    out.push_back(std::move(att));
  }
  return out;
}

}  // namespace

Error NetcdfFile::status_error(int status, const std::string& what, const std::string& field) const {
  std::string message = what + ": " + nc_strerror(status);
  if (code_for_status(status) == ErrorCode::file_format) {
    message += " (the file is not NetCDF, or is truncated or corrupt)";
  }
  return make_error(code_for_status(status), std::move(message), path_, field);
}

Expected<NetcdfFile> NetcdfFile::open(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return fail(ErrorCode::file_not_found, "no such file (expected a NetCDF file)", path);
  }
  if (std::filesystem::is_directory(path, ec)) {
    return fail(ErrorCode::file_unreadable, "is a directory, not a NetCDF file", path);
  }
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return fail(ErrorCode::file_unreadable, "exists but cannot be opened for reading", path);
  }
  // netCDF-C reads past the end of a truncated netCDF-3 file without an error: check its size. The
  // check runs before nc_open because netCDF-C also trusts the header's list counts: a 900-byte
  // file declaring 10^9 variables kept nc_open busy for minutes (fuzz/netcdf_reader_fuzz.cpp,
  // regression fuzz/regressions/netcdf_reader/huge_variable_count.nc), while the header parse
  // stops at the end of the bytes.
  if (auto complete = check_classic_file_complete(path); !complete) return Unexpected(complete.error());
  int ncid = -1;
  const int status = nc_open(path.c_str(), NC_NOWRITE, &ncid);
  if (status != NC_NOERR) {
    std::string message = std::string("cannot open as NetCDF: ") + nc_strerror(status);
    ErrorCode code = code_for_status(status);
    if (code == ErrorCode::missing_variable) code = ErrorCode::file_format;
    if (code == ErrorCode::file_format) message += " (expected a netCDF-3 or netCDF-4 file; it is not one, or it is truncated)";
    return fail(code, std::move(message), path);
  }
  NetcdfFile file(ncid, path);
  auto loaded = file.load_metadata();
  if (!loaded) return Unexpected(loaded.error());
  return file;
}

Expected<NetcdfFile> NetcdfFile::create(const std::string& path, int cmode) {
  int ncid = -1;
  const int status = nc_create(path.c_str(), cmode, &ncid);
  if (status != NC_NOERR) {
    return fail(ErrorCode::io_write_failed, std::string("cannot create NetCDF file: ") + nc_strerror(status), path);
  }
  return NetcdfFile(ncid, path);
}

NetcdfFile::NetcdfFile(NetcdfFile&& other) noexcept
    : ncid_(std::exchange(other.ncid_, -1)),
      path_(std::move(other.path_)),
      dims_(std::move(other.dims_)),
      vars_(std::move(other.vars_)),
      globals_(std::move(other.globals_)) {}

NetcdfFile& NetcdfFile::operator=(NetcdfFile&& other) noexcept {
  if (this != &other) {
    if (ncid_ >= 0) nc_close(ncid_);
    ncid_ = std::exchange(other.ncid_, -1);
    path_ = std::move(other.path_);
    dims_ = std::move(other.dims_);
    vars_ = std::move(other.vars_);
    globals_ = std::move(other.globals_);
  }
  return *this;
}

NetcdfFile::~NetcdfFile() {
  if (ncid_ >= 0) nc_close(ncid_);
}

Expected<void> NetcdfFile::close() {
  if (ncid_ < 0) return {};
  const int status = nc_close(std::exchange(ncid_, -1));
  if (status != NC_NOERR) {
    return fail(ErrorCode::io_write_failed, std::string("cannot close NetCDF file: ") + nc_strerror(status), path_);
  }
  return {};
}

Expected<void> NetcdfFile::load_metadata() {
  int ndims = 0, nvars = 0, ngatts = 0, unlimdim = -1;
  int status = nc_inq(ncid_, &ndims, &nvars, &ngatts, &unlimdim);
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot read the file header", ""));
  // Dimension ids are 0..ndims-1 in the root group of classic files and of the netCDF-4 files we
  // read (no groups); ask the library for them to be safe.
  std::vector<int> dim_ids(static_cast<std::size_t>(ndims));
  if (ndims > 0) {
    status = nc_inq_dimids(ncid_, &ndims, dim_ids.data(), 0);
    if (status != NC_NOERR) return Unexpected(status_error(status, "cannot list dimensions", ""));
  }
  int nunlim = 0;
  std::vector<int> unlim_ids(static_cast<std::size_t>(ndims) + 1, -1);
  if (nc_inq_unlimdims(ncid_, &nunlim, unlim_ids.data()) != NC_NOERR) nunlim = 0;
  for (int id : dim_ids) {
    char name[NC_MAX_NAME + 1] = {};
    std::size_t len = 0;
    status = nc_inq_dim(ncid_, id, name, &len);
    if (status != NC_NOERR) return Unexpected(status_error(status, "cannot read a dimension", ""));
    NcDimension d;
    d.id = id;
    d.name = name;
    d.length = len;
    for (int u = 0; u < nunlim; ++u) d.unlimited = d.unlimited || unlim_ids[static_cast<std::size_t>(u)] == id;
    dims_.push_back(std::move(d));
  }
  for (int v = 0; v < nvars; ++v) {
    char name[NC_MAX_NAME + 1] = {};
    nc_type type = 0;
    int nd = 0, natts = 0;
    status = nc_inq_var(ncid_, v, name, &type, &nd, nullptr, &natts);
    if (status != NC_NOERR) return Unexpected(status_error(status, "cannot read a variable header", ""));
    NcVariable var;
    var.id = v;
    var.name = name;
    var.type = type;
    var.dim_ids.resize(static_cast<std::size_t>(nd));
    if (nd > 0) {
      status = nc_inq_vardimid(ncid_, v, var.dim_ids.data());
      if (status != NC_NOERR) return Unexpected(status_error(status, "cannot read variable dimensions", var.name));
    }
    auto atts = read_attributes(ncid_, v, natts, path_, var.name);
    if (!atts) return Unexpected(atts.error());
    var.attributes = std::move(*atts);
    vars_.push_back(std::move(var));
  }
  auto globals = read_attributes(ncid_, NC_GLOBAL, ngatts, path_, "global attributes");
  if (!globals) return Unexpected(globals.error());
  globals_ = std::move(*globals);
  return {};
}

std::string NetcdfFile::format_name() const {
  int format = 0;
  if (nc_inq_format(ncid_, &format) != NC_NOERR) return "unknown";
  switch (format) {
    case NC_FORMAT_CLASSIC: return "netCDF-3 classic";
    case NC_FORMAT_64BIT_OFFSET: return "netCDF-3 64-bit offset";
    case NC_FORMAT_CDF5: return "netCDF-3 CDF5 (64-bit data)";
    case NC_FORMAT_NETCDF4: return "netCDF-4 (HDF5)";
    case NC_FORMAT_NETCDF4_CLASSIC: return "netCDF-4 classic model (HDF5)";
    default: return "unknown";
  }
}

const NcVariable* NetcdfFile::find_variable(const std::string& name) const noexcept {
  for (const auto& v : vars_) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

const NcDimension& NetcdfFile::dimension(int dim_id) const {
  for (const auto& d : dims_) {
    if (d.id == dim_id) return d;
  }
  static const NcDimension none{};
  return none;
}

std::vector<std::string> NetcdfFile::dimension_names(const NcVariable& var) const {
  std::vector<std::string> names;
  names.reserve(var.dim_ids.size());
  for (int id : var.dim_ids) names.push_back(dimension(id).name);
  return names;
}

std::vector<std::size_t> NetcdfFile::shape(const NcVariable& var) const {
  std::vector<std::size_t> lengths;
  lengths.reserve(var.dim_ids.size());
  for (int id : var.dim_ids) lengths.push_back(dimension(id).length);
  return lengths;
}

Expected<void> NetcdfFile::read_raw(const NcVariable& var, const std::vector<std::size_t>& start,
                                    const std::vector<std::size_t>& count, double* out,
                                    const std::vector<std::ptrdiff_t>& imap) const {
  if (var.type == NC_CHAR || var.type == NC_STRING) {
    return fail(ErrorCode::invalid_data, "variable holds text, expected numbers", path_, var.name);
  }
  std::vector<std::size_t> s = start;
  std::vector<std::size_t> c = count;
  if (s.empty()) {
    s.assign(var.dim_ids.size(), 0);
    c = shape(var);
  }
  int status = NC_NOERR;
  if (imap.empty()) {
    status = nc_get_vara_double(ncid_, var.id, s.data(), c.data(), out);
  } else {
    status = nc_get_varm_double(ncid_, var.id, s.data(), c.data(), nullptr, imap.data(), out);
  }
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot read the values", var.name));
  return {};
}

Expected<std::vector<double>> NetcdfFile::read_all_raw(const NcVariable& var) const {
  std::size_t total = 1;
  for (std::size_t n : shape(var)) total *= n;
  std::vector<double> values(total);
  if (total == 0) return values;
  auto ok = read_raw(var, {}, {}, values.data());
  if (!ok) return Unexpected(ok.error());
  return values;
}

Expected<int> NetcdfFile::define_dimension(const std::string& name, std::size_t length) {
  int id = -1;
  const int status = nc_def_dim(ncid_, name.c_str(), length, &id);
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot define dimension", name));
  return id;
}

Expected<int> NetcdfFile::define_variable(const std::string& name, int type, const std::vector<int>& dim_ids) {
  int id = -1;
  const int status = nc_def_var(ncid_, name.c_str(), type, static_cast<int>(dim_ids.size()), dim_ids.data(), &id);
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot define variable", name));
  return id;
}

Expected<void> NetcdfFile::put_text_attribute(int var_id, const std::string& name, const std::string& value) {
  const int status = nc_put_att_text(ncid_, var_id, name.c_str(), value.size(), value.c_str());
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot write attribute", name));
  return {};
}

Expected<void> NetcdfFile::put_double_attribute(int var_id, const std::string& name, int type,
                                                const std::vector<double>& values) {
  const int status = nc_put_att_double(ncid_, var_id, name.c_str(), type, values.size(), values.data());
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot write attribute", name));
  return {};
}

Expected<void> NetcdfFile::end_definitions() {
  const int status = nc_enddef(ncid_);
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot leave define mode", ""));
  return {};
}

Expected<void> NetcdfFile::write_doubles(int var_id, const std::vector<std::size_t>& start,
                                         const std::vector<std::size_t>& count, const double* values) {
  const int status = nc_put_vara_double(ncid_, var_id, start.data(), count.data(), values);
  if (status != NC_NOERR) return Unexpected(status_error(status, "cannot write values", std::to_string(var_id)));
  return {};
}

}  // namespace auvplan::io::detail
