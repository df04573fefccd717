// Internal: the default data readers of build_environment (NetCDF through src/io/).
#pragma once

#include "auvplan/environment/environment_builder.hpp"

namespace auvplan::detail {

// Concatenate the snapshots of several current files read one by one (same grid and depths
// required; times must increase from file to file).
Expected<GeoCurrentData> concatenate_snapshots(std::vector<GeoCurrentData> parts);

// Rows [first, first + count) of a bathymetry held in memory on a 1-D lon/lat grid, as
// BathymetrySource::rows reads them from a NetCDF file (the band-by-band build).
Expected<GeoBathymetry> bathymetry_rows(const GeoBathymetry& whole, std::size_t first, std::size_t count);

}  // namespace auvplan::detail
