// A synthetic environment shaped like the paper's Map 1 (docs/design/algorithms.md#sec-8-1) for the
// evaluator's tests and benchmark, until the built-in scenarios (branch scenario) land:
// 40 x 40 cells of 11.1 km, 24 depth layers to 1600 m, a seabed given by the current grid's fill
// mask (a deep basin with a shelf in the south-west, a seamount and an island), a gyre current with
// shear by depth and a strong jet (faster than the AUV) in one corner, and hazards.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "auvplan/environment/environment.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::testing {

// Ten degrees, folded at compile time: as a default member initializer the product would be
// computed at run time (the tests build with -frounding-math) in the caller's rounding mode, before
// any guard of the fixture (the hostile-FP run, docs/testing.md).
inline constexpr double kSyntheticDirectionHalfwidth_rad = 10.0 * std::numbers::pi / 180.0;

struct SyntheticOptions {
  std::size_t nx = 40, ny = 40;
  double cell_m = 11100.0;
  double speed_halfwidth_mps = 0.05;    // phi
  double direction_halfwidth_rad = kSyntheticDirectionHalfwidth_rad;  // theta
  double hazard_radius_m = 5000.0;
  std::size_t hazards = 10;
  bool strong_jet = true;               // a region with |c| up to 1.3 m/s (> V = 0.9 m/s)
  bool seamount = true;
  std::uint64_t seed = 2026;
};

// Seabed elevation (z up) of the synthetic basin at (x, y).
inline double synthetic_seabed_m(double x, double y, const SyntheticOptions& o) {
  const double ex = static_cast<double>(o.nx) * o.cell_m;
  const double ey = static_cast<double>(o.ny) * o.cell_m;
  double h = -1550.0 + 900.0 * std::exp(-((x * x + y * y) / (0.09 * ex * ey)));  // shelf near the south-west corner
  if (o.seamount) {
    const double dx = x - 0.55 * ex, dy = y - 0.45 * ey;
    h += 1500.0 * std::exp(-(dx * dx + dy * dy) / (2.0 * 25000.0 * 25000.0));  // seamount near the middle (an island top)
  }
  return h;
}

inline std::shared_ptr<Environment> make_synthetic_environment(const SyntheticOptions& o = {}) {
  // The fixture's own arithmetic (cell boxes, hazard draws) in the default FP environment, so that
  // the hostile-FP run (docs/testing.md) tests the library on the same environment as the normal run.
  const FpEnvironmentGuard fixture_guard;
  auto env = std::make_shared<Environment>();
  env->name = "synthetic-map1";
  const double ex = static_cast<double>(o.nx) * o.cell_m;
  const double ey = static_cast<double>(o.ny) * o.cell_m;
  env->region = {0.0, ex, 0.0, ey, -1600.0, 0.0};
  env->start = {27800.0, 27800.0, -50.0};
  env->end = {345300.0, 323600.0, -50.0};
  env->auv_speed_mps = 0.9;
  CurrentGrid& g = env->currents;
  for (std::size_t i = 0; i <= o.nx; ++i) g.x_edges_m.push_back(static_cast<double>(i) * o.cell_m);
  for (std::size_t j = 0; j <= o.ny; ++j) g.y_edges_m.push_back(static_cast<double>(j) * o.cell_m);
  // 24 layers: the classic standard levels as layer boundaries, deepest first (z up).
  const double levels[25] = {0,   10,  20,  30,  50,  75,  100,  125,  150,  200,  250,  300, 400,
                             500, 600, 700, 800, 900, 1000, 1100, 1200, 1300, 1400, 1500, 1600};
  for (int n = 24; n >= 0; --n) g.z_edges_m.push_back(-levels[n]);
  g.times_s = {0.0};
  const std::size_t nz = g.z_edges_m.size() - 1;
  g.cells.resize(o.nx * o.ny * nz);
  for (std::size_t k = 0; k < nz; ++k) {
    const double z_lo = g.z_edges_m[k];
    const double z_mid = 0.5 * (g.z_edges_m[k] + g.z_edges_m[k + 1]);
    for (std::size_t j = 0; j < o.ny; ++j) {
      for (std::size_t i = 0; i < o.nx; ++i) {
        const double x = (static_cast<double>(i) + 0.5) * o.cell_m;
        const double y = (static_cast<double>(j) + 0.5) * o.cell_m;
        CurrentCell c;
        c.valid = z_lo >= synthetic_seabed_m(x, y, o);
        // Gyre about the centre, weakening and turning with depth; counter-current near 1000 m.
        const double rx = x - 0.5 * ex, ry = y - 0.5 * ey;
        const double rr = std::sqrt(rx * rx + ry * ry) + 1.0;
        double speed = 0.45 * std::exp(z_mid / 800.0) * (0.4 + 0.6 * std::min(1.0, rr / (0.3 * ex)));
        double dir = std::atan2(ry, rx) + std::numbers::pi / 2.0 + z_mid / 2000.0;
        if (z_mid < -900.0 && z_mid > -1200.0) dir += std::numbers::pi;
        if (o.strong_jet && x > 0.75 * ex && y < 0.3 * ey && z_mid > -300.0) speed = 1.3;  // faster than the AUV
        c.east_mps = speed * std::cos(dir);
        c.north_mps = speed * std::sin(dir);
        c.speed_mps = Interval(std::max(0.0, speed - o.speed_halfwidth_mps), speed + o.speed_halfwidth_mps);
        c.direction_rad = Interval(dir - o.direction_halfwidth_rad, dir + o.direction_halfwidth_rad);
        g.cells.set(g.index(0, k, j, i), c);
      }
    }
  }
  RandomStream rs(o.seed);
  for (std::size_t h = 0; h < o.hazards; ++h) {
    Hazard hz;
    hz.name = "hazard" + std::to_string(h);
    hz.centre = {rs.uniform(0.15 * ex, 0.85 * ex), rs.uniform(0.15 * ey, 0.85 * ey), rs.uniform(-800.0, -100.0)};
    hz.uncertainty_radius_m = o.hazard_radius_m;
    env->hazards.push_back(hz);
  }
  return env;
}

