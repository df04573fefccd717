// Bounds of the continuous B-spline between two consecutive samples, for the checks of
// EvaluatorOptions::between_samples = BetweenSamples::curve (docs/evaluator.md, "Between the
// samples"). Not installed.
//
// The evaluator's legs are the chords between samples; the vehicle flies the curve. Over one
// sample interval [u_s, u_{s+1}] the curve is cubic between the interior knots inside it, and on a
// sub-interval [a, b] of width D the cubic is fixed by C and C' at its ends (Hermite), with Bezier
// control points
//   B0 = C(a), B1 = C(a) + D/3 C'(a), B2 = C(b) - D/3 C'(b), B3 = C(b).
// By the convex hull property (docs/design/algorithms.md#sec-4; the kernel's bspline_enclosure.hpp uses
// the same facts):
//  * the curve's z lies between the least and largest B_k.z;
//  * the curve minus the chord L(u) (linear in u from the sample at u_s to the one at u_{s+1}) is a
//    cubic on [a, b] with Bezier points E_k = B_k - L(a + k D / 3), so |C_x(u) - L_x(u)| <= max_k
//    |E_k.x| (likewise y, z): the deviation that the seabed allowance turns into metres;
//  * C' lies in the box of its quadratic Bezier points C'(a), 3 (B2 - B1) / D, C'(b), and C'' in the
//    box of 6 (B2 - 2 B1 + B0) / D^2 and 6 (B3 - 2 B2 + B1) / D^2, so the curvature |C' x C''| /
//    |C'|^3 is at most |box(C') x box(C'')|_max / (distance of box(C') from 0)^3 and the pitch
//    tangent |C'_z| / |C'_xy| at most max |box_z| / (distance of the box's xy-projection from 0).
// C and C' at samples and knots come from BSplineRoute's tabulated bases in plain doubles, so they
// differ from the exact curve's by rounding (a few ulps of the control points' magnitude) and the
// sample points by the region snap (<= 1e-9 (|v| + 1), evaluator.cpp sample_route). Every bound
// below is widened by an a-priori slack far beyond both: 1e-8 (1 + M) m for positions (M the
// largest coordinate magnitude of the leg's points), carried through the formulas (the second
// derivative's points by 24 slack / D^2), and a relative 1e-9 on the curvature and pitch bounds.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "auvplan/geometry/vec3.hpp"

