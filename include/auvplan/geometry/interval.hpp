// Interval: a closed interval of reals [lo, hi] with outward-rounded arithmetic.
//
// Rigour (docs/numerics-intervals.md, sections 2 and 3): +, -, *, / and sqrt of IEEE-754 binary64
// are correctly rounded, so the exact result of one operation lies strictly between the neighbours
// of the computed one in any rounding mode. round_down / round_up move a computed bound outwards by
// at least one ulp (|r| * 2^-52 >= ulp(r) for normal r; DBL_MIN covers the subnormal and flushed
// range), hence every operation below returns an interval that contains the exact result for every
// pair of points of its operands.
//
// REQUIREMENT: these inline operators need the kernel environment (round-to-nearest, no FTZ/DAZ).
// Under DAZ a subnormal operand is read as zero; in FE_DOWNWARD / FE_TOWARDZERO an overflowing upper
// bound becomes DBL_MAX. They do not check the environment (that would cost more than the operation):
// kernel entry points establish it with FpEnvironmentGuard, and code that calls these operators
// directly must hold a guard (tests/unit/fp_hostile_environment_test.cpp).
//
// No silent clamps: sqrt of an interval reaching below zero is an error (checked_sqrt), division by
// an interval containing zero yields the whole line, and NaN bounds are never produced from
// finite, ordered operands except for 0 * infinity, which is mapped to the whole line; likewise
// inf - inf in a sum or difference (an operand [+inf, +inf] or [-inf, -inf]) gives an infinite bound.
#pragma once

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <optional>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/verdict.hpp"

namespace auvplan {

namespace interval_detail {
inline constexpr double infinity = std::numeric_limits<double>::infinity();
}  // namespace interval_detail

// A value at most r that is at least one ulp below r (exact result of the rounding step <= r).
inline double round_down(double r) noexcept {
  const double lowered = r - (std::fabs(r) * 0x1p-52 + DBL_MIN);
  return r == interval_detail::infinity ? DBL_MAX : lowered;
}
// A value at least r that is at least one ulp above r.
inline double round_up(double r) noexcept {
  const double raised = r + (std::fabs(r) * 0x1p-52 + DBL_MIN);
  return r == -interval_detail::infinity ? -DBL_MAX : raised;
}

class Interval {
 public:
  // The degenerate interval [0, 0].
  constexpr Interval() noexcept = default;
  // The point interval [x, x] (x is a double, so it is exact).
  constexpr Interval(double x) noexcept : lo_(x), hi_(x) {}  // NOLINT: implicit on purpose
  // Precondition lo <= hi, neither NaN; use Interval::make for unchecked input.
  constexpr Interval(double lo, double hi) noexcept : lo_(lo), hi_(hi) {}

  // Checked construction for data from outside: NaN or lo > hi is an invalid_argument error.
  static Expected<Interval> make(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) {
      return fail(ErrorCode::non_finite_input, "interval bound is NaN", "Interval::make");
    }
    if (lo > hi) {
      return fail(ErrorCode::invalid_argument, "lower bound exceeds upper bound", "Interval::make");
    }
    return Interval(lo, hi);
  }
  static constexpr Interval entire() noexcept {
    return {-interval_detail::infinity, interval_detail::infinity};
  }
  // The smallest interval containing a and b (in any order).
  static constexpr Interval spanning(double a, double b) noexcept {
    return a <= b ? Interval(a, b) : Interval(b, a);
  }

  [[nodiscard]] constexpr double lo() const noexcept { return lo_; }
  [[nodiscard]] constexpr double hi() const noexcept { return hi_; }
  // Width hi - lo, rounded up (an upper bound on the true width).
  [[nodiscard]] double width() const noexcept { return round_up(hi_ - lo_); }
  // Midpoint, rounded to nearest: a convenience value, not an enclosure.
  [[nodiscard]] double midpoint() const noexcept {
    if (std::isinf(lo_) || std::isinf(hi_)) return lo_ == -hi_ ? 0.0 : (std::isinf(lo_) ? -DBL_MAX : DBL_MAX);
    return 0.5 * lo_ + 0.5 * hi_;
  }
  // Largest |x| over the interval.
  [[nodiscard]] double magnitude() const noexcept { return std::max(std::fabs(lo_), std::fabs(hi_)); }
  // Smallest |x| over the interval.
  [[nodiscard]] double mignitude() const noexcept {
    if (lo_ <= 0.0 && hi_ >= 0.0) return 0.0;
    return std::min(std::fabs(lo_), std::fabs(hi_));
  }
  [[nodiscard]] constexpr bool contains(double x) const noexcept { return lo_ <= x && x <= hi_; }
  [[nodiscard]] constexpr bool contains(const Interval& other) const noexcept {
    return lo_ <= other.lo_ && other.hi_ <= hi_;
  }
  [[nodiscard]] constexpr bool contains_zero() const noexcept { return lo_ <= 0.0 && 0.0 <= hi_; }
  [[nodiscard]] constexpr bool is_point() const noexcept { return lo_ == hi_; }
  [[nodiscard]] bool is_finite() const noexcept { return std::isfinite(lo_) && std::isfinite(hi_); }

