// Building the evaluator's model (environment.hpp) from a Scenario: geographic data into the local
// frame (docs/scenarios.md "From data to the model", docs/frames.md).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "auvplan/config.hpp"
#include "auvplan/environment/current_grid.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/environment/geo_data.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/height_field.hpp"

namespace auvplan {

// How the interval current of a cell is made from the data (paper Eq. 1-4, docs/scenarios.md):
// index mode: the chosen snapshot's speed s and direction d give [max(0, s - phi), s + phi] and
// [d - theta, d + theta]; envelope mode: the range of speed and the smallest arc of directions over
// every snapshot, widened by phi and theta. Both through current_envelope.hpp; a node at most
// calm_speed_mps fast gets every direction.
struct CurrentUncertainty {
  double phi_mps = 0.05;
  double theta_deg = 10.0;
  CurrentTimeMode mode = CurrentTimeMode::index;
  std::size_t time_index = 0;
  double calm_speed_mps = 1e-3;
};

// Geographic bathymetry -> regular local height field over `region` with nx x ny nodes (>= 2).
// conservative_max: each node takes the maximum source value over the source cells that meet any
// local cell touching the node, so the triangulated field is never below the source's bilinear
// surface (proof in docs/scenarios.md); bilinear: interpolated at the node (not conservative).
// Missing (NaN) source nodes count as land at land_elevation_m. position_outside_data if a node
// falls outside the source grid.
Expected<std::vector<double>> resample_bathymetry(const GeoBathymetry& bathymetry, const LocalFrame& frame,
                                                  const RegionBox& region, std::size_t nx, std::size_t ny,
                                                  ResampleMode mode, double land_elevation_m);
Expected<HeightField> height_field_from_geo(const GeoBathymetry& bathymetry, const LocalFrame& frame,
                                            const RegionBox& region, std::size_t nx, std::size_t ny,
                                            ResampleMode mode, double land_elevation_m);

// A bathymetry read one band of rows at a time, so that the resampling never holds the whole
// source beside the height field it builds (build_environment with the NetCDF readers). `axes` is
// the grid without its values (elevation_m empty); read_rows(first, count) returns rows [first,
// first + count) of it: the same nx, ny = count, elevation_m of count * nx values.
struct BathymetryRowSource {
  GeoBathymetry axes;
  std::function<Expected<GeoBathymetry>(std::size_t first_row, std::size_t row_count)> read_rows;
  // Source values per read (at least one row); rows no later local row needs are dropped.
  std::size_t band_bytes = std::size_t{1} << 20;
};

// height_field_from_geo on a row source, with the same result as on the whole grid. Reads rows in
// increasing order, a band at a time, as the local rows reach them (again from a row already
// dropped only if the frame's rotation makes a later local row reach back, which costs time, not
// correctness). A band that does not match the axes is an invalid_data error naming the source; a
// source with no valid value in the rows the region needs is invalid_data.
Expected<HeightField> height_field_from_rows(const BathymetryRowSource& source, const LocalFrame& frame,
                                             const RegionBox& region, std::size_t nx, std::size_t ny,
                                             ResampleMode mode, double land_elevation_m);

// The seabed implied by a current file's fill mask (the paper's way): per column, the depth of the
// deepest level that is valid at every snapshot together with all levels above it (the shallowest
// seabed the mask allows, so conservative); NaN (land) where the top level is missing.
Expected<GeoBathymetry> bathymetry_from_fill_mask(const GeoCurrentData& currents);

// Geographic currents -> CurrentGrid on nx x ny local cells over `region` and the data's depth
// levels (cell edges halfway between levels, 0 at the top, the last level plus half the last gap
// at the bottom). A cell's box is the hull of the boxes of the source nodes whose cells meet it,
// each node's direction rotated by the frame's meridian convergence there; the nominal current is
// their mean; the cell is invalid when the source node nearest its centre is missing (NaN) or no
// node of its footprint is valid.
// The cells are stored packed (current_grid.hpp): box bounds rounded outwards to binary32.
// The source is used one slab of depth levels at a time (the part of it that holds the region), so
// the build adds the grid and about 16 MiB of temporaries to the source (docs/performance-data.md).
Expected<CurrentGrid> current_grid_from_geo(const GeoCurrentData& currents, const LocalFrame& frame,
                                            const RegionBox& region, std::size_t nx, std::size_t ny,
                                            const CurrentUncertainty& uncertainty);

// A current source read one slab of depth levels at a time, so that a build never holds the whole
// source (build_environment with the NetCDF readers). `axes` is the data without its values (grid,
// every depth level, times, provenance; east_mps and north_mps empty); read_levels(first, count)
// returns levels [first, first + count) at every time: the same grid and times, depth_m of those
// levels, values laid out as GeoCurrentData with nz = count.
struct CurrentLevelSource {
  GeoCurrentData axes;
  std::function<Expected<GeoCurrentData>(std::size_t first_level, std::size_t level_count)> read_levels;
  // Source values (both components, all times, as doubles) per read; a slab holds at least one
  // level. Fewer, larger reads cost fewer file openings; smaller ones less memory.
  std::size_t slab_bytes = std::size_t{16} << 20;
};

// current_grid_from_geo on a level source, with the same result as on the whole data. Reads every
// level exactly once, in increasing order, in slabs of at most slab_bytes (at least one level); a
// slab that does not match the axes is an invalid_data error naming the source.
Expected<CurrentGrid> current_grid_from_levels(const CurrentLevelSource& source, const LocalFrame& frame,
                                               const RegionBox& region, std::size_t nx, std::size_t ny,
                                               const CurrentUncertainty& uncertainty);

// Where data files are read; the default uses the NetCDF readers of src/io/. Tests inject their
// own to build from synthetic geographic data.
struct DataReaders {
  std::function<Expected<GeoCurrentData>(const ScenarioCurrents&)> read_currents;
  std::function<Expected<GeoBathymetry>(const ScenarioBathymetry&)> read_bathymetry;
  // Optional, preferred when set: the currents one slab of depth levels at a time, so that
  // build_environment never holds the whole source beside the grid it builds (the default NetCDF
  // readers set it; docs/performance-data.md). read_currents is then not used.
  std::function<Expected<CurrentLevelSource>(const ScenarioCurrents&)> open_currents_by_level;
  // Optional, preferred when set: the bathymetry file one band of rows at a time (read_bathymetry
  // is then not used for it).
  std::function<Expected<BathymetryRowSource>(const ScenarioBathymetry&)> open_bathymetry_by_rows;
};
DataReaders default_data_readers();

// Scenario -> Environment: frame about the origin, region box (the largest local rectangle inside
// the lon/lat box), seabed, currents, hazards, start and end, with every check of docs/scenarios.md
// "Errors" (start or end outside the data, on land, under the seabed; region outside the files;
// empty data). Both endpoints are checked and reported together.
Expected<Environment> build_environment(const Scenario& scenario);
Expected<Environment> build_environment(const Scenario& scenario, const DataReaders& readers);

}  // namespace auvplan
