// Assembling triangle-mesh seabeds and structures into an Environment (docs/scenarios.md "Mesh
// seabeds and structures"). Internal to src/environment/.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "auvplan/environment/environment.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/error.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/height_field.hpp"
#include "auvplan/geometry/triangle_mesh.hpp"

namespace auvplan::detail {

// Reads every mesh file (OBJ, OFF, PLY, STL), puts the vertices into the local frame (as stored for
// `local`, through frame.to_local for `geographic`: x = lon deg, y = lat deg, z = elevation m up)
// and merges them into one mesh. Then checks that the mesh bounds a solid wherever a route can go:
// every edge shared by an odd number of triangles (a border of the surface) must lie outside the
// planning rectangle, or strictly inside the gridded seabed `grid` (below its lowest node under
// the edge). Errors name the file and the field (`field`, e.g. "bathymetry.file").
Expected<TriangleMesh> assemble_seabed_mesh(const std::vector<std::string>& paths, MeshCoordinates coordinates,
                                            const LocalFrame& frame, const RegionBox& region,
                                            const std::optional<HeightField>& grid, const std::string& field);

// Whether an endpoint is in the mesh's solid: the vertical segment from p up to above the mesh
// must not touch it (then p is joined to the open water above every triangle). The problem, if
// any, as an error naming `field`, with `where` describing the point.
std::optional<Error> mesh_endpoint_problem(const TriangleMesh& mesh, const Vec3& p, const std::string& where,
                                           const char* field);

}  // namespace auvplan::detail