// The synthetic map with a time axis (docs/evaluator.md#time-varying-currents): `snapshots` snapshots `spacing_s` apart from
// `first_time_s`; at snapshot s every cell's current is the steady one turned by s * turn_rad and
// scaled by 0.6 + 0.5 sin(s) (the strong jet and the seabed mask stay), each in its paper box.
inline std::shared_ptr<Environment> make_time_varying_environment(const SyntheticOptions& o = {},
                                                                  std::size_t snapshots = 12,
                                                                  double spacing_s = 10.0 * 3600.0,
                                                                  double first_time_s = 1.7e9,
                                                                  double turn_rad = 0.7) {
  const FpEnvironmentGuard fixture_guard;  // as make_synthetic_environment
  auto env = make_synthetic_environment(o);
  CurrentGrid& g = env->currents;
  const PackedCurrentCells steady = g.cells;
  g.times_s.clear();
  g.cells.clear();
  for (std::size_t s = 0; s < snapshots; ++s) {
    g.times_s.push_back(first_time_s + static_cast<double>(s) * spacing_s);
    const double turn = static_cast<double>(s) * turn_rad;
    const double scale = 0.6 + 0.5 * std::sin(static_cast<double>(s));
    for (const CurrentCell c0 : steady) {
      CurrentCell c = c0;
      const double speed = std::hypot(c0.east_mps, c0.north_mps) * (c0.speed_mps.hi() > 1.3 ? 1.0 : scale);
      const double dir = std::atan2(c0.north_mps, c0.east_mps) + turn;
      c.east_mps = speed * std::cos(dir);
      c.north_mps = speed * std::sin(dir);
      c.speed_mps = Interval(std::max(0.0, speed - o.speed_halfwidth_mps), speed + o.speed_halfwidth_mps);
      c.direction_rad = Interval(dir - o.direction_halfwidth_rad, dir + o.direction_halfwidth_rad);
      g.cells.push_back(c);
    }
  }
  env->name = "synthetic-map1-time-varying";
  return env;
}

// A square of open water for tests about the shape of a curve: a flat seabed on an 11 x 11 grid,
// one current cell with speed in [0, max_current_mps] and direction in [0, 0.5] rad over the whole
// region, no hazard. The start and end are the caller's.
inline Environment open_water(double size_m, double depth_m, double seabed_m, const Vec3& start, const Vec3& end,
                              double max_current_mps = 0.1) {
  Environment env;
  env.name = "open water";
  env.region = {0.0, size_m, 0.0, size_m, -depth_m, 0.0};
  env.start = start;
  env.end = end;
  const double step = size_m / 10.0;
  env.seabed = HeightField::create(0.0, 0.0, step, step, 11, 11, std::vector<double>(121, seabed_m)).value();
  env.currents.x_edges_m = {0.0, size_m};
  env.currents.y_edges_m = {0.0, size_m};
  env.currents.z_edges_m = {-depth_m, 0.0};
  env.currents.times_s = {0.0};
  CurrentCell cell;
  cell.speed_mps = Interval(0.0, max_current_mps);
  cell.direction_rad = Interval(0.0, 0.5);
  cell.valid = true;
  env.currents.cells.push_back(cell);
  return env;
}

}  // namespace auvplan::testing
