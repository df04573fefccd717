// TriangleMesh construction: validation, exact degeneracy screening, the bounding-volume tree of
// the pruning pass, and mesh files through CGAL's polygon soup reader (docs/numerics-mesh.md).
#include "auvplan/geometry/triangle_mesh.hpp"
#include "auvplan/geometry/fp_environment.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>
#include <string>
#include <sys/stat.h>
#include <utility>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include "off_file_check.hpp"
#include "ply_file_check.hpp"
#include "triangle_mesh_data.hpp"

namespace auvplan {

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using mesh_detail::BvhNode;
using mesh_detail::TriangleMeshData;

constexpr const char* kCreateSource = "TriangleMesh::create";
constexpr std::uint32_t kLeafSize = 4;

std::string vertex_field(std::size_t index, const char* axis) {
  return "vertices[" + std::to_string(index) + "]." + axis;
}

Expected<void> validate_vertices(const std::vector<Vec3>& vertices) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec3& v = vertices[i];
    const std::array<std::pair<double, const char*>, 3> coordinates{{{v.x, "x"}, {v.y, "y"}, {v.z, "z"}}};
    for (const auto& [value, axis] : coordinates) {
      if (!std::isfinite(value)) {
        return fail(ErrorCode::non_finite_input, "vertex coordinate is not finite (expected a finite number of metres)",
                    kCreateSource, vertex_field(i, axis));
      }
      if (std::fabs(value) > kMaxCoordinateMagnitude_m) {
        return fail(ErrorCode::out_of_domain,
                    "vertex coordinate " + std::to_string(value) + " is outside the input domain |x| <= 1e7 m",
                    kCreateSource, vertex_field(i, axis));
      }
    }
  }
  return {};
}

Expected<void> validate_triangles(const std::vector<TriangleIndices>& triangles, std::size_t vertex_count) {
  if (triangles.empty()) {
    return fail(ErrorCode::invalid_data, "a mesh needs at least one triangle", kCreateSource, "triangles");
  }
  if (triangles.size() > std::numeric_limits<std::uint32_t>::max() / 2) {
    return fail(ErrorCode::invalid_argument, "too many triangles (at most 2^31 are supported)", kCreateSource,
                "triangles");
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (triangles[t][k] >= vertex_count) {
        return fail(ErrorCode::invalid_argument,
                    "vertex index " + std::to_string(triangles[t][k]) + " is out of range (the mesh has " +
                        std::to_string(vertex_count) + " vertices)",
                    kCreateSource, "triangles[" + std::to_string(t) + "][" + std::to_string(k) + "]");
      }
    }
  }
  return {};
}

