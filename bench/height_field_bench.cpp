// vertical_clearance (rigorous) beside a plain-double version of the same walk, per segment, on
// 40x40, 500x500 and 2000x2000 grids; reported as time per grid cell crossed
// (docs/numerics-heightfield.md, "Benchmark"). Run:
//   build/bench/bench_height_field_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "auvplan/geometry/height_field.hpp"
#include "auvplan/random/random_stream.hpp"

namespace {

using auvplan::HeightField;
using auvplan::Segment3;

// The same walk in plain doubles: per column and row, the t-range of each triangle is clipped by
// its three lines and the plane's clearance is taken at both range ends. No enclosure.
struct PlainResult {
  double min_clearance_m = 0.0;
  std::size_t cells = 0;
};

inline void clip(double& lo, double& hi, double q0, double dq, double level, bool at_least) {
  if (dq == 0.0) {
    if (at_least ? q0 < level : q0 > level) hi = -1.0;
    return;
  }
  const double t = (level - q0) / dq;
  if ((dq > 0.0) == at_least) {
    lo = std::max(lo, t);
  } else {
    hi = std::min(hi, t);
  }
}

PlainResult plain_vertical_clearance(const HeightField& f, const Segment3& s) {
  const double hx = f.spacing_x_m(), hy = f.spacing_y_m();
  const double u0 = (s.a.x - f.origin_x_m()) / hx, v0 = (s.a.y - f.origin_y_m()) / hy;
  const double du = (s.b.x - s.a.x) / hx, dv = (s.b.y - s.a.y) / hy, dz = s.b.z - s.a.z;
  const double w0 = u0 - v0, dw = du - dv;
  const auto last_m = static_cast<std::int64_t>(f.nx()) - 2, last_j = static_cast<std::int64_t>(f.ny()) - 2;
  auto idx = [](double q, std::int64_t last) {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(q)), 0, last);
  };
  const std::int64_t m0 = idx(std::min(u0, u0 + du), last_m), m1 = idx(std::max(u0, u0 + du), last_m);
  PlainResult r;
  r.min_clearance_m = std::numeric_limits<double>::infinity();
  for (std::int64_t m = m0; m <= m1; ++m) {
    const auto md = static_cast<double>(m);
    double c_lo = 0.0, c_hi = 1.0;
    clip(c_lo, c_hi, u0, du, md, true);
    clip(c_lo, c_hi, u0, du, md + 1.0, false);
    if (c_lo > c_hi) continue;
    const double va = v0 + c_lo * dv, vb = v0 + c_hi * dv;
    const std::int64_t j0 = idx(std::min(va, vb), last_j), j1 = idx(std::max(va, vb), last_j);
    for (std::int64_t j = j0; j <= j1; ++j) {
      const auto jd = static_cast<double>(j);
      const auto mi = static_cast<std::size_t>(m), ji = static_cast<std::size_t>(j);
      const double h00 = f.node_elevation_m(mi, ji), h10 = f.node_elevation_m(mi + 1, ji);
      const double h01 = f.node_elevation_m(mi, ji + 1), h11 = f.node_elevation_m(mi + 1, ji + 1);
      bool met = false;
      // Same branch and bound as the rigorous walk: skip the cell's planes when the lowest segment
      // z over the column minus the cell's highest node cannot beat the best so far.
      const double seg_z_lo = s.a.z + std::min(c_lo * dz, c_hi * dz);
      const bool skip = seg_z_lo - std::max(std::max(h00, h10), std::max(h01, h11)) >= r.min_clearance_m;
      for (int upper = 0; upper < 2; ++upper) {
        double lo = 0.0, hi = 1.0;
        if (upper == 0) {
          clip(lo, hi, u0, du, md + 1.0, false);
          clip(lo, hi, v0, dv, jd, true);
          clip(lo, hi, w0, dw, md - jd, true);
        } else {
          clip(lo, hi, u0, du, md, true);
          clip(lo, hi, v0, dv, jd + 1.0, false);
          clip(lo, hi, w0, dw, md - jd, false);
        }
        if (lo > hi) continue;
        met = true;
        if (skip) continue;
        const double g1 = upper == 0 ? h10 - h00 : h11 - h01;
        const double g2 = upper == 0 ? h11 - h10 : h01 - h00;
        const double c0 = s.a.z - (h00 + g1 * (u0 - md) + g2 * (v0 - jd));
        const double c1 = dz - (g1 * du + g2 * dv);
        r.min_clearance_m = std::min(r.min_clearance_m, std::min(c0 + lo * c1, c0 + hi * c1));
      }
      if (met) ++r.cells;
    }
  }
  return r;
}

