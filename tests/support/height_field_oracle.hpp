// Exact oracles and random terrain/segment generators for the height-field tests.
//
// The oracle works in exact rationals (CGAL::Gmpq): node (i, j) is at (x0 + i hx, y0 + j hy)
// exactly, each triangle's plane is exact, and for every triangle of every cell the segment's
// horizontal projection may meet, the exact parameter range [alpha, beta] where P(t) lies in the
// closed triangle is clipped exactly; the clearance is linear there, so the exact minimum is the
// least value at those range ends (docs/numerics-heightfield.md, section 5).
#pragma once

#include <CGAL/Gmpq.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "auvplan/geometry/height_field.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::testing {

using Rational = CGAL::Gmpq;

struct ExactClearance {
  Rational minimum;
  Rational parameter;     // a t where the minimum is attained
  std::size_t cells = 0;  // cells with a triangle whose closed region the segment meets
};

struct ExactSegmentInGrid {
  Rational u0, v0, du, dv, z0, dz;
};

inline ExactSegmentInGrid exact_segment(const HeightField& f, const Segment3& s) {
  const Rational hx(f.spacing_x_m());
  const Rational hy(f.spacing_y_m());
  ExactSegmentInGrid e;
  e.u0 = (Rational(s.a.x) - Rational(f.origin_x_m())) / hx;
  e.v0 = (Rational(s.a.y) - Rational(f.origin_y_m())) / hy;
  e.du = (Rational(s.b.x) - Rational(s.a.x)) / hx;
  e.dv = (Rational(s.b.y) - Rational(s.a.y)) / hy;
  e.z0 = Rational(s.a.z);
  e.dz = Rational(s.b.z) - Rational(s.a.z);
  return e;
}

// Clips [lo, hi] by q0 + t dq >= level (at_least) or <= level. Returns false if empty.
inline bool exact_clip(Rational& lo, Rational& hi, const Rational& q0, const Rational& dq,
                       const Rational& level, bool at_least) {
  if (CGAL::sign(dq) == CGAL::ZERO) {
    const bool holds = at_least ? q0 >= level : q0 <= level;
    return holds && lo <= hi;
  }
  const Rational t = (level - q0) / dq;
  if ((CGAL::sign(dq) == CGAL::POSITIVE) == at_least) {
    if (t > lo) lo = t;
  } else {
    if (t < hi) hi = t;
  }
  return lo <= hi;
}

// Clearance on the plane of triangle (m, j, upper) at parameter t, exact.
inline Rational exact_plane_clearance(const HeightField& f, const ExactSegmentInGrid& e, std::size_t m,
                                      std::size_t j, bool upper, const Rational& t) {
  const Rational h00(f.node_elevation_m(m, j));
  const Rational h10(f.node_elevation_m(m + 1, j));
  const Rational h01(f.node_elevation_m(m, j + 1));
  const Rational h11(f.node_elevation_m(m + 1, j + 1));
  const Rational fu = e.u0 + t * e.du - Rational(static_cast<double>(m));
  const Rational fv = e.v0 + t * e.dv - Rational(static_cast<double>(j));
  const Rational s =
      upper ? h00 + (h11 - h01) * fu + (h01 - h00) * fv : h00 + (h10 - h00) * fu + (h11 - h10) * fv;
  return e.z0 + t * e.dz - s;
}

// Exact clearance at parameter t (the point's triangle found exactly).
inline Rational exact_clearance_at(const HeightField& f, const Segment3& s, const Rational& t) {
  const ExactSegmentInGrid e = exact_segment(f, s);
  const Rational u = e.u0 + t * e.du;
  const Rational v = e.v0 + t * e.dv;
  auto cell_of = [](const Rational& q, std::size_t n) {
    auto i = static_cast<std::int64_t>(std::floor(CGAL::to_double(q)));
    // to_double may round across an integer: correct exactly.
    while (Rational(static_cast<double>(i)) > q) --i;
    while (Rational(static_cast<double>(i + 1)) <= q) ++i;
    return static_cast<std::size_t>(std::clamp<std::int64_t>(i, 0, static_cast<std::int64_t>(n) - 2));
  };
  const std::size_t m = cell_of(u, f.nx());
  const std::size_t j = cell_of(v, f.ny());
  const bool upper = (u - Rational(static_cast<double>(m))) < (v - Rational(static_cast<double>(j)));
  return exact_plane_clearance(f, e, m, j, upper, t);
}

