// Triangle-mesh seabeds and structures -> the Environment's mesh (seabed_mesh.hpp;
// docs/scenarios.md "Mesh seabeds and structures").
//
// Why the border check makes "never touches the mesh" mean "never enters the solid": the solid is
// the set of points whose upward vertical ray crosses the mesh an odd number of times. Seen as a
// mod-2 chain, the mesh's boundary is the set of edges shared by an odd number of triangles. If no
// such edge lies where a route can be (the planning box's vertical column above the gridded seabed,
// if any), the parity of the ray is constant along any path there that does not touch the mesh
// (sweeping the ray along the path changes its crossing count only where it passes a mesh edge,
// by the edge's multiplicity, so by an even number). The endpoint check joins start and end to a
// point above every triangle (parity 0) by a vertical segment proven not to touch the mesh; the
// evaluator proves every leg is clear of the mesh; so the whole route has parity 0: it is water.
#include "seabed_mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <tuple>

#include "auvplan/geometry/interval.hpp"

namespace auvplan::detail {

namespace {

std::string coordinate_text(const Vec3& v) {
  std::ostringstream out;
  out.precision(10);
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

// Canonical vertex ids: vertices with bit-identical coordinates are one point of the surface
// (STL and many OBJ exports repeat a shared vertex per facet).
std::vector<std::uint32_t> weld(const std::vector<Vec3>& vertices) {
  std::vector<std::uint32_t> order(vertices.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::uint32_t i) { return std::make_tuple(vertices[i].x, vertices[i].y, vertices[i].z); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<std::uint32_t> canonical(vertices.size());
  for (std::size_t n = 0; n < order.size(); ++n) {
    canonical[order[n]] = (n > 0 && key(order[n]) == key(order[n - 1])) ? canonical[order[n - 1]] : order[n];
  }
  return canonical;
}

// True if the closed xy box of the edge misses the closed planning rectangle (so the edge does).
bool outside_rectangle(const Vec3& a, const Vec3& b, const RegionBox& r) {
  return std::max(a.x, b.x) < r.min_x_m || std::min(a.x, b.x) > r.max_x_m || std::max(a.y, b.y) < r.min_y_m ||
         std::min(a.y, b.y) > r.max_y_m;
}

// True if the edge lies strictly below the gridded seabed: over the grid, and its highest point is
// below the lowest node of every cell its xy box can meet. Node coordinates are origin + i * h in
// binary64; the index range is widened by one node on each side, which covers the rounding of the
// index computation (the triangulated surface over a cell lies between its lowest and highest node).
bool strictly_below_grid(const Vec3& a, const Vec3& b, const HeightField& grid) {
  const double x_lo = std::min(a.x, b.x), x_hi = std::max(a.x, b.x);
  const double y_lo = std::min(a.y, b.y), y_hi = std::max(a.y, b.y);
  if (!(x_lo >= grid.origin_x_m() && x_hi <= grid.max_x_m() && y_lo >= grid.origin_y_m() && y_hi <= grid.max_y_m())) {
    return false;
  }
  auto index_range = [](double lo, double hi, double origin, double spacing, std::size_t nodes) {
    const double f_lo = std::floor((lo - origin) / spacing) - 1.0;
    const double f_hi = std::ceil((hi - origin) / spacing) + 1.0;
    const double last = static_cast<double>(nodes - 1);
    return std::pair<std::size_t, std::size_t>{static_cast<std::size_t>(std::clamp(f_lo, 0.0, last)),
                                               static_cast<std::size_t>(std::clamp(f_hi, 0.0, last))};
  };
  const auto [i0, i1] = index_range(x_lo, x_hi, grid.origin_x_m(), grid.spacing_x_m(), grid.nx());
  const auto [j0, j1] = index_range(y_lo, y_hi, grid.origin_y_m(), grid.spacing_y_m(), grid.ny());
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t j = j0; j <= j1; ++j) {
    for (std::size_t i = i0; i <= i1; ++i) lowest = std::min(lowest, grid.node_elevation_m(i, j));
  }
  return std::max(a.z, b.z) < lowest;
}

}  // namespace

Expected<TriangleMesh> assemble_seabed_mesh(const std::vector<std::string>& paths, MeshCoordinates coordinates,
                                            const LocalFrame& frame, const RegionBox& region,
                                            const std::optional<HeightField>& grid, const std::string& field) {
  std::vector<Vec3> vertices;
  std::vector<TriangleIndices> triangles;
  std::vector<std::size_t> first_triangle_of_file;  // to name the file of an offending edge
  for (std::size_t f = 0; f < paths.size(); ++f) {
    const std::string file_field = paths.size() == 1 ? field : field + "[" + std::to_string(f) + "]";
    auto mesh = TriangleMesh::read_file(paths[f]);
    if (!mesh) {
      Error e = mesh.error();
      e.message = file_field + ": " + e.message;
      return Unexpected(e);
    }
    const auto base = static_cast<std::uint32_t>(vertices.size());
    first_triangle_of_file.push_back(triangles.size());
    for (std::size_t v = 0; v < mesh->vertices().size(); ++v) {
      const Vec3& p = mesh->vertices()[v];
      if (coordinates == MeshCoordinates::local) {
        vertices.push_back(p);
        continue;
      }
      if (!(p.y >= -90.0 && p.y <= 90.0 && p.x >= -540.0 && p.x <= 540.0)) {
        return fail(ErrorCode::invalid_data,
                    "vertex " + std::to_string(v) + " " + coordinate_text(p) +
                        " is not a longitude/latitude in degrees (mesh_coordinates 'geographic' expects x = lon, "
                        "y = lat, z = elevation in metres, positive up)",
                    paths[f], "vertices[" + std::to_string(v) + "]");
      }
      // Depth positive down in GeoPoint; the mesh's z is elevation positive up.
      vertices.push_back(frame.to_local(GeoPoint{p.x, p.y, -p.z}));
    }
    for (const TriangleIndices& t : mesh->triangles()) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  std::vector<Vec3> kept_vertices = vertices;  // create() takes ownership; the check reads a copy
  auto merged = TriangleMesh::create(std::move(kept_vertices), triangles);
  if (!merged) {
    Error e = merged.error();
    e.message = field + " (after conversion to the local frame): " + e.message;
    if (e.source.empty()) e.source = paths.empty() ? std::string("mesh") : paths.front();
    return Unexpected(e);
  }
  bool meets_region = false;
  const Vec3 lo = merged->bounds_min(), hi = merged->bounds_max();
  meets_region = !(hi.x < region.min_x_m || lo.x > region.max_x_m || hi.y < region.min_y_m || lo.y > region.max_y_m ||
                   hi.z < region.min_z_m || lo.z > region.max_z_m);
  if (!meets_region) {
    return fail(ErrorCode::invalid_data,
                "the mesh (bounds " + coordinate_text(lo) + " to " + coordinate_text(hi) +
                    " m in the local frame) lies entirely outside the planning box; check mesh_coordinates and the "
                    "region",
                paths.front(), field);
  }

  // Border edges: edges (of welded vertices) shared by an odd number of triangles.
  const std::vector<std::uint32_t> id = weld(vertices);
  struct Edge {
    std::uint32_t a, b;
    std::uint32_t triangle;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * triangles.size());
  for (std::uint32_t t = 0; t < triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      std::uint32_t a = id[triangles[t][k]], b = id[triangles[t][(k + 1) % 3]];
      if (a == b) continue;  // a zero-length edge is a point, it bounds nothing
      if (a > b) std::swap(a, b);
      edges.push_back({a, b, t});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& x, const Edge& y) { return std::tie(x.a, x.b, x.triangle) < std::tie(y.a, y.b, y.triangle); });
  for (std::size_t n = 0; n < edges.size();) {
    std::size_t m = n;
    while (m < edges.size() && edges[m].a == edges[n].a && edges[m].b == edges[n].b) ++m;
    if ((m - n) % 2 == 1) {
      const Vec3& a = vertices[edges[n].a];
      const Vec3& b = vertices[edges[n].b];
      if (!outside_rectangle(a, b, region) && !(grid && strictly_below_grid(a, b, *grid))) {
        const std::size_t file = static_cast<std::size_t>(
            std::upper_bound(first_triangle_of_file.begin(), first_triangle_of_file.end(), edges[n].triangle) -
            first_triangle_of_file.begin() - 1);
        const std::string file_field = paths.size() == 1 ? field : field + "[" + std::to_string(file) + "]";
        return fail(ErrorCode::invalid_data,
                    file_field + ": the mesh has a border inside the planning box (the edge " + coordinate_text(a) +
                        " - " + coordinate_text(b) + " m, local frame, of triangle " +
                        std::to_string(edges[n].triangle - first_triangle_of_file[file]) +
                        ", belongs to an odd number of triangles), so its under side is reachable around it; "
                        "expected a closed surface, a seabed surface reaching beyond the region, or a border "
                        "buried below the gridded seabed",
                    paths[file], "triangles[" + std::to_string(edges[n].triangle - first_triangle_of_file[file]) + "]");
      }
    }
    n = m;
  }
  return merged;
}

std::optional<Error> mesh_endpoint_problem(const TriangleMesh& mesh, const Vec3& p, const std::string& where,
                                           const char* field) {
  const auto at = segment_mesh_distance(mesh, Segment3{p, p});
  if (!at) return at.error();
  if (at->in_contact != Verdict::Refuted) {
    return make_error(ErrorCode::position_on_land, where + " is on the mesh seabed", "scenario", field);
  }
  const double top = std::max(mesh.bounds_max().z, p.z) + 1.0;
  const auto up = segment_mesh_distance(mesh, Segment3{p, Vec3{p.x, p.y, top}});
  if (!up) return up.error();
  if (up->in_contact == Verdict::Refuted) return std::nullopt;
  return make_error(ErrorCode::position_on_land,
                    where + " is under or inside the mesh seabed (the vertical line up from it meets the mesh)",
                    "scenario", field);
}

}  // namespace auvplan::detail
