// Load time and memory of the NetCDF readers on synthetic files generated at bench time in /tmp:
// a 2000 x 2000 bathymetry grid (float32, GEBCO-like, 1/480 degree) and a 500 x 500 x 50 current
// grid (int16 packed uo/vo with fill below a synthetic seabed, CMEMS-like, 1/120 degree), both over
// the same 4.2 x 4.2 degree box. Each reader runs beside the plain baseline of the same bytes:
// nc_get_vara_double of the same variables into double vectors, with no CF processing. Memory: the
// loaded structures against the raw data size (values x 8 bytes, the contract's double), and the
// process's peak-RSS growth during one load; then the whole load into the evaluator's model (read
// + build, and build_environment of a scenario on both files), and what Evaluator::create adds.
// Every memory measurement runs in its own forked child, so that no heap left by an earlier one is
// reused (the peaks would be too low).
//
// Run: build/bench/bench_netcdf_load --benchmark_min_time=0.5
// Numbers and the command are recorded in docs/performance-data.md.
#include <benchmark/benchmark.h>
#include <netcdf.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/io/netcdf_reader.hpp"
#include "io/netcdf_file.hpp"

namespace {

using namespace auvplan;

constexpr std::size_t kBathyN = 2000;
constexpr std::size_t kCurNX = 500, kCurNY = 500, kCurNZ = 50;

std::string scratch(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("auvplan_bench_") + std::to_string(::getpid()) + "_" + name))
      .string();
}
const std::string kBathyPath = scratch("bathy_2000.nc");
const std::string kCurrentsPath = scratch("currents_500x500x50.nc");

void check(const Expected<void>& ok) {
  if (!ok) {
    std::fprintf(stderr, "%s\n", ok.error().describe().c_str());
    std::exit(2);
  }
}
template <class T>
T check(Expected<T> v) {
  if (!v) {
    std::fprintf(stderr, "%s\n", v.error().describe().c_str());
    std::exit(2);
  }
  return std::move(*v);
}

std::vector<double> axis(std::size_t n, double start, double step) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = start + step * static_cast<double>(i);
  return v;
}

// Synthetic seabed depth (m, positive down) at node (j, i) of an n x n grid: a basin with ridges.
double seabed_depth(std::size_t j, std::size_t i, std::size_t n) {
  const double x = static_cast<double>(i) / static_cast<double>(n), y = static_cast<double>(j) / static_cast<double>(n);
  return 2500.0 + 2000.0 * std::sin(6.0 * x) * std::cos(4.0 * y) - 1500.0 * std::exp(-40.0 * ((x - 0.3) * (x - 0.3) + (y - 0.6) * (y - 0.6)));
}

void write_bathymetry() {
  auto f = check(io::detail::NetcdfFile::create(kBathyPath, NC_CLOBBER | NC_64BIT_OFFSET));
  const int dlat = check(f.define_dimension("lat", kBathyN));
  const int dlon = check(f.define_dimension("lon", kBathyN));
  const int vlat = check(f.define_variable("lat", NC_DOUBLE, {dlat}));
  const int vlon = check(f.define_variable("lon", NC_DOUBLE, {dlon}));
  const int vz = check(f.define_variable("elevation", NC_FLOAT, {dlat, dlon}));
  check(f.put_text_attribute(vlat, "units", "degrees_north"));
  check(f.put_text_attribute(vlon, "units", "degrees_east"));
  check(f.put_text_attribute(vz, "units", "m"));
  check(f.put_text_attribute(vz, "positive", "up"));
  check(f.put_text_attribute(vz, "standard_name", "height_above_mean_sea_level"));
  check(f.end_definitions());
  const auto lat = axis(kBathyN, 0.0, 1.0 / 480.0), lon = axis(kBathyN, 10.0, 1.0 / 480.0);
  check(f.write_doubles(vlat, {0}, {kBathyN}, lat.data()));
  check(f.write_doubles(vlon, {0}, {kBathyN}, lon.data()));
  std::vector<double> row(kBathyN);
  for (std::size_t j = 0; j < kBathyN; ++j) {
    for (std::size_t i = 0; i < kBathyN; ++i) row[i] = -seabed_depth(j, i, kBathyN);
    check(f.write_doubles(vz, {j, 0}, {1, kBathyN}, row.data()));
  }
  check(f.close());
}

