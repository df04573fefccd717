#include "io/classic_header_check.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace auvplan::io::detail {

namespace {

constexpr std::uint32_t kTagDimension = 0x0A;
constexpr std::uint32_t kTagVariable = 0x0B;
constexpr std::uint32_t kTagAttribute = 0x0C;
constexpr std::uint64_t kStreaming = 0xFFFFFFFFu;

// Big-endian cursor over the header bytes; every read reports running past the end.
class Cursor {
 public:
  Cursor(const std::vector<unsigned char>& bytes, int version) : bytes_(bytes), version_(version) {}
  bool ok() const noexcept { return ok_; }
  std::uint64_t u32() { return fixed(4); }
  std::uint64_t u64() { return fixed(8); }
  // NON_NEG: 8 bytes in CDF-5, else 4.
  std::uint64_t count() { return version_ == 5 ? u64() : u32(); }
  // OFFSET: 4 bytes in CDF-1, else 8.
  std::uint64_t offset() { return version_ == 1 ? u32() : u64(); }
  void skip(std::uint64_t n) {
    const std::uint64_t padded = (n + 3u) & ~std::uint64_t{3};
    if (padded > bytes_.size() - pos_) {
      ok_ = false;
      pos_ = bytes_.size();
      return;
    }
    pos_ += static_cast<std::size_t>(padded);
  }
  // Names longer than NC_MAX_NAME (256) are invalid, and netCDF-C 4.9's nc_inq_dim/nc_inq_var
  // copy them unchecked into the caller's NC_MAX_NAME + 1 buffer (a stack overflow found by
  // fuzz/netcdf_reader_fuzz.cpp; regression fuzz/regressions/netcdf_reader/dimension_name_too_long.nc):
  // the header check, which runs before nc_open, refuses them.
  [[nodiscard]] bool name_too_long() const noexcept { return name_too_long_; }
  std::uint64_t name_length() {
    const std::uint64_t n = count();
    if (n > kMaxName) {
      name_too_long_ = true;
      ok_ = false;
    }
    return n;
  }
  void skip_name() { skip(name_length()); }
  std::string name() {
    const std::uint64_t n = name_length();
    if (!ok_ || n > bytes_.size() - pos_) {
      ok_ = false;
      return {};
    }
    std::string text(reinterpret_cast<const char*>(bytes_.data() + pos_), static_cast<std::size_t>(n));
    skip(n);
    return text;
  }

