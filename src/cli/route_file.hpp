// Reading a route for `auvplan certify` and `auvplan evaluate`: a result.json of
// `auvplan plan` (its chosen route, or a given id) or {"control_points": [...]} with the full
// polygon S,S,S,F1..Fn,E,E,E, or {"free_points": [...]} with F1..Fn only.
#pragma once

#include <string>
#include <vector>

#include "auvplan/environment/local_frame.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::cli {

// The free control points F1..Fn (geographic) of the route file.
Expected<std::vector<GeoPoint>> read_route_free_points(const std::string& path, const std::string& route_id);

}  // namespace auvplan::cli
