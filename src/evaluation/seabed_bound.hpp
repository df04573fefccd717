// A cheap rigorous enclosure of a leg's minimum vertical clearance over a gridded seabed from the
// planes of the triangles under it, used by the search before the kernel's exact walk (not
// installed; docs/evaluator.md §5 "Seabed clearance", the plane bound).
//
// The surface (include/auvplan/geometry/height_field.hpp) is two planar triangles per cell: cell
// (m, j) is split by its diagonal from node (m, j) to node (m + 1, j + 1) into
//   LR (nodes (m,j), (m+1,j), (m+1,j+1)): S = h00 + (h10 - h00) (u - m) + (h11 - h10) (v - j),
//   UL (nodes (m,j), (m,j+1), (m+1,j+1)): S = h00 + (h11 - h01) (u - m) + (h01 - h00) (v - j),
// in grid coordinates u = (x - x0) / hx, v = (y - y0) / hy (the kernel's notation,
// docs/numerics-heightfield.md §2). Along the leg P(t) = p + t (q - p), u, v and z are affine in t,
// so the clearance to the EXTENDED plane of any triangle T, c_T(t) = z(t) - S_T(u(t), v(t)), is
// affine in t on the whole of [0, 1].
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/vec3.hpp"
#include "evaluation/evaluator_detail.hpp"