 private:
  std::uint64_t fixed(std::size_t n) {
    if (!ok_ || bytes_.size() - pos_ < n) {
      ok_ = false;
      return 0;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v = (v << 8) | bytes_[pos_ + i];
    pos_ += n;
    return v;
  }

  const std::vector<unsigned char>& bytes_;
  int version_;
  std::size_t pos_ = 4;
  bool ok_ = true;
  bool name_too_long_ = false;
  static constexpr std::uint64_t kMaxName = 256;  // NC_MAX_NAME
};

std::uint64_t type_size(std::uint64_t nc_type) {
  switch (nc_type) {
    case 1: case 2: case 7: return 1;   // byte, char, ubyte
    case 3: case 8: return 2;           // short, ushort
    case 4: case 5: case 9: return 4;   // int, float, uint
    case 6: case 10: case 11: return 8; // double, int64, uint64
    default: return 0;
  }
}

// The external types a netCDF-3 file of this version can hold (CDF-1/2: byte..double; CDF-5 also
// ubyte..uint64). netCDF-C 4.9 gives any other type a size of 0 and then divides by it
// (NC_check_vlen: SIGFPE inside nc_open, docs/fuzzing.md N7).
bool valid_type(std::uint64_t nc_type, int version) { return nc_type >= 1 && nc_type <= (version == 5 ? 11u : 6u); }

const char* expected_types(int version) {
  return version == 5 ? "1-11: byte, char, short, int, float, double, ubyte, ushort, uint, int64, uint64"
                      : "1-6: byte, char, short, int, float, double";
}

}  // namespace

namespace {

Expected<void> check_header(const std::vector<unsigned char>& bytes, int version, std::uintmax_t file_size,
                            const std::string& path) {
  Cursor c(bytes, version);
  auto truncated_header = [&] {
    if (c.name_too_long()) {
      return fail(ErrorCode::file_format, "a name in the netCDF-3 header is longer than 256 bytes (NC_MAX_NAME)",
                  path, "name");
    }
    return fail(ErrorCode::file_format,
                "the netCDF-3 header ends before its end (the file is truncated or corrupt)", path, "header");
  };
  const std::uint64_t numrecs = c.count();
  // Dimensions: lengths; the record dimension has length 0.
  std::vector<std::uint64_t> dim_length;
  std::optional<std::size_t> record_dim;
  auto list = [&](std::uint32_t expected_tag) -> std::optional<std::uint64_t> {
    const std::uint64_t tag = c.u32();
    const std::uint64_t n = c.count();
    if (tag == 0 && n == 0) return 0;
    if (tag != expected_tag) return std::nullopt;
    return n;
  };
  std::string type_problem;  // set by skip_attributes for an attribute of an impossible type
  auto skip_attributes = [&]() -> bool {
    const auto n = list(kTagAttribute);
    if (!n) return false;
    for (std::uint64_t a = 0; a < *n && c.ok(); ++a) {
      const std::string attribute = c.name();
      const std::uint64_t type = c.u32();
      if (c.ok() && !valid_type(type, version)) {
        type_problem = "attribute " + attribute + " has type " + std::to_string(type) +
                       ", which a netCDF-3 file cannot hold (expected " + expected_types(version) + ")";
        return false;
      }
      const std::uint64_t count = c.count();
      c.skip(count * type_size(type));
    }
    return c.ok();
  };
  const auto ndims = list(kTagDimension);
  if (!ndims || !c.ok()) return truncated_header();
  for (std::uint64_t d = 0; d < *ndims && c.ok(); ++d) {
    c.skip_name();
    const std::uint64_t len = c.count();
    if (len == 0) record_dim = static_cast<std::size_t>(d);
    dim_length.push_back(len);
  }
  const auto bad_type = [&] { return fail(ErrorCode::file_format, type_problem, path, "type"); };
  if (!c.ok() || !skip_attributes()) return type_problem.empty() ? truncated_header() : bad_type();

  struct Var {
    std::string name;
    bool record = false;
    std::uint64_t one_record_bytes = 0;  // whole variable for fixed ones
    std::uint64_t begin = 0;
  };
  std::vector<Var> vars;
  const auto nvars = list(kTagVariable);
  if (!nvars || !c.ok()) return truncated_header();
  for (std::uint64_t v = 0; v < *nvars && c.ok(); ++v) {
    Var var;
    var.name = c.name();  // kept for the error message
    const std::uint64_t rank = c.count();
    std::uint64_t elements = 1;
    for (std::uint64_t r = 0; r < rank && c.ok(); ++r) {
      const std::uint64_t id = c.count();
      if (id >= dim_length.size()) return truncated_header();
      if (record_dim && id == *record_dim) {
        if (r == 0) var.record = true;
      } else {
        elements *= dim_length[static_cast<std::size_t>(id)];
      }
    }
    if (!skip_attributes()) return type_problem.empty() ? truncated_header() : bad_type();
    const std::uint64_t type = c.u32();
    if (c.ok() && !valid_type(type, version)) {
      return fail(ErrorCode::file_format,
                  "variable " + var.name + " has type " + std::to_string(type) +
                      ", which a netCDF-3 file cannot hold (expected " + expected_types(version) + ")",
                  path, var.name);
    }
    (void)c.count();  // vsize (may be clipped for huge variables: recomputed below)
    var.begin = c.offset();
    var.one_record_bytes = elements * type_size(type);
    vars.push_back(std::move(var));
  }
  if (!c.ok()) return truncated_header();

  // Record size: padded per-variable sizes, except a single record variable (not padded).
  std::uint64_t record_vars = 0, record_size = 0;
  for (const Var& v : vars) {
    if (!v.record) continue;
    ++record_vars;
    record_size += (v.one_record_bytes + 3u) & ~std::uint64_t{3};
  }
  if (record_vars == 1) {
    for (const Var& v : vars) {
      if (v.record) record_size = v.one_record_bytes;
    }
  }
  for (std::size_t i = 0; i < vars.size(); ++i) {
    const Var& v = vars[i];
    std::uint64_t end = v.begin + v.one_record_bytes;
    if (v.record) {
      if (numrecs == kStreaming || numrecs == 0) continue;
      end = v.begin + (numrecs - 1) * record_size + v.one_record_bytes;
    }
    if (end > file_size) {
      return fail(ErrorCode::file_format,
                  "the file is truncated: its header places the data of " + v.name + " up to byte " +
                      std::to_string(end) + " but the file has " + std::to_string(file_size) + " bytes",
                  path, v.name);
    }
  }
  return {};
}

}  // namespace

Expected<void> check_classic_file_complete(const std::string& path) {
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(path, ec);
  if (ec) return {};  // reported by the caller's open
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  in.read(reinterpret_cast<char*>(magic), 4);
  if (in.gcount() != 4 || magic[0] != 'C' || magic[1] != 'D' || magic[2] != 'F') return {};
  const int version = magic[3];
  if (version != 1 && version != 2 && version != 5) return {};
  // Headers are small (kilobytes): read 64 KiB first and more only if the parse needs it.
  std::vector<unsigned char> bytes;
  std::size_t want = 64u << 10;
  for (;;) {
    const std::size_t take = static_cast<std::size_t>(std::min<std::uintmax_t>(file_size, want));
    bytes.resize(take);
    in.clear();
    in.seekg(0);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(take));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    auto result = check_header(bytes, version, file_size, path);
    const bool may_need_more = !result && result.error().field == "header" && take < file_size && want < (64u << 20);
    if (!may_need_more) return result;
    want *= 8;
  }
}

}  // namespace auvplan::io::detail
