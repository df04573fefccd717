// atan2 for the smoothness criterion P1, P2 (docs/design/algorithms.md#sec-7) only: plain doubles, no directed
// rounding, not an enclosure. S ranks the archive members for the final choice (docs/design/algorithms.md
// 2.10); it is not a proven objective, so it needs an accurate and deterministic angle, not an
// enclosed one. libm's atan2 cost ≈ 17 ns a call, ≈ 200 calls per report evaluation (a tenth of a
// Map 1 report evaluation, docs/evaluator.md §10); this one is a polynomial with no table and no
// libm call, and gives the same result on every platform.
//
// Method: reduce to t = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; above tan(pi/8) use
// atan(t) = pi/4 + atan((t - 1) / (t + 1)), so the argument u has |u| <= tan(pi/8); then
// atan(u) = u + u z P(z), z = u², with P the degree-10 interpolant of (atan(√z) − √z) / z^1.5 at
// the 11 Chebyshev nodes of [0, tan²(pi/8)] (computed with mpmath at 60 digits by
// tools/fit_smoothness_atan2.py, which also prints the error below). Relative error of atan(u) in doubles
// ≤ 1.2e-16 on that range; after the octant and quadrant steps the absolute error is ≤ 2e-15 rad
// (property test against MPFR: tests/property/smoothness_atan2_test.cpp). Zero, infinite and NaN
// arguments go to std::atan2, so the signed-zero and infinity conventions are libm's.
#pragma once

#include <cmath>

namespace auvplan::evaluation_detail {

inline double smoothness_atan2(double y, double x) noexcept {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kTanPiOver8 = 0.41421356237309503;
  const double ax = std::fabs(x);
  const double ay = std::fabs(y);
  const bool steep = ay > ax;
  const double big = steep ? ay : ax;
  const double small = steep ? ax : ay;
  if (!(big > 0.0) || !(big < INFINITY) || std::isnan(small)) return std::atan2(y, x);
  // u = t or (t - 1) / (t + 1) = (small - big) / (small + big): one division either way.
  const bool upper_octant_half = small > kTanPiOver8 * big;
  const double u = upper_octant_half ? (small - big) / (small + big) : small / big;
  const double z = u * u;
  // Estrin's scheme (independent pairs, then z², z⁴, z⁸): a shorter dependency chain than Horner.
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double z8 = z4 * z4;
  const double q0 = -0.3333333333333333 + 0.1999999999999552 * z;
  const double q1 = -0.14285714284666542 + 0.11111111015256361 * z;
  const double q2 = -0.09090904578123903 + 0.07692183190826087 * z;
  const double q3 = -0.06664511447381948 + 0.0585814891280221 * z;
  const double q4 = -0.0508544973794026 + 0.03923165829558719 * z;
  const double q5 = -0.01917688711906226;
  const double p = (q0 + q1 * z2) + (q2 + q3 * z2) * z4 + (q4 + q5 * z2) * z8;
  double r = u + u * z * p;
  if (upper_octant_half) r += kPi / 4.0;
  if (steep) r = kPi / 2.0 - r;
  if (std::signbit(x)) r = kPi - r;
  return std::signbit(y) ? -r : r;
}

}  // namespace auvplan::evaluation_detail
