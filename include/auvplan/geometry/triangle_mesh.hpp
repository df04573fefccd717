// TriangleMesh: a surface given as a soup of triangles (survey TINs, wrecks, structures that are
// not height fields), and the certified Euclidean distance from a segment to it.
// Implemented in geometry/triangle_mesh.cpp (construction, files, the bounding-volume tree) and
// geometry/triangle_mesh_distance.cpp (FCL seed, CGAL certification); method and proof in
// docs/numerics-mesh.md.
//
// The surface is the union of the closed triangles exactly as stored (double vertices). Triangles
// whose three vertices are collinear (zero area, duplicate vertices) are "degenerate": they are
// kept as part of the surface (a segment or a point) and certified like the others, but never
// handed to FCL.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/vec3.hpp"
#include "auvplan/geometry/verdict.hpp"

namespace auvplan {

namespace mesh_detail {
struct TriangleMeshData;  // vertices, triangles, bounding-volume tree, FCL seed model (pimpl)
}  // namespace mesh_detail

using TriangleIndices = std::array<std::uint32_t, 3>;

// Where the certified search takes its first candidate triangle from. fcl: FCL's nearest
// triangle (fast on big meshes, but FCL builds a query model per call, which allocates);
// bvh_only: our own bounding-volume traversal alone (nearer child first), which allocates nothing
// unless a triangle needs the exact (Epeck) fallback. Both give a certified enclosure; the bounds
// can differ only by which triangles are certified before pruning (both contain the distance).
enum class MeshSeed : std::uint8_t { fcl = 0, bvh_only = 1 };

// Certified Euclidean distance from a segment to a mesh.
struct MeshDistance {
  Interval distance_m;                // encloses min over the surface of the distance to the segment
  std::size_t nearest_triangle = 0;   // a triangle whose certified upper bound is distance_m.hi()
                                      // (the touching triangle when in contact)
  Verdict in_contact = Verdict::Unknown;  // Proven: the segment touches or crosses the surface
                                          // (distance_m == [0, 0]); Refuted: proven disjoint
  // Diagnostics (how the answer was obtained; not part of the enclosure):
  std::size_t triangles_certified = 0;  // triangles whose distance was enclosed (the rest were pruned)
  std::size_t exact_fallbacks = 0;      // of those, how many needed exact (Epeck) evaluation
  bool seeded_by_fcl = false;           // FCL supplied the first candidate triangle
};

class TriangleMesh {
 public:
  // Validates: at least one triangle, every vertex finite (non_finite_input) and inside the input
  // domain |x| <= 1e7 m (out_of_domain), every index < vertices.size() (invalid_argument). Errors
  // name the field ("vertices[12].y", "triangles[3][1]"). Degenerate triangles are accepted and
  // counted (degenerate_triangle_count()).
  static Expected<TriangleMesh> create(std::vector<Vec3> vertices, std::vector<TriangleIndices> triangles);

  // The triangulation of include/auvplan/geometry/height_field.hpp: node (i, j) at
  // (origin_x_m + i * spacing_x_m, origin_y_m + j * spacing_y_m, elevation_m[j * nx + i]) (each
  // coordinate computed in binary64, exact whenever the grid parameters make it representable),
  // cell (i, j) split along node(i, j)-node(i+1, j+1) into (n00, n10, n11) and (n00, n11, n01).
  // Triangle 2 * (j * (nx - 1) + i) and the next one belong to cell (i, j).
  static Expected<TriangleMesh> from_grid(double origin_x_m, double origin_y_m, double spacing_x_m,
                                          double spacing_y_m, std::size_t nx, std::size_t ny,
                                          const std::vector<double>& elevation_m);

  // Reads an OBJ, OFF, PLY or STL file (chosen by extension, case-insensitive) with CGAL's polygon
  // soup reader. Polygons with more than three vertices are fan-triangulated from their first
  // vertex (exact for convex planar polygons). Errors name the file: file_not_found,
  // file_unreadable, file_format (unknown extension, unparsable, truncated, polygons with fewer
  // than three vertices), then the checks of create() with source = the path.
  static Expected<TriangleMesh> read_file(const std::string& path);

  [[nodiscard]] const std::vector<Vec3>& vertices() const noexcept;
  [[nodiscard]] const std::vector<TriangleIndices>& triangles() const noexcept;
  [[nodiscard]] std::size_t triangle_count() const noexcept;
  [[nodiscard]] std::size_t degenerate_triangle_count() const noexcept;
  // True if the three vertices of triangle `index` are exactly collinear (decided exactly).
  [[nodiscard]] bool is_degenerate(std::size_t index) const noexcept;
  // Axis-aligned bounding box of all referenced vertices (exact: min/max of the stored doubles).
  [[nodiscard]] Vec3 bounds_min() const noexcept;
  [[nodiscard]] Vec3 bounds_max() const noexcept;

  // The distance computation reads the implementation's data (geometry/triangle_mesh_distance.cpp).
  friend Expected<MeshDistance> segment_mesh_distance(const FpEnvironmentGuard& guard, const TriangleMesh& mesh,
                                                      const Segment3& segment, MeshSeed seed);

 private:
  explicit TriangleMesh(std::shared_ptr<const mesh_detail::TriangleMeshData> data) noexcept;
  // Immutable after construction, so copies share it.
  std::shared_ptr<const mesh_detail::TriangleMeshData> data_;
};

// Both endpoints must be in the input domain (finite, |x| <= 1e7 m): non_finite_input or
// out_of_domain otherwise. Any failure of CGAL or FCL is an internal error, never an abort.
Expected<MeshDistance> segment_mesh_distance(const FpEnvironmentGuard& guard, const TriangleMesh& mesh,
                                             const Segment3& segment, MeshSeed seed);
Expected<MeshDistance> segment_mesh_distance(const FpEnvironmentGuard& guard, const TriangleMesh& mesh,
                                             const Segment3& segment);  // MeshSeed::fcl
Expected<MeshDistance> segment_mesh_distance(const TriangleMesh& mesh, const Segment3& segment);

// "A vehicle of this hull radius following the segment certainly keeps clear of the mesh":
// Proven if distance_m.lo() > hull_radius_m, Refuted if distance_m.hi() <= hull_radius_m (or in
// contact), Unknown otherwise. A negative or NaN radius gives Unknown.
Verdict certainly_clear_of_mesh(const MeshDistance& distance, double hull_radius_m) noexcept;

}  // namespace auvplan