void write_currents() {
  auto f = check(io::detail::NetcdfFile::create(kCurrentsPath, NC_CLOBBER | NC_64BIT_OFFSET));
  const int dt = check(f.define_dimension("time", 1));
  const int dz = check(f.define_dimension("depth", kCurNZ));
  const int dy = check(f.define_dimension("lat", kCurNY));
  const int dx = check(f.define_dimension("lon", kCurNX));
  const int vt = check(f.define_variable("time", NC_DOUBLE, {dt}));
  const int vz = check(f.define_variable("depth", NC_FLOAT, {dz}));
  const int vy = check(f.define_variable("lat", NC_DOUBLE, {dy}));
  const int vx = check(f.define_variable("lon", NC_DOUBLE, {dx}));
  int vars[2];
  for (int c = 0; c < 2; ++c) {
    vars[c] = check(f.define_variable(c == 0 ? "uo" : "vo", NC_SHORT, {dt, dz, dy, dx}));
    check(f.put_text_attribute(vars[c], "standard_name", c == 0 ? "eastward_sea_water_velocity" : "northward_sea_water_velocity"));
    check(f.put_text_attribute(vars[c], "units", "m s-1"));
    check(f.put_double_attribute(vars[c], "scale_factor", NC_DOUBLE, {0.000610370188951492}));
    check(f.put_double_attribute(vars[c], "add_offset", NC_DOUBLE, {0.0}));
    check(f.put_double_attribute(vars[c], "_FillValue", NC_SHORT, {-32767}));
  }
  check(f.put_text_attribute(vt, "units", "hours since 1950-01-01"));
  check(f.put_text_attribute(vz, "units", "m"));
  check(f.put_text_attribute(vz, "positive", "down"));
  check(f.put_text_attribute(vy, "units", "degrees_north"));
  check(f.put_text_attribute(vx, "units", "degrees_east"));
  check(f.end_definitions());
  const std::vector<double> time{590004.0};
  check(f.write_doubles(vt, {0}, {1}, time.data()));
  std::vector<double> depth(kCurNZ);
  for (std::size_t k = 0; k < kCurNZ; ++k) depth[k] = 5000.0 * std::pow(static_cast<double>(k) / (kCurNZ - 1), 2.0);
  check(f.write_doubles(vz, {0}, {kCurNZ}, depth.data()));
  const auto lat = axis(kCurNY, 0.0, 1.0 / 120.0), lon = axis(kCurNX, 10.0, 1.0 / 120.0);
  check(f.write_doubles(vy, {0}, {kCurNY}, lat.data()));
  check(f.write_doubles(vx, {0}, {kCurNX}, lon.data()));
  std::vector<double> slab(kCurNY * kCurNX);
  for (int c = 0; c < 2; ++c) {
    for (std::size_t k = 0; k < kCurNZ; ++k) {
      for (std::size_t j = 0; j < kCurNY; ++j)
        for (std::size_t i = 0; i < kCurNX; ++i) {
          const bool water = depth[k] < seabed_depth(j, i, kCurNY);
          const double phase = 0.01 * static_cast<double>(c == 0 ? i : j) + 0.05 * static_cast<double>(k);
          slab[j * kCurNX + i] = water ? std::round(1000.0 * std::sin(phase)) : -32767.0;
        }
      check(f.write_doubles(vars[c], {0, k, 0, 0}, {1, 1, kCurNY, kCurNX}, slab.data()));
    }
  }
  check(f.close());
}