  // For quantities proven non-negative by construction (sums of squares, lengths): removes the
  // part below zero that outward rounding alone introduced. Not a clamp of an unproven sign.
  [[nodiscard]] constexpr Interval nonnegative_by_construction() const noexcept {
    return {lo_ < 0.0 ? 0.0 : lo_, hi_ < 0.0 ? 0.0 : hi_};
  }

  friend constexpr bool operator==(const Interval&, const Interval&) noexcept = default;

 private:
  double lo_ = 0.0;
  double hi_ = 0.0;
};

// ---- arithmetic ----------------------------------------------------------------------------

namespace interval_detail {
// Bounds of a sum or difference where one is NaN. From NaN-free operands that is inf - inf: an
// operand is [+inf, +inf] or [-inf, -inf], which holds no real number, so any interval encloses the
// result; the NaN bound becomes the infinite one (found by fuzz/interval_kernel, docs/fuzzing.md
// I1: [x, inf] - [inf, inf] had an upper bound NaN). NaN operands keep their NaN bounds.
inline Interval widen_nan_bounds(const Interval& a, const Interval& b, double lo, double hi) noexcept {
  if (std::isnan(a.lo()) || std::isnan(a.hi()) || std::isnan(b.lo()) || std::isnan(b.hi())) {
    return {round_down(lo), round_up(hi)};
  }
  return {std::isnan(lo) ? -infinity : round_down(lo), std::isnan(hi) ? infinity : round_up(hi)};
}
}  // namespace interval_detail

