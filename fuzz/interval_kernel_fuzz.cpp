// Fuzzes the interval kernel (include/auvplan/geometry/interval.hpp, interval_math.hpp,
// distance_bounds.hpp) on doubles of every kind: subnormals, +-0, +-Inf, NaN, DBL_MIN/DBL_MAX
// neighbours, huge and ordinary values (docs/fuzzing.md, "interval_kernel").
//
// What is checked is the enclosure contract, not only "no crash": for points x in A and y in B
// picked by the input (end points or interior), the exact real result of each operation lies in
// the computed interval. Exact values come from the oracles of the property tests
// (tests/property/exact_oracle.hpp): GMP rationals for +, -, *, /, squares, min/max and squared
// distances; MPFR with directed rounding for sqrt, sin, cos, atan2, pi. Besides: no NaN bound from
// NaN-free operands, lo <= hi, sin/cos inside [-1, 1], comparisons' verdicts consistent with the
// points, intersection/hull consistent, round_down(r) < r < round_up(r), and the FpEnvironmentGuard
// overriding a hostile caller environment (FTZ/DAZ, any rounding mode, chosen by the last byte):
// every kernel computation runs inside HostileFpScope + FpEnvironmentGuard, the oracle checks run
// afterwards in the default environment.
#include <gmp.h>
#include <mpfr.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <cstring>
#include <iterator>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/interval_math.hpp"
#include "fuzz_input.hpp"
#include "property/distance_oracle.hpp"
#include "property/exact_oracle.hpp"