inline ExactClearance exact_vertical_clearance(const HeightField& f, const Segment3& s) {
  const ExactSegmentInGrid e = exact_segment(f, s);
  const Rational u1 = e.u0 + e.du;
  const Rational v1 = e.v0 + e.dv;
  const auto last_m = static_cast<std::int64_t>(f.nx()) - 2;
  const auto last_j = static_cast<std::int64_t>(f.ny()) - 2;
  auto index_range = [](const Rational& a, const Rational& b, std::int64_t last) {
    const double lo = std::min(CGAL::to_double(a), CGAL::to_double(b));
    const double hi = std::max(CGAL::to_double(a), CGAL::to_double(b));
    // One cell of slack each side: over-inclusion is harmless (the clip below is exact).
    const auto first = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(lo)) - 1, 0, last);
    const auto final = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(hi)) + 1, 0, last);
    return std::pair<std::int64_t, std::int64_t>(first, final);
  };
  ExactClearance result;
  bool have = false;
  const auto [m_first, m_last] = index_range(e.u0, u1, last_m);
  const Rational w0 = e.u0 - e.v0;
  const Rational dw = e.du - e.dv;
  for (std::int64_t m = m_first; m <= m_last; ++m) {
    const Rational md(static_cast<double>(m));
    Rational col_lo(0), col_hi(1);
    if (!exact_clip(col_lo, col_hi, e.u0, e.du, md, true)) continue;
    if (!exact_clip(col_lo, col_hi, e.u0, e.du, md + 1, false)) continue;
    const auto [j_first, j_last] = index_range(e.v0 + col_lo * e.dv, e.v0 + col_hi * e.dv, last_j);
    for (std::int64_t j = j_first; j <= j_last; ++j) {
      const Rational jd(static_cast<double>(j));
      const Rational k = md - jd;
      bool cell_met = false;
      for (int upper = 0; upper < 2; ++upper) {
        Rational lo(0), hi(1);
        bool ok = upper == 0
                      ? exact_clip(lo, hi, e.u0, e.du, md + 1, false) &&
                            exact_clip(lo, hi, e.v0, e.dv, jd, true) && exact_clip(lo, hi, w0, dw, k, true)
                      : exact_clip(lo, hi, e.u0, e.du, md, true) &&
                            exact_clip(lo, hi, e.v0, e.dv, jd + 1, false) &&
                            exact_clip(lo, hi, w0, dw, k, false);
        if (!ok) continue;
        cell_met = true;
        for (const Rational* t : {&lo, &hi}) {
          const Rational c = exact_plane_clearance(f, e, static_cast<std::size_t>(m),
                                                   static_cast<std::size_t>(j), upper == 1, *t);
          if (!have || c < result.minimum) {
            result.minimum = c;
            result.parameter = *t;
            have = true;
          }
        }
      }
      if (cell_met) ++result.cells;
    }
  }
  return result;
}

// ---- generators ------------------------------------------------------------------------------

enum class TerrainKind { smooth, spiky, flat_patches, integer_steps };

struct RandomTerrain {
  HeightField field;
  bool exact_nodes = false;  // node coordinates exactly representable (for grid-aligned segments)
};

