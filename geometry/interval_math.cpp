// Enclosures of sin, cos and atan2 (docs/numerics.md, "Elementary functions").
//
// Method: the libm value at an end point, widened outwards by at least two ulps (glibc documents
// sin, cos and atan2 as accurate to within one ulp on x86-64; the widening bound is what the MPFR
// property tests in tests/property verify), plus the extrema of the function inside the interval,
// located with rigorous interval arithmetic on pi. Results are intersected with the function's
// range.
#include "auvplan/geometry/interval_math.hpp"

#include <cmath>

namespace auvplan {

namespace {

// Two outward steps of at least one ulp each.
double libm_down(double v) noexcept { return round_down(round_down(v)); }
double libm_up(double v) noexcept { return round_up(round_up(v)); }

constexpr double kPiLo = 3.141592653589793116;  // largest double below pi
constexpr double kPiHi = 3.141592653589793560;  // smallest double above pi

// Does the interval contain a point x0 + 2 pi n for some integer n? Answers true when unsure.
bool may_contain_phase(const Interval& x, const Interval& x0) noexcept {
  const Interval two_pi = Interval(2.0) * interval_pi();
  const Interval turns = (x - x0) / two_pi;
  if (!turns.is_finite()) return true;
  return std::floor(turns.hi()) >= std::ceil(turns.lo());
}

Interval clamp_unit(double lo, double hi) noexcept {
  return {lo < -1.0 ? -1.0 : lo, hi > 1.0 ? 1.0 : hi};
}

}  // namespace

Interval interval_pi() noexcept { return {kPiLo, kPiHi}; }

Interval sin(const Interval& x) noexcept {
  if (!x.is_finite() || x.hi() - x.lo() >= 6.0) return {-1.0, 1.0};
  const double a = std::sin(x.lo());
  const double b = std::sin(x.hi());
  double lo = std::min(libm_down(a), libm_down(b));
  double hi = std::max(libm_up(a), libm_up(b));
  const Interval half_pi = interval_pi() / Interval(2.0);
  if (may_contain_phase(x, half_pi)) hi = 1.0;
  if (may_contain_phase(x, -half_pi)) lo = -1.0;
  return clamp_unit(lo, hi);
}

Interval cos(const Interval& x) noexcept {
  if (!x.is_finite() || x.hi() - x.lo() >= 6.0) return {-1.0, 1.0};
  const double a = std::cos(x.lo());
  const double b = std::cos(x.hi());
  double lo = std::min(libm_down(a), libm_down(b));
  double hi = std::max(libm_up(a), libm_up(b));
  if (may_contain_phase(x, Interval(0.0))) hi = 1.0;
  if (may_contain_phase(x, interval_pi())) lo = -1.0;
  return clamp_unit(lo, hi);
}

Interval atan2(const Interval& y, const Interval& x) noexcept {
  const Interval whole(-kPiHi, kPiHi);
  if (!y.is_finite() || !x.is_finite()) return whole;
  // Box containing the origin, or touching the branch cut on the negative x axis.
  if (y.contains_zero() && x.lo() <= 0.0) return whole;
  const double corners[4] = {std::atan2(y.lo(), x.lo()), std::atan2(y.lo(), x.hi()), std::atan2(y.hi(), x.lo()),
                             std::atan2(y.hi(), x.hi())};
  double lo = corners[0];
  double hi = corners[0];
  for (double c : corners) {
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  lo = libm_down(lo);
  hi = libm_up(hi);
  return {lo < -kPiHi ? -kPiHi : lo, hi > kPiHi ? kPiHi : hi};
}

}  // namespace auvplan