Vec3 component_min(const Vec3& a, const Vec3& b) noexcept {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
Vec3 component_max(const Vec3& a, const Vec3& b) noexcept {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

// A ball containing the box: centre any point (the rounded midpoint), radius an upper bound of
// the distance from it to the farthest corner (outward-rounded Interval arithmetic).
void set_enclosing_ball(BvhNode& node) noexcept {
  node.centre = {0.5 * node.box_min.x + 0.5 * node.box_max.x, 0.5 * node.box_min.y + 0.5 * node.box_max.y,
                 0.5 * node.box_min.z + 0.5 * node.box_max.z};
  auto half_extent = [](double lo, double mid, double hi) {
    const Interval above = Interval(hi) - Interval(mid);
    const Interval below = Interval(mid) - Interval(lo);
    return Interval(0.0, std::max(above.hi(), below.hi()));
  };
  const Interval ex = half_extent(node.box_min.x, node.centre.x, node.box_max.x);
  const Interval ey = half_extent(node.box_min.y, node.centre.y, node.box_max.y);
  const Interval ez = half_extent(node.box_min.z, node.centre.z, node.box_max.z);
  node.radius_up_m = sqrt_of_nonnegative_part(square(ex) + square(ey) + square(ez)).value.hi();
}

// Median split on the longest axis of the triangle centroids, iteratively (explicit stack, no
// recursion). The split only shapes the tree; soundness never depends on it.
void build_tree(TriangleMeshData& data) {
  const std::size_t n = data.triangles.size();
  data.order.resize(n);
  for (std::size_t i = 0; i < n; ++i) data.order[i] = static_cast<std::uint32_t>(i);
  std::vector<Vec3> centroid(n);
  for (std::size_t i = 0; i < n; ++i) {
    centroid[i] = 0.5 * (data.triangle_min[i] + data.triangle_max[i]);
  }
  struct Task {
    std::uint32_t node;
    std::uint32_t begin;
    std::uint32_t end;
    std::uint32_t depth;
  };
  data.nodes.clear();
  data.nodes.reserve(2 * (n / kLeafSize + 1));
  data.nodes.emplace_back();
  std::vector<Task> stack{{0, 0, static_cast<std::uint32_t>(n), 0}};
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    Vec3 lo = data.triangle_min[data.order[task.begin]];
    Vec3 hi = data.triangle_max[data.order[task.begin]];
    Vec3 centroid_lo = centroid[data.order[task.begin]];
    Vec3 centroid_hi = centroid_lo;
    for (std::uint32_t k = task.begin; k < task.end; ++k) {
      const std::uint32_t t = data.order[k];
      lo = component_min(lo, data.triangle_min[t]);
      hi = component_max(hi, data.triangle_max[t]);
      centroid_lo = component_min(centroid_lo, centroid[t]);
      centroid_hi = component_max(centroid_hi, centroid[t]);
    }
    BvhNode node;
    node.box_min = lo;
    node.box_max = hi;
    set_enclosing_ball(node);
    const std::uint32_t count = task.end - task.begin;
    const Vec3 spread = centroid_hi - centroid_lo;
    const bool flat = spread.x <= 0.0 && spread.y <= 0.0 && spread.z <= 0.0;
    if (count <= kLeafSize || task.depth + 1 >= mesh_detail::kMaxBvhDepth || flat) {
      node.first = task.begin;
      node.count = count;
      data.nodes[task.node] = node;
      continue;
    }
    int axis = 0;
    if (spread.y > spread.x) axis = 1;
    if (spread.z > (axis == 0 ? spread.x : spread.y)) axis = 2;
    auto key = [&](std::uint32_t t) { return axis == 0 ? centroid[t].x : (axis == 1 ? centroid[t].y : centroid[t].z); };
    const std::uint32_t mid = task.begin + count / 2;
    std::nth_element(data.order.begin() + task.begin, data.order.begin() + mid, data.order.begin() + task.end,
                     [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
    const auto left = static_cast<std::uint32_t>(data.nodes.size());
    data.nodes.emplace_back();
    const auto right = static_cast<std::uint32_t>(data.nodes.size());
    data.nodes.emplace_back();
    node.first = left;
    node.right = right;
    node.count = 0;
    data.nodes[task.node] = node;
    stack.push_back({right, mid, task.end, task.depth + 1});
    stack.push_back({left, task.begin, mid, task.depth + 1});
  }
}

Expected<std::shared_ptr<const TriangleMeshData>> build_data(std::vector<Vec3> vertices,
                                                             std::vector<TriangleIndices> triangles) {
  const FpEnvironmentGuard guard;  // the ball radii and CGAL's predicates assume round-to-nearest
  if (auto ok = validate_vertices(vertices); !ok) return Unexpected(ok.error());
  if (auto ok = validate_triangles(triangles, vertices.size()); !ok) return Unexpected(ok.error());
  auto data = std::make_shared<TriangleMeshData>();
  data->vertices = std::move(vertices);
  data->triangles = std::move(triangles);
  const std::size_t n = data->triangles.size();
  data->degenerate.assign(n, 0);
  data->triangle_min.resize(n);
  data->triangle_max.resize(n);
  for (std::size_t t = 0; t < n; ++t) {
    const Vec3& p = data->vertices[data->triangles[t][0]];
    const Vec3& q = data->vertices[data->triangles[t][1]];
    const Vec3& r = data->vertices[data->triangles[t][2]];
    data->triangle_min[t] = component_min(component_min(p, q), r);
    data->triangle_max[t] = component_max(component_max(p, q), r);
    // Exact predicate (Epick: static filter, interval filter, then exact arithmetic).
    if (CGAL::collinear(Epick::Point_3(p.x, p.y, p.z), Epick::Point_3(q.x, q.y, q.z), Epick::Point_3(r.x, r.y, r.z))) {
      data->degenerate[t] = 1;
      ++data->degenerate_count;
    }
  }
  data->bounds_min = data->triangle_min[0];
  data->bounds_max = data->triangle_max[0];
  for (std::size_t t = 1; t < n; ++t) {
    data->bounds_min = component_min(data->bounds_min, data->triangle_min[t]);
    data->bounds_max = component_max(data->bounds_max, data->triangle_max[t]);
  }
  build_tree(*data);
  data->fcl_seed = mesh_detail::build_fcl_seed_model(*data);
  return std::shared_ptr<const TriangleMeshData>(std::move(data));
}

Expected<void> validate_grid(double origin_x_m, double origin_y_m, double spacing_x_m, double spacing_y_m,
                             std::size_t nx, std::size_t ny, const std::vector<double>& elevation_m) {
  constexpr const char* source = "TriangleMesh::from_grid";
  const std::array<std::pair<double, const char*>, 4> scalars{
      {{origin_x_m, "origin_x_m"}, {origin_y_m, "origin_y_m"}, {spacing_x_m, "spacing_x_m"}, {spacing_y_m, "spacing_y_m"}}};
  for (const auto& [value, name] : scalars) {
    if (!std::isfinite(value)) return fail(ErrorCode::non_finite_input, "expected a finite number of metres", source, name);
  }
  if (!(spacing_x_m > 0.0)) return fail(ErrorCode::invalid_argument, "grid spacing must be > 0", source, "spacing_x_m");
  if (!(spacing_y_m > 0.0)) return fail(ErrorCode::invalid_argument, "grid spacing must be > 0", source, "spacing_y_m");
  if (nx < 2) return fail(ErrorCode::invalid_argument, "a grid needs at least 2 nodes along x", source, "nx");
  if (ny < 2) return fail(ErrorCode::invalid_argument, "a grid needs at least 2 nodes along y", source, "ny");
  if (nx > (std::size_t{1} << 20) || ny > (std::size_t{1} << 20) || (nx - 1) * (ny - 1) > (std::size_t{1} << 30)) {
    return fail(ErrorCode::invalid_argument, "grid too large (at most 2^30 cells)", source, "nx, ny");
  }
  if (elevation_m.size() != nx * ny) {
    return fail(ErrorCode::invalid_argument,
                "expected nx * ny = " + std::to_string(nx * ny) + " elevations, got " + std::to_string(elevation_m.size()),
                source, "elevation_m");
  }
  return {};
}

bool file_exists(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0;
}

Error with_source(Error error, const std::string& path) {
  if (!error.source.empty() && error.source != path) error.message = error.message + " (" + error.source + ")";
  error.source = path;
  return error;
}

}  // namespace

TriangleMesh::TriangleMesh(std::shared_ptr<const mesh_detail::TriangleMeshData> data) noexcept : data_(std::move(data)) {}

Expected<TriangleMesh> TriangleMesh::create(std::vector<Vec3> vertices, std::vector<TriangleIndices> triangles) {
  try {
    auto data = build_data(std::move(vertices), std::move(triangles));
    if (!data) return Unexpected(data.error());
    return TriangleMesh(std::move(*data));
  } catch (const std::bad_alloc&) {
    return fail(ErrorCode::internal, "out of memory while building the mesh", kCreateSource);
  } catch (const std::exception& e) {
    return fail(ErrorCode::internal, std::string("unexpected exception while building the mesh: ") + e.what(),
                kCreateSource);
  } catch (...) {
    return fail(ErrorCode::internal, "unexpected exception while building the mesh", kCreateSource);
  }
}

Expected<TriangleMesh> TriangleMesh::from_grid(double origin_x_m, double origin_y_m, double spacing_x_m,
                                               double spacing_y_m, std::size_t nx, std::size_t ny,
                                               const std::vector<double>& elevation_m) {
  const FpEnvironmentGuard guard;
  if (auto ok = validate_grid(origin_x_m, origin_y_m, spacing_x_m, spacing_y_m, nx, ny, elevation_m); !ok) {
    return Unexpected(ok.error());
  }
  try {
    std::vector<Vec3> vertices(nx * ny);
    for (std::size_t j = 0; j < ny; ++j) {
      for (std::size_t i = 0; i < nx; ++i) {
        vertices[j * nx + i] = {origin_x_m + static_cast<double>(i) * spacing_x_m,
                                origin_y_m + static_cast<double>(j) * spacing_y_m, elevation_m[j * nx + i]};
      }
    }
    std::vector<TriangleIndices> triangles;
    triangles.reserve(2 * (nx - 1) * (ny - 1));
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        const auto n00 = static_cast<std::uint32_t>(j * nx + i);
        const auto n10 = static_cast<std::uint32_t>(j * nx + i + 1);
        const auto n01 = static_cast<std::uint32_t>((j + 1) * nx + i);
        const auto n11 = static_cast<std::uint32_t>((j + 1) * nx + i + 1);
        triangles.push_back({n00, n10, n11});
        triangles.push_back({n00, n11, n01});
      }
    }
    auto mesh = create(std::move(vertices), std::move(triangles));
    if (!mesh) {
      Error error = mesh.error();
      error.source = "TriangleMesh::from_grid";
      if (error.field.rfind("vertices", 0) == 0) error.field = "elevation_m or grid geometry (" + error.field + ")";
      return Unexpected(error);
    }
    return mesh;
  } catch (const std::bad_alloc&) {
    return fail(ErrorCode::internal, "out of memory while building the grid mesh", "TriangleMesh::from_grid");
  }
}

