#include "auvplan/io/bathymetry_file_format.hpp"

#include <array>
#include <cstddef>
#include <filesystem>
#include <fstream>

namespace auvplan {

std::string_view bathymetry_file_format_name(BathymetryFileFormat format) noexcept {
  switch (format) {
    case BathymetryFileFormat::netcdf: return "netcdf";
    case BathymetryFileFormat::medslik_bath: return "medslik_bath";
  }
  return "netcdf";
}

std::optional<BathymetryFileFormat> bathymetry_file_format_from_name(std::string_view name) noexcept {
  if (name == "netcdf") return BathymetryFileFormat::netcdf;
  if (name == "medslik_bath") return BathymetryFileFormat::medslik_bath;
  return std::nullopt;
}

Expected<BathymetryFileFormat> detect_bathymetry_file_format(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) {
    return fail(ErrorCode::file_not_found, "no such file (expected a NetCDF or MEDSLIK-II bathymetry file)", path);
  }
  if (std::filesystem::is_directory(status)) {
    return fail(ErrorCode::file_unreadable, "is a directory, not a bathymetry file", path);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(ErrorCode::file_unreadable, "exists but cannot be opened for reading", path);
  std::array<unsigned char, 64> head{};
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  const auto n = static_cast<std::size_t>(in.gcount());
  const bool classic = n >= 4 && head[0] == 'C' && head[1] == 'D' && head[2] == 'F' &&
                       (head[3] == 1 || head[3] == 2 || head[3] == 5);
  const bool hdf5 = n >= 8 && head[0] == 0x89 && head[1] == 'H' && head[2] == 'D' && head[3] == 'F' &&
                    head[4] == '\r' && head[5] == '\n' && head[6] == 0x1a && head[7] == '\n';
  if (classic || hdf5) return BathymetryFileFormat::netcdf;
  // A dtm.bath is plain text: a comment line, then numbers. A control byte other than white space
  // means binary, which only the NetCDF reader may still open (and otherwise names the problem).
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = head[i];
    const bool text = c >= 0x20 || c == '\n' || c == '\r' || c == '\t';
    if (!text) return BathymetryFileFormat::netcdf;
  }
  return BathymetryFileFormat::medslik_bath;
}

}  // namespace auvplan
