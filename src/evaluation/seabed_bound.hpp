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

// The leg p -> q lies provably over the grid, in the cells [i0, i1] x [j0, j1] that cell_range gives
// for its bounding box (every cell whose closed extent can meet the leg). exact_slopes is
// HeightField::exact_node_differences() (the four node differences of every cell's two planes are
// exact doubles; otherwise each is widened to an enclosure). Needs the kernel FP environment (a
// FpEnvironmentGuard held by the caller).
//
// Lower bound: every point P(t) of the leg lies in a closed triangle T of one of those cells, where
// the surface is S_T, so its clearance is c_T(t) >= min(c_T(0), c_T(1)) (c_T affine on [0, 1]);
// c_T(0) and c_T(1) are bounded below by z - (an upper bound of S_T at the end point's enclosed
// grid coordinates). The minimum over the cells' triangles and the two ends is therefore a lower
// bound of the leg's minimum clearance. It is exact up to rounding when the leg stays in one
// triangle, and loose where a plane is extrapolated far from its triangle.
// Upper bound: the clearance at the leg's lower end point e (any point of the leg bounds the
// minimum from above) is z_e - S(e), and S(e) = S_T(e) for a triangle T whose closure holds e:
// among the triangles of the cells whose enclosed local coordinates (u - m, v - j) can lie in
// [0, 1]^2, on the side of the diagonal (u - m) - (v - j) that they can lie on, so S(e) >= the least
// lower bound of S_T(e) over them (the kernel's seabed_elevation uses the same candidates).
// Every operation is rounded outwards (round_down / round_up).
inline PlaneClearanceBound plane_clearance_bound(const SeabedGridView& g, bool exact_slopes, const Vec3& p,
                                                 const Vec3& q, std::size_t i0, std::size_t i1, std::size_t j0,
                                                 std::size_t j1) noexcept {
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
  const int low_end = p.z <= q.z ? 0 : 1;
  double lo = std::numeric_limits<double>::infinity();
  double surface_at_low_end = std::numeric_limits<double>::infinity();  // least lower bound of S(e)
  for (std::size_t j = j0; j <= j1; ++j) {
    const double jd = static_cast<double>(j);
    for (std::size_t i = i0; i <= i1; ++i) {
      const double md = static_cast<double>(i);
      const double h00 = g.node(i, j), h10 = g.node(i + 1, j), h01 = g.node(i, j + 1), h11 = g.node(i + 1, j + 1);
      // Slopes (g1, g2) of LR then UL.
      const double slope[4] = {h10 - h00, h11 - h10, h11 - h01, h01 - h00};
      double s_lo[4], s_hi[4];
      for (int n = 0; n < 4; ++n) {
        s_lo[n] = exact_slopes ? slope[n] : round_down(slope[n]);
        s_hi[n] = exact_slopes ? slope[n] : round_up(slope[n]);
      }
      for (int e = 0; e < 2; ++e) {
        const double um_lo = round_down(u_lo[e] - md), um_hi = round_up(u_hi[e] - md);
        const double vj_lo = round_down(v_lo[e] - jd), vj_hi = round_up(v_hi[e] - jd);
        for (int t = 0; t < 2; ++t) {
          const double top = round_up(round_up(h00 + product_upper(s_lo[2 * t], s_hi[2 * t], um_lo, um_hi)) +
                                      product_upper(s_lo[2 * t + 1], s_hi[2 * t + 1], vj_lo, vj_hi));
          lo = std::min(lo, round_down(z[e] - top));
        }
        if (e != low_end) continue;
        const bool in_cell = um_hi >= 0.0 && um_lo <= 1.0 && vj_hi >= 0.0 && vj_lo <= 1.0;
        if (!in_cell) continue;
        // Side of the diagonal: LR has (u - m) - (v - j) >= 0, UL <= 0.
        const bool may_be_lr = round_up(um_hi - vj_lo) >= 0.0;
        const bool may_be_ul = round_down(um_lo - vj_hi) <= 0.0;
        for (int t = 0; t < 2; ++t) {
          if (t == 0 ? !may_be_lr : !may_be_ul) continue;
          const double bottom =
              round_down(round_down(h00 + product_lower(s_lo[2 * t], s_hi[2 * t], um_lo, um_hi)) +
                         product_lower(s_lo[2 * t + 1], s_hi[2 * t + 1], vj_lo, vj_hi));
          surface_at_low_end = std::min(surface_at_low_end, bottom);
        }
      }
    }
  }
  PlaneClearanceBound out;
  out.lo = lo;
  if (surface_at_low_end < std::numeric_limits<double>::infinity()) out.hi = round_up(z[low_end] - surface_at_low_end);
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
