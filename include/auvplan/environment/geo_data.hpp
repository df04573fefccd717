// Geographic data as read from files, before it is put into the local frame: the contract between
// the NetCDF readers (src/io/) and the environment builder (src/environment/).
//
// Conventions: longitude and latitude in degrees (WGS84), depth in metres positive DOWN, elevation
// in metres positive UP, velocities in m/s (eastward, northward after any grid rotation), time in
// seconds since 1970-01-01T00:00:00Z. Missing values (land, under the seabed, _FillValue,
// missing_value) are NaN.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "auvplan/config.hpp"

namespace auvplan {

// Where each value came from and which assumptions the reader made, carried into result
// provenance (e.g. "depth axis has no units attribute: assumed metres, positive down").
struct DataProvenance {
  std::string path;
  std::string variable;
  std::vector<std::string> assumptions;
};

// Horizontal positions of a grid: either 1-D axes (lon[i], lat[j]) or 2-D fields (lon[j*nx+i]),
// as in CF. For 1-D axes `lon_deg.size() == nx` and `lat_deg.size() == ny`; for 2-D both have nx*ny
// entries. `projected` grids (polar stereographic, ...) also keep their native x/y and a PROJ
// definition.
struct GeoHorizontalGrid {
  std::size_t nx = 0;
  std::size_t ny = 0;
  bool two_dimensional = false;
  std::vector<double> lon_deg;
  std::vector<double> lat_deg;
  std::string proj_definition;     // empty for plain lon/lat grids
  std::vector<double> native_x_m;  // projected grids only (size nx), else empty
  std::vector<double> native_y_m;  // projected grids only (size ny), else empty
};

// Currents on (time, depth, y, x), row-major with x fastest: index ((t*nz + k)*ny + j)*nx + i.
struct GeoCurrentData {
  GeoHorizontalGrid grid;
  std::vector<double> depth_m;   // nz levels, positive down, increasing
  std::vector<double> time_s;    // nt times (one element for a steady file)
  bool has_time_axis = true;     // false: the file has no time axis and time_s = {0} stands for "steady"
  std::vector<double> east_mps;  // NaN where missing
  std::vector<double> north_mps; // NaN where missing
  DataProvenance provenance;
};

// Seabed on (y, x): elevation positive up (negative below sea level), NaN where missing.
struct GeoBathymetry {
  GeoHorizontalGrid grid;
  std::vector<double> elevation_m;
  DataProvenance provenance;
};

}  // namespace auvplan
