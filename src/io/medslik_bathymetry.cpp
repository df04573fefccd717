#include "auvplan/io/medslik_bathymetry.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

Expected<GeoBathymetry> read_medslik_bathymetry(const std::string& path) {
  const FpEnvironmentGuard fp_guard;  // decimal parsing rounds in the current mode: round to nearest
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return fail(ErrorCode::file_not_found, "no such file (expected a MEDSLIK-II bathymetry file)", path);
  }
  std::ifstream in(path);
  if (!in) return fail(ErrorCode::file_unreadable, "exists but cannot be opened for reading", path);
  std::string comment, line;
  std::getline(in, comment);
  // The comment goes into the provenance (and result.json): printable ASCII only, at most 80 bytes.
  comment = comment.substr(0, 80);
  for (char& c : comment) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = ' ';
  }
  double lon0 = 0, lon1 = 0, lat0 = 0, lat1 = 0;
  if (!std::getline(in, line) || !(std::istringstream(line) >> lon0 >> lon1 >> lat0 >> lat1) || !(lon0 < lon1) ||
      !(lat0 < lat1) || !std::isfinite(lon0) || !std::isfinite(lon1) || lat0 < -90.0 || lat1 > 90.0) {
    return fail(ErrorCode::file_format,
                "line 2 must hold lon_min lon_max lat_min lat_max (degrees, finite, min < max, latitudes within "
                "[-90, 90])",
                path, "line 2");
  }
  long nx = 0, ny = 0;
  if (!std::getline(in, line) || !(std::istringstream(line) >> nx >> ny) || nx < 2 || ny < 2 || nx > 100000 ||
      ny > 100000) {
    return fail(ErrorCode::file_format, "line 3 must hold the node counts nx ny (each 2 .. 100000)", path, "line 3");
  }
  // Every node takes at least two bytes (a digit and a line end): a header promising more nodes
  // than the file can hold is refused before anything is allocated (100000 x 100000 would be 80 GB).
  const auto file_bytes = std::filesystem::file_size(path, ec);
  if (!ec && static_cast<double>(nx) * static_cast<double>(ny) * 2.0 > static_cast<double>(file_bytes)) {
    return fail(ErrorCode::file_format,
                "line 3 announces " + std::to_string(nx) + " x " + std::to_string(ny) +
                    " depth values, more than the file's " + std::to_string(file_bytes) + " bytes can hold (truncated?)",
                path, "line 3");
  }
  GeoBathymetry out;
  out.grid.nx = static_cast<std::size_t>(nx);
  out.grid.ny = static_cast<std::size_t>(ny);
  for (long i = 0; i < nx; ++i) out.grid.lon_deg.push_back(lon0 + (lon1 - lon0) * static_cast<double>(i) / static_cast<double>(nx - 1));
  for (long j = 0; j < ny; ++j) out.grid.lat_deg.push_back(lat0 + (lat1 - lat0) * static_cast<double>(j) / static_cast<double>(ny - 1));
  out.elevation_m.assign(out.grid.nx * out.grid.ny, std::numeric_limits<double>::quiet_NaN());
  const std::size_t total = out.grid.nx * out.grid.ny;
  std::size_t land = 0;
  for (std::size_t n = 0; n < total; ++n) {
    const std::string where = "line " + std::to_string(n + 4);
    if (!std::getline(in, line)) {
      return fail(ErrorCode::file_format,
                  "file ends after " + std::to_string(n) + " of " + std::to_string(total) + " depth values (truncated?)",
                  path, where);
    }
    std::istringstream s(line);
    double depth = 0;
    std::string rest;
    if (!(s >> depth) || (s >> rest) || !std::isfinite(depth)) {
      return fail(ErrorCode::file_format, "expected one depth value (metres, positive down; 9999 = land), got '" + line + "'",
                  path, where);
    }
    // File rows run north to south; the contract's rows run south to north.
    const std::size_t row_from_north = n / out.grid.nx, i = n % out.grid.nx;
    const std::size_t j = out.grid.ny - 1 - row_from_north;
    if (depth == 9999.0) {
      ++land;
      continue;
    }
    out.elevation_m[j * out.grid.nx + i] = -depth;
  }
  out.provenance.path = path;
  out.provenance.variable = "MEDSLIK-II depth grid (" + comment + ")";
  out.provenance.assumptions.push_back(
      "MEDSLIK-II layout: depths in metres positive down, rows north to south, 9999 = land (" + std::to_string(land) +
      " land nodes, NaN); nodes evenly spaced from the header's corners");
  return out;
}

}  // namespace auvplan
