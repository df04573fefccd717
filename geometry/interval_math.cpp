// Enclosures of sin, cos and atan2 (docs/numerics-intervals.md, section 4).
//
// Method: the libm value at an end point, widened outwards by two outward steps of at least one ulp
// each (glibc's manual lists errors of at most 1 ulp measured for these functions on x86-64; it does
// not promise them, so the widening is verified against MPFR by tests/property), plus the extrema of
// the function inside the interval, located with rigorous interval arithmetic on pi and refined by
// the sign of the derivative at the ends. Results are intersected with the function's range.
#include "auvplan/geometry/interval_math.hpp"

#include <cmath>

namespace auvplan {

namespace {

// Two outward steps of at least one ulp each.
double libm_down(double v) noexcept { return round_down(round_down(v)); }
double libm_up(double v) noexcept { return round_up(round_up(v)); }

constexpr double kPiLo = 3.141592653589793116;  // largest double below pi
constexpr double kPiHi = 3.141592653589793560;  // smallest double above pi

// 1/(2 pi) lies strictly between these neighbours of its nearest double 0x1.45f306dc9c883p-3
// (checked against MPFR in tests/property/interval_elementary_property_test.cpp).
constexpr double kInvTwoPiLo = 0x1.45f306dc9c882p-3;
constexpr double kInvTwoPiHi = 0x1.45f306dc9c884p-3;

// Does the interval contain a point x0 + 2 pi n for some integer n? Answers true when unsure.
// turns = (x - x0) / (2 pi) is enclosed by multiplying with the positive interval [1/(2pi)] (two
// products, each end with the factor that makes it outward).
bool may_contain_phase(const Interval& x, const Interval& x0) noexcept {
  const Interval shifted = x - x0;
  const double lo = round_down(shifted.lo() * (shifted.lo() >= 0.0 ? kInvTwoPiLo : kInvTwoPiHi));
  const double hi = round_up(shifted.hi() * (shifted.hi() >= 0.0 ? kInvTwoPiHi : kInvTwoPiLo));
  if (!(std::isfinite(lo) && std::isfinite(hi))) return true;
  return std::floor(hi) >= std::ceil(lo);
}

Interval clamp_unit(double lo, double hi) noexcept {
  return {lo < -1.0 ? -1.0 : lo, hi > 1.0 ? 1.0 : hi};
}

}  // namespace

Interval interval_pi() noexcept { return {kPiLo, kPiHi}; }
Interval interval_inverse_two_pi() noexcept { return {kInvTwoPiLo, kInvTwoPiHi}; }

// The libm value widened to an enclosure of the true value.
Interval libm_enclosure(double v) noexcept { return {libm_down(v), libm_up(v)}; }

Interval sin(const Interval& x) noexcept {
  if (!x.is_finite() || x.hi() - x.lo() >= 6.0) return {-1.0, 1.0};
  const double a = std::sin(x.lo());
  const double b = std::sin(x.hi());
  double lo = std::min(libm_down(a), libm_down(b));
  double hi = std::max(libm_up(a), libm_up(b));
  const Interval half_pi(kPiLo / 2.0, kPiHi / 2.0);  // halving is exact
  bool may_max = may_contain_phase(x, half_pi);
  bool may_min = may_contain_phase(x, -half_pi);
  // Refinement where the phase test cannot resolve (large |x|, or an end near an extremum): on an
  // interval shorter than pi, a maximum c = pi/2 + 2 pi k inside forces cos(lo) >= 0 >= cos(hi), a
  // minimum forces cos(lo) <= 0 <= cos(hi) (docs/numerics-intervals.md, "sin and cos").
  if ((may_max || may_min) && x.hi() - x.lo() <= 3.0) {
    const Interval cos_lo = libm_enclosure(std::cos(x.lo()));
    const Interval cos_hi = libm_enclosure(std::cos(x.hi()));
    may_max = may_max && cos_lo.hi() >= 0.0 && cos_hi.lo() <= 0.0;
    may_min = may_min && cos_lo.lo() <= 0.0 && cos_hi.hi() >= 0.0;
  }
  if (may_max) hi = 1.0;
  if (may_min) lo = -1.0;
  return clamp_unit(lo, hi);
}

Interval cos(const Interval& x) noexcept {
  if (!x.is_finite() || x.hi() - x.lo() >= 6.0) return {-1.0, 1.0};
  const double a = std::cos(x.lo());
  const double b = std::cos(x.hi());
  double lo = std::min(libm_down(a), libm_down(b));
  double hi = std::max(libm_up(a), libm_up(b));
  bool may_max = may_contain_phase(x, Interval(0.0));
  bool may_min = may_contain_phase(x, interval_pi());
  // As for sin, with cos' = -sin: a maximum 2 pi k inside forces sin(lo) <= 0 <= sin(hi), a minimum
  // pi + 2 pi k forces sin(lo) >= 0 >= sin(hi).
  if ((may_max || may_min) && x.hi() - x.lo() <= 3.0) {
    const Interval sin_lo = libm_enclosure(std::sin(x.lo()));
    const Interval sin_hi = libm_enclosure(std::sin(x.hi()));
    may_max = may_max && sin_lo.lo() <= 0.0 && sin_hi.hi() >= 0.0;
    may_min = may_min && sin_lo.hi() >= 0.0 && sin_hi.lo() <= 0.0;
  }
  if (may_max) hi = 1.0;
  if (may_min) lo = -1.0;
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