namespace auvplan::evaluation_detail {

struct PlaneClearanceBound {
  double lo = -std::numeric_limits<double>::infinity();  // <= the leg's minimum clearance
  double hi = std::numeric_limits<double>::infinity();   // >= it
};

// Upper / lower bound of g * x over g in [g_lo, g_hi] and x in [x_lo, x_hi] (finite bounds). A point
// slope (g_lo == g_hi) needs one product.
inline double product_upper(double g_lo, double g_hi, double x_lo, double x_hi) noexcept {
  if (g_lo == g_hi) return round_up(g_lo >= 0.0 ? g_lo * x_hi : g_lo * x_lo);
  return round_up(std::max(std::max(g_lo * x_lo, g_lo * x_hi), std::max(g_hi * x_lo, g_hi * x_hi)));
}
inline double product_lower(double g_lo, double g_hi, double x_lo, double x_hi) noexcept {
  if (g_lo == g_hi) return round_down(g_lo >= 0.0 ? g_lo * x_lo : g_lo * x_hi);
  return round_down(std::min(std::min(g_lo * x_lo, g_lo * x_hi), std::min(g_hi * x_lo, g_hi * x_hi)));
}

// Enclosure [lo, hi] of the grid coordinate (c - origin) / spacing from an enclosure
// [inverse_lo, inverse_hi] (> 0) of 1 / spacing: the difference is rounded outwards, and the
// product of a number of known sign with a positive interval is monotone.
inline void grid_coordinate(double c, double origin, double inverse_lo, double inverse_hi, double& lo,
                            double& hi) noexcept {
  const double d = c - origin;
  const double d_lo = round_down(d), d_hi = round_up(d);
  lo = round_down(d_lo >= 0.0 ? d_lo * inverse_lo : d_lo * inverse_hi);
  hi = round_up(d_hi >= 0.0 ? d_hi * inverse_hi : d_hi * inverse_lo);
}

// The two planes of cell (m, j): its lowest node h00 = S at (m, j) and the slopes (g1, g2) of LR
// then UL, each as an enclosure [s_lo, s_hi] (a point when the node differences are exact).
struct CellPlanes {
  double h00 = 0.0;
  double s_lo[4] = {0.0, 0.0, 0.0, 0.0};
  double s_hi[4] = {0.0, 0.0, 0.0, 0.0};
};

inline CellPlanes cell_planes(const SeabedGridView& g, bool exact_slopes, std::size_t m, std::size_t j) noexcept {
  CellPlanes c;
  c.h00 = g.node(m, j);
  const double h10 = g.node(m + 1, j), h01 = g.node(m, j + 1), h11 = g.node(m + 1, j + 1);
  const double slope[4] = {h10 - c.h00, h11 - h10, h11 - h01, h01 - c.h00};
  for (int n = 0; n < 4; ++n) {
    c.s_lo[n] = exact_slopes ? slope[n] : round_down(slope[n]);
    c.s_hi[n] = exact_slopes ? slope[n] : round_up(slope[n]);
  }
  return c;
}

// Upper (lower) bound of plane t (0: LR, 1: UL) of a cell at local coordinates u - m in
// [um_lo, um_hi], v - j in [vj_lo, vj_hi].
inline double plane_upper(const CellPlanes& c, int t, double um_lo, double um_hi, double vj_lo, double vj_hi) noexcept {
  return round_up(round_up(c.h00 + product_upper(c.s_lo[2 * t], c.s_hi[2 * t], um_lo, um_hi)) +
                  product_upper(c.s_lo[2 * t + 1], c.s_hi[2 * t + 1], vj_lo, vj_hi));
}
inline double plane_lower(const CellPlanes& c, int t, double um_lo, double um_hi, double vj_lo, double vj_hi) noexcept {
  return round_down(round_down(c.h00 + product_lower(c.s_lo[2 * t], c.s_hi[2 * t], um_lo, um_hi)) +
                    product_lower(c.s_lo[2 * t + 1], c.s_hi[2 * t + 1], vj_lo, vj_hi));
}

// The leg p -> q lies provably over the grid, in the cells [i0, i1] x [j0, j1] that cell_range gives
// for its bounding box (every cell whose closed extent can meet the leg). exact_slopes is
// HeightField::exact_node_differences() (the four node differences of every cell's two planes are
// exact doubles; otherwise each is widened to an enclosure). Needs the kernel FP environment (a
// FpEnvironmentGuard held by the caller).
//
// Lower bound. Every point P(t) of the leg lies in a closed triangle T of a cell it meets, where the
// surface is S_T, and c_T is affine, so over any t-range R that holds the leg's part in that cell,
// c >= min of c_T at the two ends of R. Two choices of R:
//  * a box of at most 4 cells: R = [0, 1] for every cell of the box (c_T at the leg's end points);
//    exact up to rounding when the leg stays in one triangle;
//  * a larger box (a long or diagonal leg, whose box has far more cells than the leg meets): the leg
//    is cut at the grid lines of the axis a along which it crosses more cells. Over strip k (the
//    closed cells of column or row k) its a lies in S_k = [max(a_min, node_lo(k)), min(a_max,
//    node_hi(k + 1))] (node coordinates enclosed; an empty S_k holds no point), and R = the t-range
//    of a in S_k, whose ends are the leg's points with a = the ends of S_k. There b and z (affine in a
//    along the leg, q.a != p.a) are enclosed by interval evaluation and clipped to the leg's own
//    ranges; b is affine over R, so the rows [r0, r1] that cell_range gives for the hull of the two
//    ends' b hold every cell of the strip that the leg meets. Only the cells (k, r0..r1) are visited.
// In both cases c_T at an end is bounded below by (lower bound of z there) - (upper bound of S_T at
// the enclosed grid coordinates there), and the least of those bounds is a lower bound of the leg's
// minimum clearance.
// Upper bound: the clearance at the leg's lower end point e (any point of the leg bounds the
// minimum from above) is z_e - S(e), and S(e) = S_T(e) for a triangle T whose closure holds e:
// among the triangles of the cells around e (cell_range of its coordinates) whose enclosed local
// coordinates (u - m, v - j) can lie in [0, 1]^2, on the side of the diagonal (u - m) - (v - j) that
// they can lie on; so S(e) >= the least lower bound of S_T(e) over them (the kernel's
// seabed_elevation uses the same candidates).
// Every operation is rounded outwards (round_down / round_up).
inline PlaneClearanceBound plane_clearance_bound(const SeabedGridView& g, bool exact_slopes, const Vec3& p,
                                                 const Vec3& q, std::size_t i0, std::size_t i1, std::size_t j0,
                                                 std::size_t j1) noexcept {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // The view's inverse spacings are the rounded quotients 1 / spacing: within one ulp of the exact
  // ones, so one round_down / round_up each encloses them.
  const double ix_lo = round_down(g.inverse_spacing_x), ix_hi = round_up(g.inverse_spacing_x);
  const double iy_lo = round_down(g.inverse_spacing_y), iy_hi = round_up(g.inverse_spacing_y);
  double u_lo[2], u_hi[2], v_lo[2], v_hi[2];
  grid_coordinate(p.x, g.origin_x_m, ix_lo, ix_hi, u_lo[0], u_hi[0]);
  grid_coordinate(q.x, g.origin_x_m, ix_lo, ix_hi, u_lo[1], u_hi[1]);
  grid_coordinate(p.y, g.origin_y_m, iy_lo, iy_hi, v_lo[0], v_hi[0]);
  grid_coordinate(q.y, g.origin_y_m, iy_lo, iy_hi, v_lo[1], v_hi[1]);
  const double z[2] = {p.z, q.z};
  double lo = inf;

  // c_T at the two ends of a t-range, for the cells [m0, m1] x [r0, r1]; end e has grid coordinates
  // in [eu_lo, eu_hi] x [ev_lo, ev_hi] and z >= ez_lo.
  auto cells_at_ends = [&](std::size_t m0, std::size_t m1, std::size_t r0, std::size_t r1, const double* eu_lo,
                           const double* eu_hi, const double* ev_lo, const double* ev_hi, const double* ez_lo) {
    for (std::size_t j = r0; j <= r1; ++j) {
      const double jd = static_cast<double>(j);
      for (std::size_t m = m0; m <= m1; ++m) {
        const double md = static_cast<double>(m);
        const CellPlanes c = cell_planes(g, exact_slopes, m, j);
        for (int e = 0; e < 2; ++e) {
          const double um_lo = round_down(eu_lo[e] - md), um_hi = round_up(eu_hi[e] - md);
          const double vj_lo = round_down(ev_lo[e] - jd), vj_hi = round_up(ev_hi[e] - jd);
          for (int t = 0; t < 2; ++t) {
            lo = std::min(lo, round_down(ez_lo[e] - plane_upper(c, t, um_lo, um_hi, vj_lo, vj_hi)));
          }
        }
      }
    }
  };

  const double dx_cells = (q.x > p.x ? q.x - p.x : p.x - q.x) * g.inverse_spacing_x;  // only a choice
  const double dy_cells = (q.y > p.y ? q.y - p.y : p.y - q.y) * g.inverse_spacing_y;
  const bool split_x = dx_cells >= dy_cells;
  const double pa = split_x ? p.x : p.y, qa = split_x ? q.x : q.y;
  if ((i1 - i0 + 1) * (j1 - j0 + 1) <= 4 || pa == qa) {
    cells_at_ends(i0, i1, j0, j1, u_lo, u_hi, v_lo, v_hi, z);
  } else {
    const double pb = split_x ? p.y : p.x, qb = split_x ? q.y : q.x;
    const std::size_t k0 = split_x ? i0 : j0, k1 = split_x ? i1 : j1;
    const std::size_t b_first = split_x ? j0 : i0, b_last = split_x ? j1 : i1;
    const double* node_a = split_x ? g.node_x_m : g.node_y_m;
    const double* node_b = split_x ? g.node_y_m : g.node_x_m;
    const double origin_a = split_x ? g.origin_x_m : g.origin_y_m;
    const double origin_b = split_x ? g.origin_y_m : g.origin_x_m;
    const double inverse_b = split_x ? g.inverse_spacing_y : g.inverse_spacing_x;
    const double ia_lo = split_x ? ix_lo : iy_lo, ia_hi = split_x ? ix_hi : iy_hi;
    const double ib_lo = split_x ? iy_lo : ix_lo, ib_hi = split_x ? iy_hi : ix_hi;
    const std::size_t nodes_b = split_x ? g.ny : g.nx;
    const double a_min = std::min(pa, qa), a_max = std::max(pa, qa);
    const double b_min = std::min(pb, qb), b_max = std::max(pb, qb);
    const double z_min = std::min(p.z, q.z);
    const Interval run = Interval(qa) - Interval(pa);  // the exact difference, enclosed; nonzero
    const Interval slope_b = (Interval(qb) - Interval(pb)) / run;
    const Interval slope_z = (Interval(q.z) - Interval(p.z)) / run;
    for (std::size_t k = k0; k <= k1; ++k) {
      const double ends[2] = {std::max(a_min, node_a[2 * k]), std::min(a_max, node_a[2 * (k + 1) + 1])};
      if (ends[0] > ends[1]) continue;
      double ea_lo[2], ea_hi[2], eb_lo[2], eb_hi[2], ez_lo[2];
      double b_low = inf, b_high = -inf;
      for (int e = 0; e < 2; ++e) {
        const Interval offset = Interval(ends[e]) - Interval(pa);
        const Interval b = Interval(pb) + offset * slope_b;
        const Interval zz = Interval(p.z) + offset * slope_z;
        double bl = std::max(b.lo(), b_min), bh = std::min(b.hi(), b_max);
        if (bl > bh) {  // cannot happen (both contain the point's b); stay rigorous anyway
          bl = b_min;
          bh = b_max;
        }
        b_low = std::min(b_low, bl);
        b_high = std::max(b_high, bh);
        ez_lo[e] = std::max(zz.lo(), z_min);
        grid_coordinate(ends[e], origin_a, ia_lo, ia_hi, ea_lo[e], ea_hi[e]);
        double unused = 0.0;
        grid_coordinate(bl, origin_b, ib_lo, ib_hi, eb_lo[e], unused);
        grid_coordinate(bh, origin_b, ib_lo, ib_hi, unused, eb_hi[e]);
      }
      std::size_t r0 = b_first, r1 = b_last;
      if (!cell_range(origin_b, inverse_b, nodes_b, node_b, b_low, b_high, r0, r1)) {
        r0 = b_first;
        r1 = b_last;
      }
      if (split_x) {
        cells_at_ends(k, k, r0, r1, ea_lo, ea_hi, eb_lo, eb_hi, ez_lo);
      } else {
        cells_at_ends(r0, r1, k, k, eb_lo, eb_hi, ea_lo, ea_hi, ez_lo);
      }
    }
  }

  // The surface under the lower end point, from the planes of the triangles that can hold it.
  const int low = p.z <= q.z ? 0 : 1;
  const Vec3& e = low == 0 ? p : q;
  double surface_at_low_end = inf;
  std::size_t m0 = 0, m1 = 0, r0 = 0, r1 = 0;
  if (cell_range(g.origin_x_m, g.inverse_spacing_x, g.nx, g.node_x_m, e.x, e.x, m0, m1) &&
      cell_range(g.origin_y_m, g.inverse_spacing_y, g.ny, g.node_y_m, e.y, e.y, r0, r1)) {
    for (std::size_t j = r0; j <= r1; ++j) {
      for (std::size_t m = m0; m <= m1; ++m) {
        const double um_lo = round_down(u_lo[low] - static_cast<double>(m)), um_hi = round_up(u_hi[low] - static_cast<double>(m));
        const double vj_lo = round_down(v_lo[low] - static_cast<double>(j)), vj_hi = round_up(v_hi[low] - static_cast<double>(j));
        if (!(um_hi >= 0.0 && um_lo <= 1.0 && vj_hi >= 0.0 && vj_lo <= 1.0)) continue;
        const CellPlanes c = cell_planes(g, exact_slopes, m, j);
        // Side of the diagonal: LR has (u - m) - (v - j) >= 0, UL <= 0.
        if (round_up(um_hi - vj_lo) >= 0.0) {
          surface_at_low_end = std::min(surface_at_low_end, plane_lower(c, 0, um_lo, um_hi, vj_lo, vj_hi));
        }
        if (round_down(um_lo - vj_hi) <= 0.0) {
          surface_at_low_end = std::min(surface_at_low_end, plane_lower(c, 1, um_lo, um_hi, vj_lo, vj_hi));
        }
      }
    }
  }
  PlaneClearanceBound out;
  out.lo = lo;
  if (surface_at_low_end < inf) out.hi = round_up(z[low] - surface_at_low_end);
  return out;
}

// Slack by which the search widens the plane bound (both sides) before deciding the margin. The
// bound is a proven enclosure without it; the slack is there so that the search decides a leg
// "clear" only when the report, which decides by the kernel's walk, does too: the kernel repeats its
// walk until its enclosure is at most 1e-9 (1 + |a.z| + |b.z| + |lo|) wide (geometry/height_field.cpp,
// `tight`), so an enclosure widened by ten times that contains the kernel's (both contain the exact
// minimum) and a lower bound >= margin implies the kernel's lower bound >= margin. The same widening
// keeps a seabed amount of the search (margin - lo) >= the report's.
inline double plane_bound_slack_m(double z_p, double z_q, double lo) noexcept {
  return 1e-8 * (1.0 + std::fabs(z_p) + std::fabs(z_q) + (std::isfinite(lo) ? std::fabs(lo) : 0.0));
}

}  // namespace auvplan::evaluation_detail
