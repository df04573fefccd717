// The horizontal, vertical and time layout of a gridded CF variable: which of its dimensions is
// x, y, z, t; the coordinate values converted to auvplan's units; the index selection for a
// region / depth cut; and one reader that places a hyperslab of any dimension order directly in
// auvplan's (t, z, y, x) layout. Private to src/io.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/environment/geo_data.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/io/netcdf_reader.hpp"
#include "io/cf_conventions.hpp"
#include "io/netcdf_file.hpp"

namespace auvplan::io::detail {

// A contiguous piece of a source axis placed at `out_start` in the output; reversed pieces are
// read in source order and flipped after reading.
struct AxisRun {
  std::size_t source_start = 0;
  std::size_t count = 0;
  std::size_t out_start = 0;
  bool reversed = false;
};

struct AxisSelection {
  std::vector<AxisRun> runs;
  std::size_t out_length = 0;
};

// Dimension roles of one variable, and the 1-D coordinate variable of each (the dimension's own,
// or the one the caller named in AxisVariableNames; null when there is none).
struct VariableAxes {
  int x_dim = -1, y_dim = -1, z_dim = -1, t_dim = -1;  // dim ids, -1 if absent
  std::vector<int> singleton_dims;                      // size-1 dims read at index 0
  const NcVariable* x_coord = nullptr;
  const NcVariable* y_coord = nullptr;
  const NcVariable* z_coord = nullptr;
  const NcVariable* t_coord = nullptr;
  bool lon_named = false;  // x_coord / y_coord named by the caller: read as longitude / latitude
  bool lat_named = false;
};

// Horizontal grid of a variable as the file gives it.
struct HorizontalLayout {
  int x_dim = -1, y_dim = -1;
  std::size_t nx = 0, ny = 0;
  bool projected = false;      // x/y are projection coordinates
  bool two_dimensional = false;
  std::string x_name, y_name;  // coordinate variables (1-D), may be empty
  std::string lon_name, lat_name;  // 2-D lon/lat variables, may be empty
  std::vector<double> x_values;    // 1-D lon (deg) or projected x (m); empty if no coordinate
  std::vector<double> y_values;
  std::vector<double> lon2d, lat2d;  // ny*nx, source order
  std::string grid_mapping;          // name of the grid_mapping variable
  std::string proj_definition;
  std::vector<std::string> notes;    // assumptions made while reading
};

// Classifies the dimensions of `var`: first the axes `names` gives (each a 1-D variable on one of
// var's dimensions, else an error naming "axes.lon" ...), then by coordinate variables of the
// same name, then CF order.
Expected<VariableAxes> map_variable_axes(const NetcdfFile& file, const NcVariable& var,
                                         const AxisVariableNames& names = {});

// Reads the horizontal coordinates (1-D or 2-D), checking NaN and monotonicity.
Expected<HorizontalLayout> read_horizontal_layout(const NetcdfFile& file, const NcVariable& var,
                                                  const VariableAxes& axes);

// Selection of x and y for an optional region; fills the output grid (coordinates in output order).
struct HorizontalSelection {
  AxisSelection x, y;
  GeoHorizontalGrid grid;
};
Expected<HorizontalSelection> select_horizontal(const NetcdfFile& file, const HorizontalLayout& layout,
                                                const std::optional<LonLatBox>& region);

// Reads a 1-D coordinate variable as double, rejecting NaN (invalid_data naming the index).
Expected<std::vector<double>> read_coordinate(const NetcdfFile& file, const NcVariable& var);
// Strictly increasing or strictly decreasing, else invalid_data naming the first offending index.
Expected<bool> check_monotonic(const std::vector<double>& values, const std::string& path, const std::string& name);

// A whole-axis selection (optionally reversed) of length n.
AxisSelection whole_axis(std::size_t n, bool reversed);

// Reads `var` (raw values, not decoded) into `out` laid out as (t, z, y, x) with the given output
// lengths, for the selected runs. Axes a variable does not have use a selection of length 1.
// `t_out_offset` places the file's times after those of previous files.
Expected<void> read_selected(const NetcdfFile& file, const NcVariable& var, const VariableAxes& axes,
                             const AxisSelection& t_sel, const AxisSelection& z_sel, const AxisSelection& y_sel,
                             const AxisSelection& x_sel, std::size_t nt_out, std::size_t t_out_offset, double* out);

// Directions (radians, counter-clockwise from east) of the file's x and y grid axes at every
// selected node, for rotating grid-relative vectors: east = u cos(ax) + v cos(ay), north =
// u sin(ax) + v sin(ay). From an `angle` variable (ROMS convention, ay = ax + pi/2), else the grid
// mapping through PROJ, else finite differences of the 2-D lon/lat. `how` says which rule was used.
struct GridAxisAngles {
  std::vector<double> x_rad;
  std::vector<double> y_rad;
  std::string how;
};
Expected<GridAxisAngles> grid_axis_angles(const NetcdfFile& file, const HorizontalLayout& layout,
                                          const HorizontalSelection& selection);

// PROJ definition of a CF grid-mapping variable (proj4 attributes first, else built from the CF
// attributes), or empty with `note` saying why.
std::string proj_definition_of(const NcVariable& mapping, std::string& note);

}  // namespace auvplan::io::detail