// Peak resident set size (VmHWM) and current RSS in bytes; writing "5" to clear_refs resets the peak.
long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
  }
  return -1;
}
bool reset_peak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  return static_cast<bool>(out);
}

template <class T>
std::size_t vector_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
std::size_t grid_bytes(const GeoHorizontalGrid& g) {
  return vector_bytes(g.lon_deg) + vector_bytes(g.lat_deg) + vector_bytes(g.native_x_m) + vector_bytes(g.native_y_m);
}

struct MemoryReport {
  double loaded_over_raw = 0.0;     // the structure's own bytes (vector capacities) / raw
  double peak_rss_over_raw = -1.0;  // peak RSS growth during the work / raw (-1: not measurable)
  double wall_s = 0.0;
  double cpu_s = 0.0;
};

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Runs `work` (returns the bytes of what it built) in a forked child and reports its peak-RSS
// growth, structure size, wall and CPU time. `prepare` runs in the child before the peak is reset
// (e.g. the Environment that Evaluator::create is measured on).
template <class Prepare, class Work>
MemoryReport in_child(Prepare prepare, Work work, double raw_bytes) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    auto state = prepare();
    MemoryReport r;
    const bool can_reset = reset_peak();
    const long before = status_kb("VmRSS:");
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    const double bytes = work(state);
    r.cpu_s = cpu_seconds() - cpu0;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const long peak = status_kb("VmHWM:");
    r.loaded_over_raw = bytes / raw_bytes;
    if (can_reset && before > 0 && peak > 0) r.peak_rss_over_raw = static_cast<double>(peak - before) * 1024.0 / raw_bytes;
    const ssize_t written = write(fds[1], &r, sizeof r);
    _exit(written == static_cast<ssize_t>(sizeof r) ? 0 : 1);
  }
  close(fds[1]);
  MemoryReport r;
  const ssize_t got = pid > 0 ? read(fds[0], &r, sizeof r) : -1;
  close(fds[0]);
  int status = 0;
  if (pid > 0) waitpid(pid, &status, 0);
  if (got != static_cast<ssize_t>(sizeof r) || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "memory measurement failed in the child process\n");
    std::exit(2);
  }
  return r;
}
template <class Work>
MemoryReport in_child(Work work, double raw_bytes) {
  return in_child([] { return 0; }, [&](int) { return work(); }, raw_bytes);
}

GeoBathymetry load_bathymetry() {
  BathymetrySource spec;
  spec.path = kBathyPath;
  return check(read_bathymetry(spec));
}
GeoCurrentData load_currents() {
  CurrentSource spec;
  spec.paths = {kCurrentsPath};
  return check(read_currents(spec));
}

const double kBathyRawBytes = static_cast<double>(kBathyN * kBathyN * sizeof(double));
const double kCurrentsRawBytes = static_cast<double>(2 * kCurNX * kCurNY * kCurNZ * sizeof(double));

// Plain baseline: the same variables read with nc_get_vara_double into doubles, no CF processing.
std::vector<double> plain_read(const std::string& path, const char* var, std::size_t n) {
  int ncid = -1, varid = -1;
  nc_open(path.c_str(), NC_NOWRITE, &ncid);
  nc_inq_varid(ncid, var, &varid);
  std::vector<double> out(n);
  nc_get_var_double(ncid, varid, out.data());
  nc_close(ncid);
  return out;
}

