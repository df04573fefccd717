// The MEDSLIK-II ASCII bathymetry format (`dtm.bath`, as shipped with the Paria case): line 1 a
// comment; line 2 "lon_min lon_max lat_min lat_max" (degrees); line 3 "nx ny"; then nx * ny
// integers, one per line, the water depth in metres positive down, 9999 on land, rows from north to
// south and each row from west to east. Read into the geographic contract (elevation positive up,
// rows south to north, land NaN). Errors name the file and the line.
#pragma once

#include <string>

#include "auvplan/config.hpp"
#include "auvplan/environment/geo_data.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

Expected<GeoBathymetry> read_medslik_bathymetry(const std::string& path);

}  // namespace auvplan