namespace {

using auvplan::Interval;
using auvplan::fuzzing::FuzzInput;
namespace oracle = auvplan::oracle;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A double from one byte of family and eight bytes of payload: raw bits (any NaN payload,
// subnormals, infinities), special values, a subnormal, a value near DBL_MIN, a value near
// DBL_MAX, a small integer, a value of the stated input domain (|x| <= 1e7 m), a scaled mantissa
// over the whole exponent range.
double take_double(FuzzInput& in) {
  const auto family = in.take<std::uint8_t>();
  const auto bits = in.take<std::uint64_t>();
  const double sign = (bits >> 63U) != 0 ? -1.0 : 1.0;
  const std::uint64_t mantissa = bits & ((1ULL << 52U) - 1U);
  switch (family % 10U) {
    case 0: {
      double raw = 0.0;
      static_assert(sizeof(raw) == sizeof(bits));
      std::memcpy(&raw, &bits, sizeof(raw));
      return raw;
    }
    case 1: {
      static const double kSpecial[] = {0.0, -0.0, kInf, -kInf, std::numeric_limits<double>::quiet_NaN(),
                                        DBL_MIN, -DBL_MIN, DBL_TRUE_MIN, -DBL_TRUE_MIN, DBL_MAX, -DBL_MAX, 1.0,
                                        -1.0, 3.141592653589793, 1.5707963267948966, 0.5, DBL_EPSILON};
      return kSpecial[bits % (sizeof(kSpecial) / sizeof(kSpecial[0]))];
    }
    case 2: return sign * std::ldexp(static_cast<double>(mantissa), -1074);  // subnormal (or zero)
    case 3: return sign * std::ldexp(1.0 + std::ldexp(static_cast<double>(mantissa), -52), -1022 - static_cast<int>((bits >> 52U) % 3U));
    case 4: return sign * std::ldexp(1.0 + std::ldexp(static_cast<double>(mantissa), -52), 1023 - static_cast<int>((bits >> 52U) % 4U));
    case 5: return sign * static_cast<double>(mantissa % 17U);
    case 6: return sign * 1e7 * std::ldexp(static_cast<double>(mantissa), -52);
    case 7: {
      // An ordinary value of moderate magnitude, with an exponent in [-60, 60).
      return sign * std::ldexp(1.0 + std::ldexp(static_cast<double>(mantissa), -52), static_cast<int>((bits >> 52U) % 120U) - 60);
    }
    default: {
      // Any exponent of the double range.
      return sign * std::ldexp(1.0 + std::ldexp(static_cast<double>(mantissa), -52), static_cast<int>((bits >> 52U) % 2098U) - 1074);
    }
  }
}

// An interval: a point, a one-ulp interval, two independent ends (in either order), or a signed
// zero end paired with another value.
Interval take_interval(FuzzInput& in) {
  const auto shape = in.take<std::uint8_t>();
  const double x = take_double(in);
  switch (shape % 5U) {
    case 0: return Interval(x);
    case 1: return Interval::spanning(x, std::nextafter(x, kInf));
    case 2: return (shape & 0x80U) != 0 ? Interval(-0.0, std::fabs(x)) : Interval(-std::fabs(x), 0.0);
    default: return Interval::spanning(x, take_double(in));
  }
}

bool has_nan(const Interval& x) { return std::isnan(x.lo()) || std::isnan(x.hi()); }
bool well_formed(const Interval& x) { return !has_nan(x) && x.lo() <= x.hi(); }

// A real point of x picked by one byte (end points, midpoint, interior fraction), or nullopt when x
// holds no real number ([+inf, +inf], [-inf, -inf]).
std::optional<double> point_in(FuzzInput& in, const Interval& x) {
  const auto pick = in.take<std::uint8_t>();
  const double lo = x.lo() == -kInf ? -DBL_MAX : x.lo();
  const double hi = x.hi() == kInf ? DBL_MAX : x.hi();
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return std::nullopt;
  double v = lo;
  switch (pick % 4U) {
    case 0: v = lo; break;
    case 1: v = hi; break;
    case 2: v = 0.5 * lo + 0.5 * hi; break;
    default: v = lo + (pick / 255.0) * (hi - lo); break;
  }
  if (!std::isfinite(v)) v = 0.5 * lo + 0.5 * hi;
  return std::clamp(v, lo, hi);
}

// Checks lo <= f(x...) <= hi for a non-rational f, from MPFR's directed roundings of f.
bool mpfr_encloses(const Interval& r, const oracle::BigFloat& down, const oracle::BigFloat& up) {
  return !has_nan(r) && oracle::bound_at_most(r.lo(), down) && oracle::bound_at_least(r.hi(), up);
}

using MpfrUnary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

bool encloses_unary(const Interval& r, MpfrUnary f, double x) {
  oracle::BigFloat arg, down, up;
  mpfr_set_d(arg.get(), x, MPFR_RNDN);  // exact: 256 bits hold every double
  f(down.get(), arg.get(), MPFR_RNDD);
  f(up.get(), arg.get(), MPFR_RNDU);
  return mpfr_encloses(r, down, up);
}

bool encloses_atan2(const Interval& r, double y, double x) {
  oracle::BigFloat ay, ax, down, up;
  mpfr_set_d(ay.get(), y, MPFR_RNDN);
  mpfr_set_d(ax.get(), x, MPFR_RNDN);
  mpfr_atan2(down.get(), ay.get(), ax.get(), MPFR_RNDD);
  mpfr_atan2(up.get(), ay.get(), ax.get(), MPFR_RNDU);
  return mpfr_encloses(r, down, up);
}

// Everything the kernel computes for one input, filled inside the hostile scope and the guard.
struct KernelResults {
  Interval sum, difference, product, quotient, square_a, abs_a, min_ab, max_ab, hull_ab, negated_a;
  Interval sin_a, cos_a, atan2_ab, width_a, pi, inverse_two_pi;
  std::optional<Interval> intersection_ab;
  std::optional<Interval> sqrt_a;
  auvplan::SqrtOfNonnegativePart sqrt_part_a;
  auvplan::Verdict less = auvplan::Verdict::Unknown, less_equal = auvplan::Verdict::Unknown;
  double round_down_x = 0.0, round_up_x = 0.0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auvplan;
  // The harness's own decoding and oracle checks run in the default environment even when the
  // whole process was started hostile (AUVPLAN_HOSTILE_FP=1, docs/testing.md): under DAZ the
  // comparisons of subnormal inputs would be read as comparisons of zeros.
  const FpEnvironmentGuard harness_environment;
  FuzzInput in(data, size);
  const Interval a = take_interval(in);
  const Interval b = take_interval(in);
  const double plain = take_double(in);
  const std::uint8_t hostile = fuzzing::last_byte(data, size);

  KernelResults k;
  {
    const fuzzing::HostileFpScope scope(hostile);
    const FpEnvironmentGuard guard;
    k.sum = a + b;
    k.difference = a - b;
    k.product = a * b;
    k.quotient = a / b;
    k.square_a = square(a);
    k.abs_a = abs(a);
    k.min_ab = min(a, b);
    k.max_ab = max(a, b);
    k.hull_ab = hull(a, b);
    k.negated_a = -a;
    k.sin_a = sin(a);
    k.cos_a = cos(a);
    k.atan2_ab = atan2(a, b);
    k.width_a = Interval(a.width());
    k.pi = interval_pi();
    k.inverse_two_pi = interval_inverse_two_pi();
    k.intersection_ab = intersection(a, b);
    if (auto r = checked_sqrt(a); r.has_value()) k.sqrt_a = *r;
    k.sqrt_part_a = sqrt_of_nonnegative_part(a);
    k.less = certainly_less(a, b);
    k.less_equal = certainly_less_equal(a, b);
    k.round_down_x = round_down(plain);
    k.round_up_x = round_up(plain);
  }

  const bool nan_input = has_nan(a) || has_nan(b);
  if (!nan_input) {
    const Interval results[] = {k.sum,      k.difference, k.product, k.quotient, k.square_a,
                                k.abs_a,    k.min_ab,     k.max_ab,  k.hull_ab,  k.negated_a,
                                k.sin_a,    k.cos_a,      k.atan2_ab, k.sqrt_part_a.value};
    static const char* const kNames[] = {"a + b", "a - b", "a * b", "a / b", "square(a)", "abs(a)", "min", "max",
                                         "hull", "-a", "sin(a)", "cos(a)", "atan2(a, b)", "sqrt_of_nonnegative_part(a)"};
    for (std::size_t i = 0; i < std::size(results); ++i) {
      if (!well_formed(results[i])) {
        std::fprintf(stderr, "%s = [%a, %a] for a = [%a, %a], b = [%a, %a]\n", kNames[i], results[i].lo(), results[i].hi(),
                     a.lo(), a.hi(), b.lo(), b.hi());
      }
      AUVPLAN_FUZZ_CHECK(well_formed(results[i]));
    }
    AUVPLAN_FUZZ_CHECK(k.sin_a.lo() >= -1.0 && k.sin_a.hi() <= 1.0);
    AUVPLAN_FUZZ_CHECK(k.cos_a.lo() >= -1.0 && k.cos_a.hi() <= 1.0);
    AUVPLAN_FUZZ_CHECK(k.square_a.lo() >= 0.0 && k.abs_a.lo() >= 0.0 && k.sqrt_part_a.value.lo() >= 0.0);
    AUVPLAN_FUZZ_CHECK(k.sqrt_a.has_value() == (a.lo() >= 0.0));
    if (k.sqrt_a) AUVPLAN_FUZZ_CHECK(well_formed(*k.sqrt_a) && k.sqrt_a->lo() >= 0.0);
    AUVPLAN_FUZZ_CHECK(k.hull_ab.contains(a) && k.hull_ab.contains(b));
  }
  // pi and 1/(2 pi) enclosures.
  {
    oracle::BigFloat down, up;
    mpfr_const_pi(down.get(), MPFR_RNDD);
    mpfr_const_pi(up.get(), MPFR_RNDU);
    AUVPLAN_FUZZ_CHECK(mpfr_encloses(k.pi, down, up));
    mpfr_mul_2ui(down.get(), down.get(), 1, MPFR_RNDD);
    mpfr_mul_2ui(up.get(), up.get(), 1, MPFR_RNDU);
    mpfr_ui_div(down.get(), 1, down.get(), MPFR_RNDU);  // 1/(2 pi-) >= 1/(2 pi): an upper bound
    mpfr_ui_div(up.get(), 1, up.get(), MPFR_RNDD);      // a lower bound
    AUVPLAN_FUZZ_CHECK(mpfr_encloses(k.inverse_two_pi, up, down));
  }
  // Outward steps are strict for finite values.
  if (std::isfinite(plain)) AUVPLAN_FUZZ_CHECK(k.round_down_x < plain && plain < k.round_up_x);
  if (nan_input) return 0;

  // Width: an upper bound on hi - lo.
  if (a.is_finite()) {
    oracle::Rational w(a.hi()), lo(a.lo());
    oracle::sub(w, w, lo);
    AUVPLAN_FUZZ_CHECK(oracle::compare(k.width_a.lo(), w) >= 0);
  }

  // Enclosure at points of the operands (exact oracles).
  const auto x = point_in(in, a);
  const auto y = point_in(in, b);
  if (x) {
    const oracle::Rational qx(*x);
    oracle::Rational r;
    oracle::mul(r, qx, qx);
    AUVPLAN_FUZZ_CHECK(oracle::encloses(k.square_a, r));
    oracle::Rational minus_x(-*x);
    AUVPLAN_FUZZ_CHECK(oracle::encloses(k.negated_a, minus_x));
    oracle::Rational abs_x(std::fabs(*x));
    AUVPLAN_FUZZ_CHECK(oracle::encloses(k.abs_a, abs_x));
    AUVPLAN_FUZZ_CHECK(encloses_unary(k.sin_a, mpfr_sin, *x));
    AUVPLAN_FUZZ_CHECK(encloses_unary(k.cos_a, mpfr_cos, *x));
    if (*x >= 0.0) {
      AUVPLAN_FUZZ_CHECK(oracle::encloses_sqrt(k.sqrt_part_a.value, qx));
      if (k.sqrt_a) AUVPLAN_FUZZ_CHECK(oracle::encloses_sqrt(*k.sqrt_a, qx));
      AUVPLAN_FUZZ_CHECK(k.sqrt_part_a.argument_nonnegative != Verdict::Refuted);
    } else {
      AUVPLAN_FUZZ_CHECK(k.sqrt_part_a.argument_nonnegative != Verdict::Proven);
    }
    // A point of a that is also in b lies in the intersection.
    if (b.contains(*x)) AUVPLAN_FUZZ_CHECK(k.intersection_ab.has_value() && k.intersection_ab->contains(*x));
  }
  if (x && y) {
    const oracle::Rational qx(*x), qy(*y);
    oracle::Rational r;
    oracle::add(r, qx, qy);
    AUVPLAN_FUZZ_CHECK(oracle::encloses(k.sum, r));
    oracle::sub(r, qx, qy);
    AUVPLAN_FUZZ_CHECK(oracle::encloses(k.difference, r));
    oracle::mul(r, qx, qy);
    AUVPLAN_FUZZ_CHECK(oracle::encloses(k.product, r));
    if (*y != 0.0) {
      oracle::div(r, qx, qy);
      AUVPLAN_FUZZ_CHECK(oracle::encloses(k.quotient, r));
    }
    const oracle::Rational qmin(std::min(*x, *y)), qmax(std::max(*x, *y));
    AUVPLAN_FUZZ_CHECK(oracle::encloses(k.min_ab, qmin) && oracle::encloses(k.max_ab, qmax));
    AUVPLAN_FUZZ_CHECK(encloses_atan2(k.atan2_ab, *x, *y));
    if (k.less == Verdict::Proven) AUVPLAN_FUZZ_CHECK(*x < *y);
    if (k.less == Verdict::Refuted) AUVPLAN_FUZZ_CHECK(*x >= *y);
    if (k.less_equal == Verdict::Proven) AUVPLAN_FUZZ_CHECK(*x <= *y);
    if (k.less_equal == Verdict::Refuted) AUVPLAN_FUZZ_CHECK(*x > *y);
  }

  // Distance bounds: a point, a segment and a radius; exact squared distance from GMP rationals.
  const Vec3 p{take_double(in), take_double(in), take_double(in)};
  Vec3 sa{take_double(in), take_double(in), take_double(in)};
  Vec3 sb{take_double(in), take_double(in), take_double(in)};
  if ((in.take<std::uint8_t>() & 1U) != 0) sb = sa;  // a degenerate segment
  const Segment3 seg{sa, sb};
  const double radius = std::fabs(take_double(in));
  if (!(is_finite(p) && is_finite(sa) && is_finite(sb))) return 0;
  Interval interval_path, public_call, ball_range;
  std::optional<Interval> fast_path;
  {
    const fuzzing::HostileFpScope scope(hostile);
    public_call = point_segment_distance(p, seg);  // takes its own guard
    const Ball ball{p, radius};
    ball_range = segment_ball_distance_range(seg, ball);
    const FpEnvironmentGuard guard;
    interval_path = point_segment_distance_interval_path(guard, p, seg);
    fast_path = point_segment_distance_fast_path(guard, p, seg);
  }
  oracle::ExactSegmentDistance exact;
  oracle::Rational rho2;
  exact.squared(p, sa, sb, rho2);
  AUVPLAN_FUZZ_CHECK(oracle::encloses_sqrt(public_call, rho2));
  AUVPLAN_FUZZ_CHECK(oracle::encloses_sqrt(interval_path, rho2));
  if (fast_path) AUVPLAN_FUZZ_CHECK(oracle::encloses_sqrt(*fast_path, rho2));
  if (std::isfinite(radius)) {
    // [max(0, rho - r), rho + r], decided on squares: lo <= rho - r  <=>  lo + r <= rho.
    AUVPLAN_FUZZ_CHECK(well_formed(ball_range) && ball_range.lo() >= 0.0);
    const oracle::Rational qr(radius);
    if (ball_range.lo() > 0.0) {
      oracle::Rational s(ball_range.lo()), s2;
      oracle::add(s, s, qr);
      oracle::mul(s2, s, s);
      AUVPLAN_FUZZ_CHECK(mpq_cmp(s2.get(), rho2.get()) <= 0);
    }
    if (ball_range.hi() != kInf) {
      // hi >= rho + r  <=>  hi - r >= 0 and (hi - r)^2 >= rho^2.
      oracle::Rational s(ball_range.hi()), s2;
      oracle::sub(s, s, qr);
      AUVPLAN_FUZZ_CHECK(s.sign() >= 0);
      oracle::mul(s2, s, s);
      AUVPLAN_FUZZ_CHECK(mpq_cmp(s2.get(), rho2.get()) >= 0);
    }
  }
  return 0;
}