void BM_ReadBathymetry2000x2000_auvplan(benchmark::State& state) {
  for (auto _ : state) {
    auto b = load_bathymetry();
    benchmark::DoNotOptimize(b.elevation_m.data());
  }
  state.counters["MB_raw"] = kBathyRawBytes / 1e6;
}
void BM_ReadBathymetry2000x2000_plainNetcdf(benchmark::State& state) {
  for (auto _ : state) {
    auto v = plain_read(kBathyPath, "elevation", kBathyN * kBathyN);
    benchmark::DoNotOptimize(v.data());
  }
}
void BM_ReadCurrents500x500x50_auvplan(benchmark::State& state) {
  for (auto _ : state) {
    auto c = load_currents();
    benchmark::DoNotOptimize(c.east_mps.data());
  }
  state.counters["MB_raw"] = kCurrentsRawBytes / 1e6;
}
void BM_ReadCurrents500x500x50_plainNetcdf(benchmark::State& state) {
  for (auto _ : state) {
    auto u = plain_read(kCurrentsPath, "uo", kCurNX * kCurNY * kCurNZ);
    auto v = plain_read(kCurrentsPath, "vo", kCurNX * kCurNY * kCurNZ);
    benchmark::DoNotOptimize(u.data());
    benchmark::DoNotOptimize(v.data());
  }
}

BENCHMARK(BM_ReadBathymetry2000x2000_auvplan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadBathymetry2000x2000_plainNetcdf)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadCurrents500x500x50_auvplan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadCurrents500x500x50_plainNetcdf)->Unit(benchmark::kMillisecond);

// ---- the whole load: file -> the evaluator's model ----------------------------------------------

const GeoBox kRegionBox{10.1, 14.0, 0.1, 4.0};  // inside both files (lon 10-14.16, lat 0-4.16)

LocalFrame bench_frame() { return check(LocalFrame::create(0.5 * (kRegionBox.lon_min_deg + kRegionBox.lon_max_deg),
                                                            0.5 * (kRegionBox.lat_min_deg + kRegionBox.lat_max_deg))); }

double current_grid_bytes(const CurrentGrid& g) { return static_cast<double>(g.memory_bytes()); }

// A scenario on both generated files: 500 x 500 local current cells, 2000 x 2000 seabed nodes.
Scenario bench_scenario() {
  Scenario sc;
  sc.name = "bench";
  sc.source = "bench";
  sc.region = kRegionBox;
  sc.depth_min_m = 0.0;
  sc.depth_max_m = 400.0;
  sc.start = {10.42, 0.42, 10.0};
  sc.end = {13.75, 3.75, 10.0};
  sc.currents.kind = CurrentSourceKind::files;
  sc.currents.files = {kCurrentsPath};
  sc.currents.nx = kCurNX;
  sc.currents.ny = kCurNY;
  sc.bathymetry.kind = BathymetrySourceKind::file;
  sc.bathymetry.file = kBathyPath;
  sc.bathymetry.nx = kBathyN;
  sc.bathymetry.ny = kBathyN;
  return sc;
}

void print_load(const char* what, const MemoryReport& r, const char* model) {
  std::printf("whole load: %-58s peak RSS growth/raw = %.3f, %s/raw = %.3f, wall %.2f s, CPU %.2f s\n", what,
              r.peak_rss_over_raw, model, r.loaded_over_raw, r.wall_s, r.cpu_s);
}