inline RandomTerrain random_terrain(RandomStream& rng, std::size_t max_nodes_per_axis = 24) {
  const std::size_t nx = 2 + rng.uniform_index(max_nodes_per_axis - 1);
  const std::size_t ny = 2 + rng.uniform_index(max_nodes_per_axis - 1);
  const bool exact_nodes = rng.uniform01() < 0.5;
  double hx = 0.0, hy = 0.0, ox = 0.0, oy = 0.0;
  if (exact_nodes) {
    const double spacings[] = {1.0, 0.5, 2.0, 100.0, 250.0, 0.125};
    hx = spacings[rng.uniform_index(6)];
    hy = rng.uniform01() < 0.5 ? hx : spacings[rng.uniform_index(6)];
    ox = rng.uniform01() < 0.5
             ? 0.0
             : static_cast<double>(500000 + 100 * static_cast<int>(rng.uniform_index(5000)));
    oy = rng.uniform01() < 0.5
             ? -1000.0
             : static_cast<double>(4000000 + 100 * static_cast<int>(rng.uniform_index(5000)));
  } else {
    hx = rng.uniform(0.3, 300.0);
    hy = rng.uniform01() < 0.3 ? hx : rng.uniform(0.3, 300.0);
    ox = rng.uniform01() < 0.5 ? rng.uniform(-50.0, 50.0) : rng.uniform(4e5, 1.2e6);
    oy = rng.uniform01() < 0.5 ? rng.uniform(-50.0, 50.0) : rng.uniform(1e6, 5e6);
  }
  const auto kind = static_cast<TerrainKind>(rng.uniform_index(4));
  std::vector<double> z(nx * ny);
  // A third of the terrains straddle the sea surface (coasts): mixed-sign fractional neighbours make
  // node differences inexact, which exercises the walk's interval-slope path.
  const double base = rng.uniform01() < 0.35 ? rng.uniform(-3.0, 3.0) : -rng.uniform(5.0, 4000.0);
  const double relief = rng.uniform(0.1, 300.0);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      double e = base + relief * std::sin(0.3 * static_cast<double>(i) + 0.2 * static_cast<double>(j)) +
                 0.1 * relief * (rng.uniform01() - 0.5);
      switch (kind) {
        case TerrainKind::smooth:
          break;
        case TerrainKind::spiky:
          if (rng.uniform01() < 0.08) e += (rng.uniform01() < 0.5 ? -1.0 : 1.0) * rng.uniform(100.0, 3000.0);
          if (rng.uniform01() < 0.01)
            e += (rng.uniform01() < 0.5 ? -1.0 : 1.0) * rng.uniform(1e5, 5e6);  // extreme
          break;
        case TerrainKind::flat_patches:
          if ((i / 3 + j / 3) % 2 == 0) e = base;
          break;
        case TerrainKind::integer_steps:
          e = std::round(e / 10.0) * 10.0;
          break;
      }
      z[j * nx + i] = e;
    }
  }
  auto field = HeightField::create(ox, oy, hx, hy, nx, ny, std::move(z));
  return {std::move(field.value()), exact_nodes};
}

enum class SegmentKind {
  random,
  short_random,
  tiny,
  vertical,
  along_x_line,
  along_y_line,
  along_diagonal,
  to_node,
  through_node,
  grazing_node,
  count
};

