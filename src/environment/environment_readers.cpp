// Default data readers: the NetCDF and MEDSLIK-II readers of src/io/, adapted to the scenario's
// source descriptions (format detection, band-by-band and level-by-level reading).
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

Expected<GeoBathymetry> bathymetry_rows(const GeoBathymetry& whole, std::size_t first, std::size_t count) {
  const std::size_t nx = whole.grid.nx, ny = whole.grid.ny;
  if (whole.grid.two_dimensional || whole.grid.lat_deg.size() != ny || whole.elevation_m.size() != nx * ny ||
      count == 0 || first >= ny || count > ny - first) {
    return fail(ErrorCode::invalid_argument,
                "rows " + std::to_string(first) + " .. " + std::to_string(first + count) +
                    " (exclusive) are outside the " + std::to_string(ny) + " rows of the grid",
                whole.provenance.path, "rows");
  }
  GeoBathymetry band;
  band.grid = whole.grid;
  band.grid.ny = count;
  const auto from = static_cast<std::ptrdiff_t>(first), to = static_cast<std::ptrdiff_t>(first + count);
  band.grid.lat_deg.assign(whole.grid.lat_deg.begin() + from, whole.grid.lat_deg.begin() + to);
  if (whole.grid.native_y_m.size() == ny) {
    band.grid.native_y_m.assign(whole.grid.native_y_m.begin() + from, whole.grid.native_y_m.begin() + to);
  }
  const auto stride = static_cast<std::ptrdiff_t>(nx);
  band.elevation_m.assign(whole.elevation_m.begin() + from * stride, whole.elevation_m.begin() + to * stride);
  band.provenance = whole.provenance;
  return band;
}

}  // namespace auvplan::detail

#if __has_include("auvplan/io/netcdf_reader.hpp")
#include <memory>

#include "auvplan/io/bathymetry_file_format.hpp"
#include "auvplan/io/medslik_bathymetry.hpp"
#include "auvplan/io/netcdf_reader.hpp"
#define AUVPLAN_HAVE_NETCDF_READERS 1
#endif

namespace auvplan {

#if defined(AUVPLAN_HAVE_NETCDF_READERS)
namespace {

// The scenario's bathymetry.format, else what the file's first bytes say.
Expected<BathymetryFileFormat> bathymetry_format_of(const ScenarioBathymetry& source) {
  if (source.format) return *source.format;
  auto detected = detect_bathymetry_file_format(source.file);
  if (!detected) {
    Error e = detected.error();
    e.field = "bathymetry.file";
    return Unexpected(std::move(e));
  }
  return detected;
}

// A dtm.bath, with a reader error that says how the format was chosen: a text file that is
// neither format would otherwise read as a broken dtm.bath only.
Expected<GeoBathymetry> read_medslik_for_scenario(const ScenarioBathymetry& source) {
  auto read = read_medslik_bathymetry(source.file);
  if (!read && !source.format && read.error().code == ErrorCode::file_format) {
    Error e = read.error();
    e.message = "not NetCDF (no CDF or HDF5 signature), so read as a MEDSLIK-II dtm.bath: " + e.message +
                " (set bathymetry.format to say which format the file is)";
    return Unexpected(std::move(e));
  }
  return read;
}

BathymetrySource netcdf_bathymetry_source(const ScenarioBathymetry& source) {
  BathymetrySource spec;
  spec.path = source.file;
  spec.variable = source.variable;
  spec.axes = source.axes;
  return spec;
}

CurrentSource netcdf_current_source(const ScenarioCurrents& source) {
  CurrentSource spec;
  spec.paths = source.files;
  spec.east_variable = source.east_variable;
  spec.north_variable = source.north_variable;
  spec.axes = source.axes;
  return spec;
}

// The readers name a named axis "axes.lon" ...; in a scenario that is "bathymetry.axes.lon".
template <class T>
Expected<T> in_scenario_section(Expected<T> read, const char* section) {
  if (!read && read.error().field.rfind("axes.", 0) == 0) {
    Error e = read.error();
    e.field = std::string(section) + "." + e.field;
    return Unexpected(std::move(e));
  }
  return read;
}

}  // namespace
#endif

DataReaders default_data_readers() {
  DataReaders readers;
#if defined(AUVPLAN_HAVE_NETCDF_READERS)
  // The whole grid is read (no cut): the builder checks that the region is covered and names the
  // file when it is not; the files of the examples are small.
  readers.read_currents = [](const ScenarioCurrents& source) -> Expected<GeoCurrentData> {
    return in_scenario_section(read_currents(netcdf_current_source(source)), "currents");
  };
  readers.read_bathymetry = [](const ScenarioBathymetry& source) -> Expected<GeoBathymetry> {
    auto format = bathymetry_format_of(source);
    if (!format) return Unexpected(format.error());
    if (*format == BathymetryFileFormat::medslik_bath) return read_medslik_for_scenario(source);
    return in_scenario_section(read_bathymetry(netcdf_bathymetry_source(source)), "bathymetry");
  };
  // Band by band: the axes once, then each band of rows (re-opening the file; the values are those
  // of the whole read, BathymetrySource::rows). A dtm.bath is text without an index: read once,
  // then served band by band from memory (MEDSLIK-II grids are small).
  readers.open_bathymetry_by_rows = [](const ScenarioBathymetry& source) -> Expected<BathymetryRowSource> {
    auto format = bathymetry_format_of(source);
    if (!format) return Unexpected(format.error());
    BathymetryRowSource rows;
    if (*format == BathymetryFileFormat::medslik_bath) {
      auto whole = read_medslik_for_scenario(source);
      if (!whole) return Unexpected(whole.error());
      auto shared = std::make_shared<const GeoBathymetry>(std::move(*whole));
      rows.axes = *shared;
      rows.axes.elevation_m.clear();
      rows.read_rows = [shared](std::size_t first, std::size_t count) -> Expected<GeoBathymetry> {
        return detail::bathymetry_rows(*shared, first, count);
      };
      return rows;
    }
    const BathymetrySource spec = netcdf_bathymetry_source(source);
    auto axes = in_scenario_section(read_bathymetry_axes(spec), "bathymetry");
    if (!axes) return Unexpected(axes.error());
    rows.axes = std::move(*axes);
    rows.read_rows = [spec](std::size_t first, std::size_t count) -> Expected<GeoBathymetry> {
      BathymetrySource band = spec;
      band.rows = BathymetrySource::RowRange{first, count};
      return in_scenario_section(read_bathymetry(band), "bathymetry");
    };
    return rows;
  };
  // Level by level: the axes once, then each slab of levels (re-opening the files; the values are
  // those of the whole read, CurrentSource::levels).
  readers.open_currents_by_level = [](const ScenarioCurrents& source) -> Expected<CurrentLevelSource> {
    const CurrentSource spec = netcdf_current_source(source);
    auto axes = in_scenario_section(read_current_axes(spec), "currents");
    if (!axes) return Unexpected(axes.error());
    CurrentLevelSource levels;
    levels.axes = std::move(*axes);
    levels.read_levels = [spec](std::size_t first, std::size_t count) -> Expected<GeoCurrentData> {
      CurrentSource slab = spec;
      slab.levels = CurrentSource::LevelRange{first, count};
      return in_scenario_section(read_currents(slab), "currents");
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