namespace auvplan::evaluation_detail {

struct CurveLegBounds {
  double deviation_xy_m = 0.0;  // >= horizontal distance of the curve from the chord at equal u
  double deviation_z_m = 0.0;   // >= vertical distance likewise
  double z_lo_m = 0.0;          // <= the curve's least z over the leg
  double z_hi_m = 0.0;          // >= its largest z
  double curvature_hi = 0.0;    // >= its largest curvature (1/m); +inf where C' may vanish
  double tan_pitch_hi = 0.0;    // >= its largest |C'_z| / |C'_xy|; +inf where C'_xy may vanish
};

namespace curve_detail {

struct Box {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
  void add(const Vec3& v) noexcept {
    const double c[3] = {v.x, v.y, v.z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  void widen(double w) noexcept {
    for (int a = 0; a < 3; ++a) {
      lo[a] -= w;
      hi[a] += w;
    }
  }
  [[nodiscard]] double magnitude(int a) const noexcept { return std::max(std::fabs(lo[a]), std::fabs(hi[a])); }
  // Distance of the box (axes [0, axes)) from the origin: 0 when the box holds it.
  [[nodiscard]] double distance_from_origin(int axes) const noexcept {
    double sum = 0.0;
    for (int a = 0; a < axes; ++a) {
      const double d = lo[a] > 0.0 ? lo[a] : (hi[a] < 0.0 ? -hi[a] : 0.0);
      sum += d * d;
    }
    return std::sqrt(sum);
  }
};

}  // namespace curve_detail

// The bounds of one sample interval [u0, u1] from its breakpoints: u[0] = u0 < ... < u[n-1] = u1
// with C (point) and C' (first) at each (samples at the ends, interior knots between).
// The route's first span (u <= first_knot: control points S, S, S, F1) is the straight segment
// C = S + N(u) (F1 - S), and its last (u >= last_knot: Fn, E, E, E) likewise: there C' vanishes at
// the clamped end, which the box bound cannot see past, but the curvature is 0 and the pitch that
// of the segment's direction (start_direction = F1 - S, end_direction = E - Fn).
inline CurveLegBounds curve_leg_bounds(std::span<const double> u, std::span<const Vec3> point,
                                       std::span<const Vec3> first, double first_knot, double last_knot,
                                       const Vec3& start_direction, const Vec3& end_direction) noexcept {
  using curve_detail::Box;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const std::size_t n = u.size();
  const Vec3& p0 = point[0];
  const Vec3& p1 = point[n - 1];
  const double inverse_span = 1.0 / (u[n - 1] - u[0]);
  double magnitude = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    magnitude = std::max({magnitude, std::fabs(point[k].x), std::fabs(point[k].y), std::fabs(point[k].z)});
  }
  const double slack = 1e-8 * (1.0 + magnitude);
  CurveLegBounds out;
  out.z_lo_m = inf;
  out.z_hi_m = -inf;
  double dev[3] = {0.0, 0.0, 0.0};
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double a = u[k];
    const double b = u[k + 1];
    const double d = b - a;
    const double third = d * (1.0 / 3.0);
    const double inverse_d = 1.0 / d;
    const Vec3 B[4] = {point[k], point[k] + third * first[k], point[k + 1] - third * first[k + 1], point[k + 1]};
    for (int m = 0; m < 4; ++m) {
      out.z_lo_m = std::min(out.z_lo_m, B[m].z);
      out.z_hi_m = std::max(out.z_hi_m, B[m].z);
      const double t = (a + static_cast<double>(m) * third - u[0]) * inverse_span;  // chord parameter of Bezier point m
      const Vec3 chord = p0 + t * (p1 - p0);
      const Vec3 e = B[m] - chord;
      dev[0] = std::max(dev[0], std::fabs(e.x));
      dev[1] = std::max(dev[1], std::fabs(e.y));
      dev[2] = std::max(dev[2], std::fabs(e.z));
    }
    if (b <= first_knot || a >= last_knot) {
      const Vec3& dir = b <= first_knot ? start_direction : end_direction;
      const double horizontal = std::hypot(dir.x, dir.y);
      const double tan_pitch = horizontal > 0.0 ? std::fabs(dir.z) / horizontal : (dir.z == 0.0 ? 0.0 : inf);
      out.tan_pitch_hi = std::max(out.tan_pitch_hi, tan_pitch * (1.0 + 1e-9));
      continue;  // curvature 0
    }
    // C' on [a, b]: quadratic Bezier points H0, H1, H2; C'': linear S0, S1 (in t = (u - a) / d).
    const double six_over_d_sq = 6.0 * inverse_d * inverse_d;
    const Vec3 H[3] = {first[k], (3.0 * inverse_d) * (B[2] - B[1]), first[k + 1]};
    const Vec3 S[2] = {six_over_d_sq * (B[2] - 2.0 * B[1] + B[0]), six_over_d_sq * (B[3] - 2.0 * B[2] + B[1])};
    Box velocity;
    for (const Vec3& h : H) velocity.add(h);
    // Rounding of the B_k (<= slack each) reaches the hodograph's middle point through 3 / d and the
    // second derivative's through 24 / d^2; the tabulated C' carries its own rounding, a relative
    // 1e-12 of its magnitude (far above it).
    double h_mag = 0.0, s_mag = 0.0;
    for (int ax = 0; ax < 3; ++ax) h_mag = std::max(h_mag, velocity.magnitude(ax));
    for (const Vec3& v : S) s_mag = std::max({s_mag, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    const double h_err = 6.0 * slack * inverse_d + 1e-12 * h_mag;
    const double s_err = 4.0 * slack * six_over_d_sq + 1e-12 * s_mag;
    velocity.widen(h_err);
    // C' x C'' is a cubic with Bezier points P0 = H0 x S0, P1 = (2 H1 x S0 + H0 x S1) / 3,
    // P2 = (H2 x S0 + 2 H1 x S1) / 3, P3 = H2 x S1 (the product of Bernstein forms), so its norm is
    // at most the largest |P_k|; each carries the errors of H and S (per component at most
    // sqrt(3) (h_err |S| + |H| s_err + h_err s_err) per product, twice) and its own rounding.
    const Vec3 P[4] = {cross(H[0], S[0]), (1.0 / 3.0) * (2.0 * cross(H[1], S[0]) + cross(H[0], S[1])),
                       (1.0 / 3.0) * (cross(H[2], S[0]) + 2.0 * cross(H[1], S[1])), cross(H[2], S[1])};
    const double h_norm = std::sqrt(3.0) * (h_mag + h_err), s_norm = std::sqrt(3.0) * (s_mag + s_err);
    const double product_err = 2.0 * std::sqrt(3.0) * (h_err * s_norm + h_norm * s_err + h_err * s_err) +
                               1e-12 * h_norm * s_norm;
    double cross_sq = 0.0;
    for (const Vec3& v : P) cross_sq = std::max(cross_sq, dot(v, v));
    const double cross_hi = std::sqrt(cross_sq) + product_err;
    const double speed_lo = velocity.distance_from_origin(3);
    const double horizontal_lo = velocity.distance_from_origin(2);
    const double curvature = speed_lo > 0.0 ? cross_hi / (speed_lo * speed_lo * speed_lo) : inf;
    const double tan_pitch = horizontal_lo > 0.0 ? velocity.magnitude(2) / horizontal_lo : inf;
    out.curvature_hi = std::max(out.curvature_hi, curvature * (1.0 + 1e-9));
    out.tan_pitch_hi = std::max(out.tan_pitch_hi, tan_pitch * (1.0 + 1e-9));
  }
  out.z_lo_m -= slack;
  out.z_hi_m += slack;
  // The chord points themselves carry the slack too (both ends), hence 3 slack.
  out.deviation_xy_m = (std::sqrt(dev[0] * dev[0] + dev[1] * dev[1]) + 3.0 * slack) * (1.0 + 1e-12);
  out.deviation_z_m = (dev[2] + 3.0 * slack) * (1.0 + 1e-12);
  return out;
}

}  // namespace auvplan::evaluation_detail