HeightField make_terrain(std::size_t n) {
  auvplan::RandomStream rng(0x6e11d + n);
  std::vector<double> z(n * n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      z[j * n + i] =
          -2000.0 +
          300.0 * std::sin(0.05 * static_cast<double>(i)) * std::cos(0.07 * static_cast<double>(j)) +
          20.0 * rng.uniform01();
    }
  }
  // UTM-like origin: the rigorous walk must cope with large offsets at no extra cost.
  return HeightField::create(500000.0, 4000000.0, 100.0, 100.0, n, n, std::move(z)).value();
}

const HeightField& terrain(std::size_t n) {
  static const HeightField t40 = make_terrain(40);
  static const HeightField t500 = make_terrain(500);
  static const HeightField t2000 = make_terrain(2000);
  return n == 40 ? t40 : (n == 500 ? t500 : t2000);
}

// Segments: "crossing" ones between random points of the grid (hundreds to thousands of cells),
// and "leg" ones about 6 cells long (a route leg of 100 on a 40x40 map).
std::vector<Segment3> make_segments(const HeightField& f, bool legs) {
  auvplan::RandomStream rng(0xbe7c4 + f.nx() + (legs ? 1 : 0));
  const double w = static_cast<double>(f.nx() - 1) * f.spacing_x_m();
  std::vector<Segment3> out;
  for (int k = 0; k < 256; ++k) {
    const double ax = f.origin_x_m() + rng.uniform(0.01, 0.99) * w,
                 ay = f.origin_y_m() + rng.uniform(0.01, 0.99) * w;
    double bx = f.origin_x_m() + rng.uniform(0.01, 0.99) * w,
           by = f.origin_y_m() + rng.uniform(0.01, 0.99) * w;
    if (legs) {
      const double angle = rng.uniform(0.0, 6.283185307179586), len = 6.0 * f.spacing_x_m();
      bx = std::clamp(ax + len * std::cos(angle), f.origin_x_m() + 1.0, f.origin_x_m() + w - 1.0);
      by = std::clamp(ay + len * std::sin(angle), f.origin_y_m() + 1.0, f.origin_y_m() + w - 1.0);
    }
    out.push_back({{ax, ay, rng.uniform(-1800.0, -1000.0)}, {bx, by, rng.uniform(-1800.0, -1000.0)}});
  }
  return out;
}

