// The readers with a metadata-only mode, for describe_netcdf_file: the same rules and checks as
// read_currents / read_bathymetry, but the data values are not read (empty value vectors), so
// inspecting a global 15" GEBCO grid does not load 28 GB.
#pragma once

#include "auvplan/io/netcdf_reader.hpp"

namespace auvplan::io::detail {

Expected<GeoCurrentData> read_currents_impl(const CurrentSource& spec, bool with_values);
Expected<GeoBathymetry> read_bathymetry_impl(const BathymetrySource& spec, bool with_values);

}  // namespace auvplan::io::detail
