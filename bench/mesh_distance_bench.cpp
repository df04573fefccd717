// segment_mesh_distance (certified) beside FCL's raw, uncertified mesh-mesh distance for the same
// segments in the same run (docs/numerics-mesh.md, "Measurements"). Terrain as in
// docs/design/conventions.md#seabed-terrain-benchmark: about -100 m +- 33 m, 10 m cells, segments of 1.4 %
// of the map extent with endpoints 2-40 m above the seabed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "auvplan/geometry/triangle_mesh.hpp"
#include "auvplan/random/random_stream.hpp"

namespace {

constexpr double kSpacing_m = 10.0;

double terrain_elevation_m(double x, double y) {
  const auto hx = static_cast<std::uint64_t>(std::llround(x * 7.0 + y * 13.0));
  const double noise = static_cast<double>((hx * 0x9e3779b97f4a7c15ULL) >> 11) * 0x1p-53 * 3.0 - 1.5;
  return -100.0 + 20.0 * std::sin(x / 37.0) * std::cos(y / 23.0) + 11.5 * std::sin((x + y) / 71.0) + noise;
}

struct Scene {
  std::size_t n = 0;
  std::vector<double> elevation;
  std::unique_ptr<auvplan::TriangleMesh> mesh;
  std::vector<auvplan::Segment3> segments;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fcl_mesh;
};

Scene make_scene(std::size_t n) {
  Scene scene;
  scene.n = n;
  scene.elevation.resize(n * n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      scene.elevation[j * n + i] =
          terrain_elevation_m(static_cast<double>(i) * kSpacing_m, static_cast<double>(j) * kSpacing_m);
    }
  }
  auto mesh = auvplan::TriangleMesh::from_grid(0.0, 0.0, kSpacing_m, kSpacing_m, n, n, scene.elevation);
  if (!mesh) std::abort();
  scene.mesh = std::make_unique<auvplan::TriangleMesh>(std::move(*mesh));
  const double extent = kSpacing_m * static_cast<double>(n - 1);
  const double length = 0.014 * extent;
  auvplan::RandomStream rng(0xbe9c4ULL + n);
  for (int k = 0; k < 1000; ++k) {
    const double x = rng.uniform(length, extent - length);
    const double y = rng.uniform(length, extent - length);
    const double heading = rng.uniform(0.0, 6.283185307179586);
    const double x2 = x + length * std::cos(heading);
    const double y2 = y + length * std::sin(heading);
    scene.segments.push_back({{x, y, terrain_elevation_m(x, y) + rng.uniform(2.0, 40.0)},
                              {x2, y2, terrain_elevation_m(x2, y2) + rng.uniform(2.0, 40.0)}});
  }
  // FCL's own model of the same triangles, in the same local frame the kernel uses (centre of the
  // bounds subtracted), so both run the same FCL query.
  const auvplan::Vec3 origin = 0.5 * scene.mesh->bounds_min() + 0.5 * scene.mesh->bounds_max();
  std::vector<fcl::Vector3d> points;
  for (const auto& v : scene.mesh->vertices()) points.emplace_back(v.x - origin.x, v.y - origin.y, v.z - origin.z);
  std::vector<fcl::Triangle> triangles;
  for (const auto& t : scene.mesh->triangles()) triangles.emplace_back(t[0], t[1], t[2]);
  scene.fcl_mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  scene.fcl_mesh->beginModel();
  scene.fcl_mesh->addSubModel(points, triangles);
  scene.fcl_mesh->endModel();
  return scene;
}

const Scene& scene(std::size_t n) {
  static Scene small = make_scene(40);
  static Scene large = make_scene(200);
  return n == 40 ? small : large;
}

// The certified distance (includes the FCL seed query it makes internally).
void BM_CertifiedSegmentMeshDistance(benchmark::State& state) {
  const Scene& s = scene(static_cast<std::size_t>(state.range(0)));
  const auvplan::FpEnvironmentGuard guard;
  std::size_t k = 0;
  double certified = 0;
  double fallbacks = 0;
  double queries = 0;
  for (auto _ : state) {
    auto d = auvplan::segment_mesh_distance(guard, *s.mesh, s.segments[k]);
    benchmark::DoNotOptimize(d);
    certified += static_cast<double>(d->triangles_certified);
    fallbacks += static_cast<double>(d->exact_fallbacks);
    queries += 1;
    k = (k + 1) % s.segments.size();
  }
  state.counters["triangles_certified"] = certified / queries;
  state.counters["exact_fallbacks"] = fallbacks / queries;
}

// FCL alone: mesh-mesh distance against the segment as a sliver triangle (what one would do with
// FCL for a new segment: build the one-triangle query model, call fcl::distance), uncertified.
void BM_FclRawSegmentMeshDistance(benchmark::State& state) {
  const Scene& s = scene(static_cast<std::size_t>(state.range(0)));
  const auvplan::Vec3 origin = 0.5 * s.mesh->bounds_min() + 0.5 * s.mesh->bounds_max();
  const fcl::CollisionObjectd mesh_object(s.fcl_mesh, fcl::Transform3d::Identity());
  std::size_t k = 0;
  for (auto _ : state) {
    const auvplan::Vec3 a = s.segments[k].a - origin;
    const auvplan::Vec3 b = s.segments[k].b - origin;
    auto query = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    const std::vector<fcl::Vector3d> points{fcl::Vector3d(a.x, a.y, a.z), fcl::Vector3d(b.x, b.y, b.z),
                                            fcl::Vector3d(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.z + b.z) + 1e-3)};
    const std::vector<fcl::Triangle> triangles{fcl::Triangle(0, 1, 2)};
    query->beginModel(1, 3);
    query->addSubModel(points, triangles);
    query->endModel();
    const fcl::CollisionObjectd query_object(query, fcl::Transform3d::Identity());
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&mesh_object, &query_object, request, result);
    benchmark::DoNotOptimize(result.min_distance);
    k = (k + 1) % s.segments.size();
  }
}

// One-off cost of building the mesh (validation, exact degeneracy test, our tree, FCL's BVH).
void BM_BuildMeshFromGrid(benchmark::State& state) {
  const Scene& s = scene(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto mesh = auvplan::TriangleMesh::from_grid(0.0, 0.0, kSpacing_m, kSpacing_m, s.n, s.n, s.elevation);
    benchmark::DoNotOptimize(mesh);
  }
}

BENCHMARK(BM_CertifiedSegmentMeshDistance)->Arg(40)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FclRawSegmentMeshDistance)->Arg(40)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BuildMeshFromGrid)->Arg(40)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
