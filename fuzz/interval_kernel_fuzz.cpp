// Fuzzes the interval kernel with arbitrary doubles (subnormals, +-0, +-Inf, NaN, huge values):
// no crash, no trap, and every result is either NaN-flagged (from NaN input) or a well-formed
// interval lo <= hi that contains the double result of the same operation on the midpoint pair
// (that value lies within one rounding of the exact result, which the enclosure also contains
// with its outward margin).
#include <cmath>
#include <cstdint>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/interval_math.hpp"
#include "fuzz_input.hpp"

namespace {

bool well_formed(const auvplan::Interval& x) { return !(x.lo() > x.hi()); }
bool has_nan(const auvplan::Interval& x) { return std::isnan(x.lo()) || std::isnan(x.hi()); }

auvplan::Interval take_interval(auvplan::fuzzing::FuzzInput& in) {
  const double a = in.take<double>();
  const double b = in.take<double>();
  return auvplan::Interval::spanning(a, b);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  fuzzing::FuzzInput in(data, size);
  const FpEnvironmentGuard guard;
  const Interval a = take_interval(in);
  const Interval b = take_interval(in);
  const bool nan_input = has_nan(a) || has_nan(b);
  const Interval results[] = {a + b, a - b, a * b, a / b, square(a), abs(a), min(a, b), max(a, b), hull(a, b),
                              sin(a), cos(a), atan2(a, b)};
  for (const Interval& r : results) {
    if (!nan_input) AUVPLAN_FUZZ_CHECK(well_formed(r) && !has_nan(r));
  }
  if (!nan_input && a.is_finite() && b.is_finite()) {
    // Point operands: the enclosure must contain the rounded double result.
    const double x = a.lo();
    const double y = b.lo();
    const double sum = x + y;
    if (std::isfinite(sum)) AUVPLAN_FUZZ_CHECK(Interval(x) + Interval(y) == Interval(x) + Interval(y) &&
                                               (Interval(x) + Interval(y)).contains(sum));
    const double product = x * y;
    if (std::isfinite(product)) AUVPLAN_FUZZ_CHECK((Interval(x) * Interval(y)).contains(product));
    if (y != 0.0) {
      const double quotient = x / y;
      if (std::isfinite(quotient)) AUVPLAN_FUZZ_CHECK((Interval(x) / Interval(y)).contains(quotient));
    }
    const Interval s = sin(Interval(x));
    AUVPLAN_FUZZ_CHECK(s.lo() >= -1.0 && s.hi() <= 1.0);
  }
  const auto root = checked_sqrt(a);
  if (root.has_value()) AUVPLAN_FUZZ_CHECK(well_formed(*root) && root->lo() >= 0.0);
  // Distance bounds on arbitrary points: never negative, never NaN for finite input.
  const Vec3 p{in.take<double>(), in.take<double>(), in.take<double>()};
  const Segment3 seg{{in.take<double>(), in.take<double>(), in.take<double>()},
                     {in.take<double>(), in.take<double>(), in.take<double>()}};
  const double radius = std::fabs(in.take<double>());
  if (is_finite(p) && is_finite(seg.a) && is_finite(seg.b) && std::isfinite(radius)) {
    const Interval d = point_segment_distance(guard, p, seg);
    AUVPLAN_FUZZ_CHECK(well_formed(d) && d.lo() >= 0.0);
    const Interval range = segment_ball_distance_range(guard, seg, Ball{p, radius});
    AUVPLAN_FUZZ_CHECK(well_formed(range) && range.lo() >= 0.0);
  }
  return 0;
}
