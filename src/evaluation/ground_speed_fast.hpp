// Plain-double evaluation of the ground speed g(m, c) = m c + sqrt(V^2 - m^2 (1 - c^2)) with an
// a-priori error bound (docs/evaluator.md, "Fast path"), used by ground_speed_bounds instead of
// the outward-rounded interval steps whenever its precondition holds. Not installed; the property
// test tests/property/ground_speed_fast_test.cpp checks it against MPFR.
#pragma once

#include <cmath>

namespace auvplan::evaluation_detail {

// Domain of the fast path: V in [2^-100, 2^100] and m in [0, 2^100], so that no square overflows
// and any underflow (at most 2^-1074 per operation) is negligible against u V^2 >= 2^-253.
inline constexpr double kFastSpeedMin_mps = 0x1p-100;
inline constexpr double kFastSpeedMax_mps = 0x1p100;

struct FastGroundSpeed {
  double lo = 0.0;  // <= g(m, c)
  double hi = 0.0;  // >= g(m, c)
  bool ok = false;  // the discriminant is proven > 0 and [lo, hi] encloses g; false: use intervals
};

// Requires round-to-nearest without FTZ/DAZ (the evaluator's FpEnvironmentGuard), |c| <= 1, m and V
// in the domain above and v_sq = fl(V * V). With u = 2^-53 and S = V^2 + m^2:
//   s2 = fl(1 - fl(c c)) is within 1.01u of 1 - c^2 (and 0 <= s2 <= 1);
//   p = fl(fl(m m) s2) is within 3.02u m^2 of m^2 (1 - c^2);
//   d = fl(v_sq - p) is within E = 4.03u S of the discriminant D = V^2 - m^2 (1 - c^2).
//   If d >= 2^-6 fl(v_sq + fl(m m)) (>= 2^-6 S (1 - 2u)), then D >= d - E > 0 (proven passable)
//   and |sqrt(D) - fl(sqrt(d))| <= E / sqrt(d) + u sqrt(d) <= (32.3 + 1.01)u sqrt(S)
//   <= 33.4u (V + m). Adding fl(m c) (error <= u m) and rounding the sum (<= 1.0001u (2m + V))
//   gives |fl(fl(m c) + r) - g| <= 36.5u (V + m).
//   The margin err = fl(2^-47 fl(V + m)) >= 64u (V + m)(1 - 2u), and rounding g +- err adds at
//   most 1.01u (V + m), so [fl(g - err), fl(g + err)] encloses g with 26u (V + m) to spare
//   (about 1e-15 relative: the enclosure is as tight as the interval evaluation's).
//   Otherwise (a discriminant within 2^-6 S of zero: a current nearly as strong as the vehicle
//   across the track) ok = false and the caller evaluates with intervals.
inline FastGroundSpeed fast_ground_speed(double m, double c, double auv_speed_mps, double v_sq) noexcept {
  FastGroundSpeed out;
  const double s2 = 1.0 - c * c;
  const double m2 = m * m;
  const double d = v_sq - m2 * s2;
  if (!(d >= 0x1p-6 * (v_sq + m2))) return out;
  const double g = m * c + std::sqrt(d);
  const double err = 0x1p-47 * (auv_speed_mps + m);
  out.lo = g - err;
  out.hi = g + err;
  out.ok = true;
  return out;
}

}  // namespace auvplan::evaluation_detail
