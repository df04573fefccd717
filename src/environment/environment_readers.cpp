// Default data readers: the NetCDF readers of src/io/ (branch netcdf), adapted to the scenario's
// source descriptions. Until those readers are merged, reading a file reports that clearly.
#include "environment_readers.hpp"

#include <cmath>

namespace auvplan::detail {

Expected<GeoCurrentData> concatenate_snapshots(std::vector<GeoCurrentData> parts) {
  if (parts.empty()) return fail(ErrorCode::invalid_data, "no current file given", "currents", "currents.files");
  GeoCurrentData out = std::move(parts.front());
  for (std::size_t p = 1; p < parts.size(); ++p) {
    GeoCurrentData& part = parts[p];
    const std::string source = part.provenance.path;
    if (part.grid.nx != out.grid.nx || part.grid.ny != out.grid.ny || part.grid.lon_deg != out.grid.lon_deg ||
        part.grid.lat_deg != out.grid.lat_deg || part.depth_m != out.depth_m) {
      return fail(ErrorCode::invalid_data, "current files must share one grid and one set of depth levels", source,
                  "currents.files[" + std::to_string(p) + "]");
    }
    if (!part.time_s.empty() && !out.time_s.empty() && !(part.time_s.front() > out.time_s.back())) {
      return fail(ErrorCode::invalid_data, "current files must be given in increasing time order", source,
                  "currents.files[" + std::to_string(p) + "]");
    }
    out.time_s.insert(out.time_s.end(), part.time_s.begin(), part.time_s.end());
    out.east_mps.insert(out.east_mps.end(), part.east_mps.begin(), part.east_mps.end());
    out.north_mps.insert(out.north_mps.end(), part.north_mps.begin(), part.north_mps.end());
    for (std::string& a : part.provenance.assumptions) out.provenance.assumptions.push_back(std::move(a));
    out.provenance.path += ", " + part.provenance.path;
  }
  return out;
}

}  // namespace auvplan::detail

namespace auvplan {

DataReaders default_data_readers() {
  DataReaders readers;
  readers.read_currents = [](const CurrentSource& source) -> Expected<GeoCurrentData> {
    return fail(ErrorCode::file_format, "NetCDF current reading is not available in this build yet",
                source.files.empty() ? std::string("currents") : source.files.front(), "currents.files");
  };
  readers.read_bathymetry = [](const BathymetrySource& source) -> Expected<GeoBathymetry> {
    return fail(ErrorCode::file_format, "NetCDF bathymetry reading is not available in this build yet", source.file,
                "bathymetry.file");
  };
  return readers;
}

}  // namespace auvplan