inline Interval operator+(const Interval& a, const Interval& b) noexcept {
  const double lo = a.lo() + b.lo();
  const double hi = a.hi() + b.hi();
  if (std::isnan(lo) || std::isnan(hi)) [[unlikely]] return interval_detail::widen_nan_bounds(a, b, lo, hi);
  return {round_down(lo), round_up(hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) noexcept {
  const double lo = a.lo() - b.hi();
  const double hi = a.hi() - b.lo();
  if (std::isnan(lo) || std::isnan(hi)) [[unlikely]] return interval_detail::widen_nan_bounds(a, b, lo, hi);
  return {round_down(lo), round_up(hi)};
}
inline constexpr Interval operator-(const Interval& a) noexcept { return {-a.hi(), -a.lo()}; }

// 0 * infinity (NaN in IEEE arithmetic) can be the limit of any product: it gives the whole line.
inline Interval operator*(const Interval& a, const Interval& b) noexcept {
  const double p1 = a.lo() * b.lo();
  const double p2 = a.lo() * b.hi();
  const double p3 = a.hi() * b.lo();
  const double p4 = a.hi() * b.hi();
  if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) {
    if (std::isnan(a.lo()) || std::isnan(a.hi()) || std::isnan(b.lo()) || std::isnan(b.hi())) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return {nan, nan};
    }
    return Interval::entire();
  }
  return {round_down(std::min(std::min(p1, p2), std::min(p3, p4))),
          round_up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}

// Division; a divisor containing zero gives the whole line (the quotient set is unbounded).
inline Interval operator/(const Interval& a, const Interval& b) noexcept {
  if (b.contains_zero()) return Interval::entire();
  const double q1 = a.lo() / b.lo();
  const double q2 = a.lo() / b.hi();
  const double q3 = a.hi() / b.lo();
  const double q4 = a.hi() / b.hi();
  if (std::isnan(q1) || std::isnan(q2) || std::isnan(q3) || std::isnan(q4)) return Interval::entire();
  return {round_down(std::min(std::min(q1, q2), std::min(q3, q4))),
          round_up(std::max(std::max(q1, q2), std::max(q3, q4)))};
}

inline Interval& operator+=(Interval& a, const Interval& b) noexcept { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) noexcept { return a = a - b; }
inline Interval& operator*=(Interval& a, const Interval& b) noexcept { return a = a * b; }
inline Interval& operator/=(Interval& a, const Interval& b) noexcept { return a = a / b; }

// x^2 over the interval: tighter than x * x (which ignores that both factors are the same x).
inline Interval square(const Interval& x) noexcept {
  const double a = x.lo() * x.lo();
  const double b = x.hi() * x.hi();
  if (x.contains_zero()) return {0.0, round_up(std::max(a, b))};
  const double lo = round_down(std::min(a, b));
  return {lo < 0.0 ? 0.0 : lo, round_up(std::max(a, b))};
}

// sqrt over an interval that is proven non-negative. An interval reaching below zero is a
// math_domain error naming how far below zero it reaches (never clamped silently).
inline Expected<Interval> checked_sqrt(const Interval& x) {
  if (std::isnan(x.lo()) || std::isnan(x.hi())) {
    return fail(ErrorCode::non_finite_input, "square root of an interval with a NaN bound", "checked_sqrt");
  }
  if (x.lo() < 0.0) {
    return fail(ErrorCode::math_domain, "square root of an interval reaching below zero (lower bound " +
                                            std::to_string(x.lo()) + ")",
                "checked_sqrt");
  }
  const double lo = round_down(std::sqrt(x.lo()));
  return Interval(lo < 0.0 ? 0.0 : lo, round_up(std::sqrt(x.hi())));
}

// sqrt of the non-negative part of x, for callers that have proven x >= 0 mathematically and only
// need the rounding noise below zero removed (for example a sum of squares). Returns the verdict
// "x was entirely non-negative" beside the value so the caller can still report a violation.
struct SqrtOfNonnegativePart {
  Interval value;                 // encloses sqrt(y) for every y in x with y >= 0
  Verdict argument_nonnegative;   // Proven: x.lo >= 0; Refuted: x.hi < 0 (value is [0,0]); else Unknown
};
inline SqrtOfNonnegativePart sqrt_of_nonnegative_part(const Interval& x) noexcept {
  if (x.hi() < 0.0) return {Interval(0.0), Verdict::Refuted};
  const Interval clipped = x.nonnegative_by_construction();
  const double lo = round_down(std::sqrt(clipped.lo()));
  return {Interval(lo < 0.0 ? 0.0 : lo, round_up(std::sqrt(clipped.hi()))),
          x.lo() >= 0.0 ? Verdict::Proven : Verdict::Unknown};
}

inline Interval abs(const Interval& x) noexcept {
  if (x.lo() >= 0.0) return x;
  if (x.hi() <= 0.0) return -x;
  return {0.0, std::max(-x.lo(), x.hi())};
}
inline constexpr Interval min(const Interval& a, const Interval& b) noexcept {
  return {a.lo() < b.lo() ? a.lo() : b.lo(), a.hi() < b.hi() ? a.hi() : b.hi()};
}
inline constexpr Interval max(const Interval& a, const Interval& b) noexcept {
  return {a.lo() > b.lo() ? a.lo() : b.lo(), a.hi() > b.hi() ? a.hi() : b.hi()};
}
// Smallest interval containing both.
inline constexpr Interval hull(const Interval& a, const Interval& b) noexcept {
  return {a.lo() < b.lo() ? a.lo() : b.lo(), a.hi() > b.hi() ? a.hi() : b.hi()};
}
inline constexpr Interval hull(const Interval& a, double x) noexcept { return hull(a, Interval(x)); }
// Common part, or nullopt if the intervals are disjoint.
inline constexpr std::optional<Interval> intersection(const Interval& a, const Interval& b) noexcept {
  const double lo = a.lo() > b.lo() ? a.lo() : b.lo();
  const double hi = a.hi() < b.hi() ? a.hi() : b.hi();
  if (lo > hi) return std::nullopt;
  return Interval(lo, hi);
}

// ---- comparisons as verdicts ------------------------------------------------------------------

// certainly_less(a, b): Proven if a.hi < b.lo, Refuted if a.lo >= b.hi (no pair satisfies x < y),
// Unknown otherwise.
inline constexpr Verdict certainly_less(const Interval& a, const Interval& b) noexcept {
  if (a.hi() < b.lo()) return Verdict::Proven;
  if (a.lo() >= b.hi()) return Verdict::Refuted;
  return Verdict::Unknown;
}
inline constexpr Verdict certainly_less_equal(const Interval& a, const Interval& b) noexcept {
  if (a.hi() <= b.lo()) return Verdict::Proven;
  if (a.lo() > b.hi()) return Verdict::Refuted;
  return Verdict::Unknown;
}
inline constexpr Verdict certainly_greater_equal(const Interval& a, const Interval& b) noexcept {
  return certainly_less_equal(b, a);
}
inline constexpr Verdict certainly_greater(const Interval& a, const Interval& b) noexcept {
  return certainly_less(b, a);
}

}  // namespace auvplan
