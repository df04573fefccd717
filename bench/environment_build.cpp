// Cost of turning geographic data into the evaluator's model: a 2000 x 2000 bathymetry resampled
// onto a 2000 x 2000 local height field (conservative maximum beside plain bilinear, the
// non-conservative baseline), and a 500 x 500 x 50 current grid (one snapshot) into local cells
// (counter grid_bytes_per_cell: the built grid's memory per cell). docs/performance-data.md records
// the numbers and the digests (bench/netcdf_load_bench.cpp measures the whole load from files).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "auvplan/environment/environment_builder.hpp"

namespace {

using namespace auvplan;

const GeoBox kBox{10.0, 14.0, 20.0, 24.0};

GeoBathymetry big_bathymetry(std::size_t n) {
  GeoBathymetry b;
  b.grid.nx = n;
  b.grid.ny = n;
  const double step = 4.2 / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) b.grid.lon_deg.push_back(9.9 + step * static_cast<double>(i));
  for (std::size_t j = 0; j < n; ++j) b.grid.lat_deg.push_back(19.9 + step * static_cast<double>(j));
  b.elevation_m.resize(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i)
      b.elevation_m[j * n + i] = -2000.0 + 500.0 * std::sin(0.01 * static_cast<double>(i)) * std::cos(0.013 * static_cast<double>(j));
  b.provenance.path = "synthetic";
  return b;
}

GeoCurrentData big_currents(std::size_t n, std::size_t nz) {
  GeoCurrentData d;
  d.grid.nx = n;
  d.grid.ny = n;
  const double step = 4.2 / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) d.grid.lon_deg.push_back(9.9 + step * static_cast<double>(i));
  for (std::size_t j = 0; j < n; ++j) d.grid.lat_deg.push_back(19.9 + step * static_cast<double>(j));
  for (std::size_t k = 0; k < nz; ++k) d.depth_m.push_back(10.0 * static_cast<double>(k));
  d.time_s = {0.0};
  d.east_mps.resize(nz * n * n);
  d.north_mps.resize(nz * n * n);
  for (std::size_t c = 0; c < d.east_mps.size(); ++c) {
    d.east_mps[c] = 0.3 * std::sin(0.001 * static_cast<double>(c));
    d.north_mps[c] = 0.2 * std::cos(0.0007 * static_cast<double>(c));
  }
  d.provenance.path = "synthetic";
  return d;
}

void resample(benchmark::State& state, ResampleMode mode) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const GeoBathymetry b = big_bathymetry(n);
  const LocalFrame frame = *LocalFrame::create(12.0, 22.0);
  const RegionBox region = frame.inner_region(kBox, 0.0, 1000.0);
  std::uint64_t digest = 1469598103934665603ULL;  // FNV-1a of the resampled values (bit-identity checks)
  for (auto _ : state) {
    auto hf = resample_bathymetry(b, frame, region, n, n, mode, 10.0);
    if (hf) {
      digest = 1469598103934665603ULL;
      const auto* bytes = reinterpret_cast<const unsigned char*>(hf->data());
      for (std::size_t k = 0; k < hf->size() * sizeof(double); ++k) digest = (digest ^ bytes[k]) * 1099511628211ULL;
    }
    benchmark::DoNotOptimize(hf);
  }
  std::fprintf(stderr, "resample/%zu mode %d digest %016llx\n", n, static_cast<int>(mode),
               static_cast<unsigned long long>(digest));
  state.counters["ns_per_node"] = benchmark::Counter(static_cast<double>(n * n), benchmark::Counter::kIsIterationInvariantRate |
                                                                                  benchmark::Counter::kInvert);
}

void BM_ResampleConservativeMax(benchmark::State& state) { resample(state, ResampleMode::conservative_max); }
void BM_ResampleBilinear(benchmark::State& state) { resample(state, ResampleMode::bilinear); }
BENCHMARK(BM_ResampleConservativeMax)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ResampleBilinear)->Arg(2000)->Unit(benchmark::kMillisecond);

std::uint64_t grid_digest(const CurrentGrid& g);

void BM_CurrentGrid(benchmark::State& state) {
  std::uint64_t digest = 0;
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const GeoCurrentData d = big_currents(n, 50);
  const LocalFrame frame = *LocalFrame::create(12.0, 22.0);
  const RegionBox region = frame.inner_region(kBox, 0.0, 400.0);
  double bytes_per_cell = 0.0;
  for (auto _ : state) {
    auto g = current_grid_from_geo(d, frame, region, n, n, CurrentUncertainty{});
    if (g) {
      digest = grid_digest(*g);
      bytes_per_cell = static_cast<double>(g->memory_bytes()) / static_cast<double>(g->cells.size());
    }
    benchmark::DoNotOptimize(g);
  }
  std::fprintf(stderr, "BM_CurrentGrid/%zu digest %016llx\n", n, static_cast<unsigned long long>(digest));
  // The built grid's bytes (cells, bit vector and axes) per cell; the source holds 16 per node.
  state.counters["grid_bytes_per_cell"] = bytes_per_cell;
}
BENCHMARK(BM_CurrentGrid)->Arg(500)->Unit(benchmark::kMillisecond)->Iterations(1);

// A digest of every cell of a built grid (FNV-1a over the bytes of the doubles and flags), printed
// so that two builds of the code can be compared bit for bit (docs/performance-data.md).
std::uint64_t grid_digest(const CurrentGrid& g) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ULL;
  };
  for (const CurrentCell& c : g.cells) {
    const double v[6] = {c.east_mps, c.north_mps, c.speed_mps.lo(), c.speed_mps.hi(), c.direction_rad.lo(),
                         c.direction_rad.hi()};
    mix(v, sizeof v);
    const unsigned char valid = c.valid ? 1 : 0;
    mix(&valid, 1);
  }
  return h;
}

// Envelope mode over 3 snapshots on a smaller grid: the digest pins the per-level build.
void BM_CurrentGridEnvelope(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  GeoCurrentData d = big_currents(n, 20);
  d.time_s = {0.0, 86400.0, 172800.0};
  const std::size_t per_time = d.east_mps.size();
  d.east_mps.resize(3 * per_time);
  d.north_mps.resize(3 * per_time);
  for (std::size_t c = per_time; c < 3 * per_time; ++c) {
    d.east_mps[c] = 0.3 * std::sin(0.0011 * static_cast<double>(c));
    d.north_mps[c] = c % 97 == 0 ? std::nan("") : 0.2 * std::cos(0.0007 * static_cast<double>(c));
  }
  const LocalFrame frame = *LocalFrame::create(12.0, 22.0);
  const RegionBox region = frame.inner_region(kBox, 0.0, 150.0);
  CurrentUncertainty unc;
  unc.mode = CurrentTimeMode::envelope;
  std::uint64_t digest = 0;
  for (auto _ : state) {
    auto g = current_grid_from_geo(d, frame, region, n / 2, n / 2, unc);
    if (g) digest = grid_digest(*g);
    benchmark::DoNotOptimize(g);
  }
  std::fprintf(stderr, "BM_CurrentGridEnvelope/%zu digest %016llx\n", n, static_cast<unsigned long long>(digest));
}
BENCHMARK(BM_CurrentGridEnvelope)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