Expected<TriangleMesh> TriangleMesh::read_file(const std::string& path) {
  // CGAL's readers parse decimal vertex coordinates with the C library, which rounds in the
  // current mode: the same file must give the same vertices whatever the caller's FP state.
  const FpEnvironmentGuard guard;
  std::string extension;
  if (const auto dot = path.rfind('.'); dot != std::string::npos) {
    extension = path.substr(dot + 1);
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  }
  if (extension != "obj" && extension != "off" && extension != "ply" && extension != "stl") {
    return fail(ErrorCode::file_format,
                "unsupported mesh file extension '" + extension + "' (expected .obj, .off, .ply or .stl)", path);
  }
  if (!file_exists(path)) return fail(ErrorCode::file_not_found, "mesh file does not exist", path);
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return fail(ErrorCode::file_unreadable, "mesh file exists but cannot be opened for reading", path);
  }
  // Pre-scans for what CGAL 5.5's PLY and OFF readers would mishandle (undefined behaviour, a
  // misread mesh or gigabytes for a corrupt count; ply_file_check.hpp, off_file_check.hpp,
  // docs/fuzzing.md M1-M5).
  const auto problem = extension == "ply"   ? mesh_detail::ply_file_problem(path)
                       : extension == "off" ? mesh_detail::off_file_problem(path)
                                            : std::nullopt;
  if (problem) return fail(ErrorCode::file_format, problem->message, path, problem->field);
  std::vector<Epick::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  try {
    const bool ok = CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false));
    if (!ok) {
      return fail(ErrorCode::file_format,
                  "not a readable " + extension + " mesh (CGAL's reader rejected it: corrupt, truncated or wrong format)",
                  path);
    }
  } catch (const std::bad_alloc&) {
    return fail(ErrorCode::file_format, "mesh file declares more data than can be allocated (corrupt header?)", path);
  } catch (const std::exception& e) {
    return fail(ErrorCode::file_format, std::string("mesh reader failed: ") + e.what(), path);
  } catch (...) {
    return fail(ErrorCode::file_format, "mesh reader failed with an unknown exception", path);
  }
  if (polygons.empty()) return fail(ErrorCode::file_format, "mesh file contains no faces", path, "faces");
  if (points.size() > std::numeric_limits<std::uint32_t>::max()) {
    return fail(ErrorCode::file_format, "too many vertices (at most 2^32 are supported)", path);
  }
  std::vector<Vec3> vertices;
  vertices.reserve(points.size());
  for (const auto& p : points) vertices.push_back({p.x(), p.y(), p.z()});
  std::vector<TriangleIndices> triangles;
  triangles.reserve(polygons.size());
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& polygon = polygons[f];
    const std::string field = "faces[" + std::to_string(f) + "]";
    if (polygon.size() < 3) {
      return fail(ErrorCode::file_format, "face has " + std::to_string(polygon.size()) + " vertices (expected >= 3)",
                  path, field);
    }
    for (std::size_t index : polygon) {
      if (index >= points.size()) {
        return fail(ErrorCode::file_format,
                    "face refers to vertex " + std::to_string(index) + " but the file has " +
                        std::to_string(points.size()) + " vertices",
                    path, field);
      }
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      triangles.push_back({static_cast<std::uint32_t>(polygon[0]), static_cast<std::uint32_t>(polygon[k]),
                           static_cast<std::uint32_t>(polygon[k + 1])});
    }
  }
  auto mesh = create(std::move(vertices), std::move(triangles));
  if (!mesh) return Unexpected(with_source(mesh.error(), path));
  return mesh;
}

const std::vector<Vec3>& TriangleMesh::vertices() const noexcept { return data_->vertices; }
const std::vector<TriangleIndices>& TriangleMesh::triangles() const noexcept { return data_->triangles; }
std::size_t TriangleMesh::triangle_count() const noexcept { return data_->triangles.size(); }
std::size_t TriangleMesh::degenerate_triangle_count() const noexcept { return data_->degenerate_count; }
bool TriangleMesh::is_degenerate(std::size_t index) const noexcept {
  return index < data_->degenerate.size() && data_->degenerate[index] != 0;
}
Vec3 TriangleMesh::bounds_min() const noexcept { return data_->bounds_min; }
Vec3 TriangleMesh::bounds_max() const noexcept { return data_->bounds_max; }

}  // namespace auvplan
