// Internal: the default data readers of build_environment (NetCDF through src/io/).
#pragma once

#include "auvplan/environment/environment_builder.hpp"

namespace auvplan::detail {

// Concatenate the snapshots of several current files read one by one (same grid and depths
// required; times must increase from file to file).
Expected<GeoCurrentData> concatenate_snapshots(std::vector<GeoCurrentData> parts);

}  // namespace auvplan::detail
