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

#if __has_include("auvplan/io/netcdf_reader.hpp")
#include "auvplan/io/netcdf_reader.hpp"
#define AUVPLAN_HAVE_NETCDF_READERS 1
#endif

namespace auvplan {

DataReaders default_data_readers() {
  DataReaders readers;
#if defined(AUVPLAN_HAVE_NETCDF_READERS)
  // The whole grid is read (no cut): the builder checks that the region is covered and names the
  // file when it is not; the files of the examples are small.
  readers.read_currents = [](const ScenarioCurrents& source) -> Expected<GeoCurrentData> {
    CurrentSource spec;
    spec.paths = source.files;
    spec.east_variable = source.east_variable;
    spec.north_variable = source.north_variable;
    return read_currents(spec);
  };
  readers.read_bathymetry = [](const ScenarioBathymetry& source) -> Expected<GeoBathymetry> {
    BathymetrySource spec;
    spec.path = source.file;
    spec.variable = source.variable;
    return read_bathymetry(spec);
  };
  // Band by band: the axes once, then each band of rows (re-opening the file; the values are those
  // of the whole read, BathymetrySource::rows).
  readers.open_bathymetry_by_rows = [](const ScenarioBathymetry& source) -> Expected<BathymetryRowSource> {
    BathymetrySource spec;
    spec.path = source.file;
    spec.variable = source.variable;
    auto axes = read_bathymetry_axes(spec);
    if (!axes) return Unexpected(axes.error());
    BathymetryRowSource rows;
    rows.axes = std::move(*axes);
    rows.read_rows = [spec](std::size_t first, std::size_t count) -> Expected<GeoBathymetry> {
      BathymetrySource band = spec;
      band.rows = BathymetrySource::RowRange{first, count};
      return read_bathymetry(band);
    };
    return rows;
  };
  // Level by level: the axes once, then each slab of levels (re-opening the files; the values are
  // those of the whole read, CurrentSource::levels).
  readers.open_currents_by_level = [](const ScenarioCurrents& source) -> Expected<CurrentLevelSource> {
    CurrentSource spec;
    spec.paths = source.files;
    spec.east_variable = source.east_variable;
    spec.north_variable = source.north_variable;
    auto axes = read_current_axes(spec);
    if (!axes) return Unexpected(axes.error());
    CurrentLevelSource levels;
    levels.axes = std::move(*axes);
    levels.read_levels = [spec](std::size_t first, std::size_t count) -> Expected<GeoCurrentData> {
      CurrentSource slab = spec;
      slab.levels = CurrentSource::LevelRange{first, count};
      return read_currents(slab);
    };
    return levels;
  };
#else
  readers.read_currents = [](const ScenarioCurrents& source) -> Expected<GeoCurrentData> {
    return fail(ErrorCode::file_format, "NetCDF current reading is not available in this build yet",
                source.files.empty() ? std::string("currents") : source.files.front(), "currents.files");
  };
  readers.read_bathymetry = [](const ScenarioBathymetry& source) -> Expected<GeoBathymetry> {
    return fail(ErrorCode::file_format, "NetCDF bathymetry reading is not available in this build yet", source.file,
                "bathymetry.file");
  };
#endif
  return readers;
}

}  // namespace auvplan
