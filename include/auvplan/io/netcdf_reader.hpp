// CF-NetCDF readers for ocean currents and gridded bathymetry (netCDF-C underneath, pimpl'd away):
// they turn a file as users have it (CMEMS, ROMS, GEBCO, ETOPO, GMT/COARDS grids) into the
// geographic contract of auvplan/environment/geo_data.hpp. The reading rules (axes, units,
// positive, fill, packing, rotation of grid-relative vectors, longitude wrap) are documented in
// docs/data.md; every assumption a reader makes is recorded in DataProvenance::assumptions.
//
// Errors (never exceptions): file_not_found, file_unreadable, file_format (not NetCDF, truncated,
// corrupt), missing_variable, unsupported_units, invalid_data (NaN coordinates, non-monotonic axes,
// mismatching files, empty cut). Each names the file (Error::source) and the variable or attribute
// (Error::field).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/geo_data.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/io/axis_variable_names.hpp"

namespace auvplan {

// A lon/lat box in degrees (WGS84). Longitudes may be given in -180..180 or 0..360; the cut data
// carry longitudes shifted by a multiple of 360 into [min_lon_deg, max_lon_deg].
struct LonLatBox {
  double min_lon_deg = 0.0;
  double max_lon_deg = 0.0;
  double min_lat_deg = 0.0;
  double max_lat_deg = 0.0;
};

// How the two velocity components relate to geography.
enum class VectorFrame {
  from_metadata,  // eastward_/northward_ standard names are geographic; x_/y_ names are rotated
  geographic,     // the components are east/north whatever the metadata says
  grid_relative,  // the components follow the grid's x/y axes: rotate to east/north
};

struct CurrentSource {
  // One or more files with the same horizontal grid and depth levels; several files are
  // concatenated along time in the order given (e.g. the 8 daily Paria files). Times must be
  // strictly increasing across the whole sequence.
  std::vector<std::string> paths;
  // The files are members of an ensemble (or otherwise alternative realisations) rather than
  // successive times: their times may repeat, and they are still concatenated along the time axis,
  // so that current_envelope_over_times spans every member. time_s is then only non-decreasing.
  bool files_are_ensemble_members = false;
  // Explicit variable names; empty = find them by standard_name (docs/data.md, "Choosing variables").
  std::string east_variable;
  std::string north_variable;
  VectorFrame vector_frame = VectorFrame::from_metadata;
  // Coordinate variables named by the caller for axes the file does not label (docs/data.md).
  // Errors about them name the field "axes.lon", "axes.lat", "axes.depth" or "axes.time".
  AxisVariableNames axes;
  // Cut to this box (nodes inside it, inclusive); nullopt = the whole grid.
  std::optional<LonLatBox> region;
  // Keep the levels down to this depth (metres, positive down): every level <= limit, plus the first
  // deeper level when the limit falls between two levels, so the limit itself is bracketed.
  std::optional<double> max_depth_m;
  // Read only the depth levels [first, first + count) of those kept (0 = the shallowest); depth_m
  // then holds those levels only. Reading a file slab by slab gives the same values as reading it
  // whole (the level-by-level build of build_environment, docs/performance-data.md).
  struct LevelRange {
    std::size_t first = 0;
    std::size_t count = 0;
  };
  std::optional<LevelRange> levels;
};

struct BathymetrySource {
  std::string path;
  // Explicit variable name; empty = find it by standard_name / known names (docs/data.md).
  std::string variable;
  // Longitude and latitude coordinate variables named by the caller (depth and time must be empty).
  AxisVariableNames axes;
  std::optional<LonLatBox> region;
  // Overrides the detected sign convention: true = the values are heights (positive up), false =
  // depths (positive down). nullopt = detect from attributes (and record how in the provenance).
  std::optional<bool> values_positive_up;
  // Read only the rows [first, first + count) of the grid (after the region cut; row j is
  // elevation_m[j * nx ..]); grid.ny and the y coordinates then describe those rows. Reading a file
  // row band by row band gives the same values as reading it whole (the band-by-band resampling of
  // build_environment, docs/performance-data.md).
  struct RowRange {
    std::size_t first = 0;
    std::size_t count = 0;
  };
  std::optional<RowRange> rows;
};

// Reads the currents; velocities in m/s east/north, NaN where the file has fill (land, seabed).
Expected<GeoCurrentData> read_currents(const CurrentSource& spec);

// Everything read_currents returns except the values (east_mps and north_mps empty): the grid,
// every kept depth level, the times, the provenance. The units are still checked.
Expected<GeoCurrentData> read_current_axes(const CurrentSource& spec);

// Reads a bathymetry / relief grid as elevation in metres positive up (NaN where missing).
Expected<GeoBathymetry> read_bathymetry(const BathymetrySource& spec);

// Everything read_bathymetry returns except the values (elevation_m empty).
Expected<GeoBathymetry> read_bathymetry_axes(const BathymetrySource& spec);

// The seabed as the paper derives it from a current file's fill mask: per column, the elevation
// of the deepest level that holds a valid current at every time, with all levels above it valid
// too (-depth_m[k]); the true seabed lies between that level and the next deeper one, so this is
// an upper bound on the seabed elevation (conservative for clearance). Columns with no valid level
// (land) are NaN. The provenance says so.
Expected<GeoBathymetry> derive_seabed_from_fill_mask(const GeoCurrentData& currents);

}  // namespace auvplan