void report_whole_loads() {
  const LocalFrame frame = bench_frame();
  const RegionBox region = frame.inner_region(kRegionBox, 0.0, 400.0);
  print_load("currents: read_currents + current_grid_from_geo", in_child([&] {
    GeoCurrentData data = load_currents();
    const CurrentGrid g = check(current_grid_from_geo(data, frame, region, kCurNX, kCurNY, CurrentUncertainty{}));
    return current_grid_bytes(g);
  }, kCurrentsRawBytes), "grid");
  print_load("currents: slabs of levels + current_grid_from_levels", in_child([&] {
    CurrentSource spec;
    spec.paths = {kCurrentsPath};
    CurrentLevelSource levels;
    levels.axes = check(read_current_axes(spec));
    levels.read_levels = [&](std::size_t first, std::size_t count) {
      CurrentSource slab = spec;
      slab.levels = CurrentSource::LevelRange{first, count};
      return read_currents(slab);
    };
    const CurrentGrid g = check(current_grid_from_levels(levels, frame, region, kCurNX, kCurNY, CurrentUncertainty{}));
    return current_grid_bytes(g);
  }, kCurrentsRawBytes), "grid");
  print_load("bathymetry: read_bathymetry + height_field_from_geo", in_child([&] {
    GeoBathymetry b = load_bathymetry();
    const HeightField hf = check(height_field_from_geo(b, frame, region, kBathyN, kBathyN, ResampleMode::conservative_max, 10.0));
    return static_cast<double>(vector_bytes(hf.elevations_m()));
  }, kBathyRawBytes), "height field");
  print_load("bathymetry: bands of rows + height_field_from_rows", in_child([&] {
    BathymetrySource spec;
    spec.path = kBathyPath;
    BathymetryRowSource rows;
    rows.axes = check(read_bathymetry_axes(spec));
    rows.read_rows = [&](std::size_t first, std::size_t count) {
      BathymetrySource band = spec;
      band.rows = BathymetrySource::RowRange{first, count};
      return read_bathymetry(band);
    };
    const HeightField hf =
        check(height_field_from_rows(rows, frame, region, kBathyN, kBathyN, ResampleMode::conservative_max, 10.0));
    return static_cast<double>(vector_bytes(hf.elevations_m()));
  }, kBathyRawBytes), "height field");
  const Scenario sc = bench_scenario();
  print_load("build_environment (both files; raw = currents + bathymetry)", in_child([&] {
    const Environment env = check(build_environment(sc));
    return current_grid_bytes(env.currents) + static_cast<double>(vector_bytes(env.seabed->elevations_m()));
  }, kCurrentsRawBytes + kBathyRawBytes), "model");
  print_load("Evaluator::create on that environment (raw = currents)", in_child([&] {
    return std::make_shared<const Environment>(check(build_environment(sc)));
  }, [&](const std::shared_ptr<const Environment>& env) {
    const Evaluator ev = check(Evaluator::create(env, evaluator_options_for(sc)));
    return 0.0;
  }, kCurrentsRawBytes), "-");
}

}  // namespace

int main(int argc, char** argv) {
  write_bathymetry();
  write_currents();
  // Memory first, each in its own child process (before the benchmarks grow the heap).
  const MemoryReport bathy = in_child([] {
    const GeoBathymetry b = load_bathymetry();
    return static_cast<double>(vector_bytes(b.elevation_m) + grid_bytes(b.grid));
  }, kBathyRawBytes);
  const MemoryReport cur = in_child([] {
    const GeoCurrentData c = load_currents();
    return static_cast<double>(vector_bytes(c.east_mps) + vector_bytes(c.north_mps) + vector_bytes(c.depth_m) +
                               vector_bytes(c.time_s) + grid_bytes(c.grid));
  }, kCurrentsRawBytes);
  std::printf("memory: bathymetry 2000x2000: loaded/raw = %.4f, peak RSS growth/raw = %.3f\n", bathy.loaded_over_raw,
              bathy.peak_rss_over_raw);
  std::printf("memory: currents 500x500x50 (uo+vo): loaded/raw = %.4f, peak RSS growth/raw = %.3f\n",
              cur.loaded_over_raw, cur.peak_rss_over_raw);
  std::printf("raw = values x 8 bytes (double): bathymetry %.1f MB, currents %.1f MB; files: %.1f MB, %.1f MB\n",
              kBathyRawBytes / 1e6, kCurrentsRawBytes / 1e6,
              static_cast<double>(std::filesystem::file_size(kBathyPath)) / 1e6,
              static_cast<double>(std::filesystem::file_size(kCurrentsPath)) / 1e6);
  report_whole_loads();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (std::getenv("AUVPLAN_BENCH_KEEP_FILES") == nullptr) {  // set it to inspect the files afterwards
    std::filesystem::remove(kBathyPath);
    std::filesystem::remove(kCurrentsPath);
  }
  return 0;
}