// A segment inside the field of the given kind; z chosen near the surface so minima are small.
// exact_nodes: node coordinates are exact doubles, so segments may lie exactly on grid lines and
// end exactly on nodes or on the border; otherwise every end point is kept 1e-6 of the extent inside.
inline Segment3 random_segment(RandomStream& rng, const HeightField& f, SegmentKind kind, bool exact_nodes) {
  const double hx = f.spacing_x_m(), hy = f.spacing_y_m();
  const double ox = f.origin_x_m(), oy = f.origin_y_m();
  const double wx = static_cast<double>(f.nx() - 1) * hx;
  const double wy = static_cast<double>(f.ny() - 1) * hy;
  auto node = [&](std::size_t i, std::size_t j) {
    return Vec3{ox + static_cast<double>(i) * hx, oy + static_cast<double>(j) * hy, f.node_elevation_m(i, j)};
  };
  auto inside = [&](double x, double y) {
    // Keep a margin of 1e-6 of the extent so rounding never pushes a point out of the grid.
    const double mx = 1e-6 * wx, my = 1e-6 * wy;
    return Vec3{std::clamp(x, ox + mx, ox + wx - mx), std::clamp(y, oy + my, oy + wy - my), 0.0};
  };
  auto random_point = [&] { return inside(ox + rng.uniform01() * wx, oy + rng.uniform01() * wy); };
  auto random_node = [&] { return node(rng.uniform_index(f.nx()), rng.uniform_index(f.ny())); };
  Vec3 a, b;
  switch (kind) {
    case SegmentKind::random:
    case SegmentKind::count:
      a = random_point();
      b = random_point();
      break;
    case SegmentKind::short_random: {
      a = random_point();
      b = inside(a.x + rng.uniform(-3.0, 3.0) * hx, a.y + rng.uniform(-3.0, 3.0) * hy);
      break;
    }
    case SegmentKind::tiny: {
      a = random_point();
      b = inside(a.x + rng.uniform(-1e-9, 1e-9) * hx, a.y + rng.uniform(-1e-9, 1e-9) * hy);
      break;
    }
    case SegmentKind::vertical:
      a = rng.uniform01() < 0.5 ? random_point() : random_node();
      b = a;
      break;
    case SegmentKind::along_x_line: {
      const Vec3 n = node(rng.uniform_index(f.nx()), 0);
      a = {n.x, oy + rng.uniform01() * wy, 0};
      b = {n.x, oy + rng.uniform01() * wy, 0};
      if (rng.uniform01() < 0.3) b.y = node(0, rng.uniform_index(f.ny())).y;
      break;
    }
    case SegmentKind::along_y_line: {
      const Vec3 n = node(0, rng.uniform_index(f.ny()));
      a = {ox + rng.uniform01() * wx, n.y, 0};
      b = {ox + rng.uniform01() * wx, n.y, 0};
      break;
    }
    case SegmentKind::along_diagonal: {
      // From node (i, j) along (hx, hy): exactly on the diagonals when node coordinates are exact.
      const std::size_t steps = std::min(f.nx(), f.ny()) - 1;
      const std::size_t i = rng.uniform_index(f.nx() - steps), j = rng.uniform_index(f.ny() - steps);
      const Vec3 n = node(i, j);
      const double s0 = std::floor(rng.uniform01() * static_cast<double>(steps) * 4.0) / 4.0;
      const double s1 = std::floor(rng.uniform01() * static_cast<double>(steps) * 4.0) / 4.0;
      a = {n.x + s0 * hx, n.y + s0 * hy, 0};
      b = {n.x + s1 * hx, n.y + s1 * hy, 0};
      break;
    }
    case SegmentKind::to_node:
      a = random_point();
      b = random_node();
      break;
    case SegmentKind::through_node: {
      const Vec3 n = random_node();
      const double dx = rng.uniform(-2.0, 2.0) * hx, dy = rng.uniform(-2.0, 2.0) * hy;
      a = inside(n.x - dx, n.y - dy);
      b = inside(n.x + dx, n.y + dy);
      break;
    }
    case SegmentKind::grazing_node: {
      const Vec3 n = random_node();
      a = inside(n.x - rng.uniform(0.0, 2.0) * hx, n.y - rng.uniform(0.0, 2.0) * hy);
      b = n;
      if (rng.uniform01() < 0.5) std::swap(a, b);
      break;
    }
  }
  // z: near the surface at the ends (above, touching or below), or exactly at a node elevation.
  auto surface_z = [&](const Vec3& p) {
    const std::size_t i =
        std::min(f.nx() - 1, static_cast<std::size_t>(std::max(0.0, std::round((p.x - ox) / hx))));
    const std::size_t j =
        std::min(f.ny() - 1, static_cast<std::size_t>(std::max(0.0, std::round((p.y - oy) / hy))));
    return f.node_elevation_m(i, j);
  };
  const double offsets[] = {0.0, 1.0, -1.0, 50.0, 1e-9, 1e-3};
  a.z = surface_z(a) + offsets[rng.uniform_index(6)] * rng.uniform(0.0, 2.0);
  b.z = surface_z(b) + offsets[rng.uniform_index(6)] * rng.uniform(0.0, 2.0);
  if (rng.uniform01() < 0.1) b.z = a.z;
  if (!exact_nodes) {
    const Vec3 ca = inside(a.x, a.y), cb = inside(b.x, b.y);
    a.x = ca.x, a.y = ca.y, b.x = cb.x, b.y = cb.y;
  }
  return {a, b};
}

}  // namespace auvplan::testing