void run(benchmark::State& state, bool rigorous, bool legs) {
  const HeightField& f = terrain(static_cast<std::size_t>(state.range(0)));
  const std::vector<Segment3> segments = make_segments(f, legs);
  const auvplan::FpEnvironmentGuard guard;  // one guard per batch, as the evaluator holds it
  std::size_t k = 0;
  double cells = 0.0;
  double segs = 0.0;
  for (auto _ : state) {
    const Segment3& s = segments[k++ & 255u];
    if (rigorous) {
      const auto c = auvplan::vertical_clearance(guard, f, s);
      benchmark::DoNotOptimize(c);
      cells += static_cast<double>(c->cells_crossed);
    } else {
      const PlainResult c = plain_vertical_clearance(f, s);
      benchmark::DoNotOptimize(c);
      cells += static_cast<double>(c.cells);
    }
    segs += 1.0;
  }
  state.counters["cells_per_segment"] = benchmark::Counter(cells / std::max(segs, 1.0));
  state.counters["time_per_cell"] =
      benchmark::Counter(cells, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Peer baseline for surface_distance: what one writes with CGAL's plain double kernel: the
// triangles of the cells within the (plain) vertical clearance of the segment's bounding box,
// exact-looking formulas in doubles, no enclosure.
double plain_surface_distance(const HeightField& f, const Segment3& s) {
  using K = CGAL::Simple_cartesian<double>;
  const double vc = plain_vertical_clearance(f, s).min_clearance_m;
  if (vc <= 0.0) return 0.0;
  const double hx = f.spacing_x_m(), hy = f.spacing_y_m();
  auto idx = [](double q, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(std::floor(q), 0.0, static_cast<double>(n - 2)));
  };
  const std::size_t i0 = idx((std::min(s.a.x, s.b.x) - vc - f.origin_x_m()) / hx, f.nx());
  const std::size_t i1 = idx((std::max(s.a.x, s.b.x) + vc - f.origin_x_m()) / hx, f.nx());
  const std::size_t j0 = idx((std::min(s.a.y, s.b.y) - vc - f.origin_y_m()) / hy, f.ny());
  const std::size_t j1 = idx((std::max(s.a.y, s.b.y) + vc - f.origin_y_m()) / hy, f.ny());
  const K::Point_3 a(s.a.x, s.a.y, s.a.z), b(s.b.x, s.b.y, s.b.z);
  const K::Segment_3 seg(a, b);
  auto node = [&](std::size_t i, std::size_t j) {
    return K::Point_3(f.origin_x_m() + static_cast<double>(i) * hx,
                      f.origin_y_m() + static_cast<double>(j) * hy, f.node_elevation_m(i, j));
  };
  double best = vc * vc;
  for (std::size_t j = j0; j <= j1; ++j) {
    for (std::size_t i = i0; i <= i1; ++i) {
      for (int upper = 0; upper < 2; ++upper) {
        const K::Triangle_3 tri(node(i, j), upper == 0 ? node(i + 1, j) : node(i, j + 1), node(i + 1, j + 1));
        if (CGAL::do_intersect(seg, tri)) return 0.0;
        best = std::min(best, CGAL::squared_distance(a, tri));
        best = std::min(best, CGAL::squared_distance(b, tri));
        for (int e = 0; e < 3; ++e) {
          best = std::min(best,
                          CGAL::squared_distance(seg, K::Segment_3(tri.vertex(e), tri.vertex((e + 1) % 3))));
        }
      }
    }
  }
  return std::sqrt(best);
}

// Route legs about 6 cells long, 10-60 m above the seabed under their start (the final check of
// a planned route's legs).
void run_distance(benchmark::State& state, bool rigorous) {
  const HeightField& f = terrain(static_cast<std::size_t>(state.range(0)));
  std::vector<Segment3> segments = make_segments(f, true);
  auvplan::RandomStream rng(0xd157);
  for (Segment3& s : segments) {
    const auvplan::FpEnvironmentGuard g;
    const double ground = auvplan::seabed_elevation(g, f, s.a.x, s.a.y)->hi();
    s.a.z = ground + rng.uniform(10.0, 60.0);
    s.b.z = s.a.z + rng.uniform(-20.0, 20.0);
  }
  const auvplan::FpEnvironmentGuard guard;
  std::size_t k = 0;
  for (auto _ : state) {
    const Segment3& s = segments[k++ & 255u];
    if (rigorous) {
      const auto d = auvplan::surface_distance(guard, f, s);
      benchmark::DoNotOptimize(d);
    } else {
      const double d = plain_surface_distance(f, s);
      benchmark::DoNotOptimize(d);
    }
  }
}

void BM_Rigorous_SurfaceDistance_Leg(benchmark::State& s) {
  run_distance(s, true);
}
void BM_PlainDoublePeer_SurfaceDistance_Leg(benchmark::State& s) {
  run_distance(s, false);
}
BENCHMARK(BM_Rigorous_SurfaceDistance_Leg)->Arg(40)->Arg(500);
BENCHMARK(BM_PlainDoublePeer_SurfaceDistance_Leg)->Arg(40)->Arg(500);

void BM_Rigorous_Crossing(benchmark::State& s) {
  run(s, true, false);
}
void BM_PlainDouble_Crossing(benchmark::State& s) {
  run(s, false, false);
}
void BM_Rigorous_Leg(benchmark::State& s) {
  run(s, true, true);
}
void BM_PlainDouble_Leg(benchmark::State& s) {
  run(s, false, true);
}

BENCHMARK(BM_Rigorous_Crossing)->Arg(40)->Arg(500)->Arg(2000);
BENCHMARK(BM_PlainDouble_Crossing)->Arg(40)->Arg(500)->Arg(2000);
BENCHMARK(BM_Rigorous_Leg)->Arg(40)->Arg(500)->Arg(2000);
BENCHMARK(BM_PlainDouble_Leg)->Arg(40)->Arg(500)->Arg(2000);

}  // namespace

BENCHMARK_MAIN();
