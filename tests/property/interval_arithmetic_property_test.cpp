// Enclosure property of Interval's arithmetic against exact oracles: for random points a in A and
// b in B (end points included), the exact a op b lies in A op B. For +, -, *, / the exact range over
// a box is attained at its corners, so checking the four corners of every case proves the
// enclosure of the whole range for that case; random interior points are checked as well.
// Exact rationals (GMP) for +, -, *, square, abs; MPFR with directed rounding for / and sqrt.
#include <gtest/gtest.h>

#include <cfenv>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "property/exact_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using oracle::BigFloat;
using oracle::Rational;

constexpr std::uint64_t kCases = 1'000'000;

struct Tally {
  std::uint64_t cases = 0;
  std::uint64_t checks = 0;
  std::uint64_t violations = 0;
  void fail(const char* what, const Interval& a, const Interval& b, double x, double y, const Interval& r) {
    if (violations++ < 5) {
      std::printf("VIOLATION %s: A=[%a,%a] B=[%a,%a] a=%a b=%a result=[%a,%a]\n", what, a.lo(), a.hi(), b.lo(),
                  b.hi(), x, y, r.lo(), r.hi());
    }
  }
};

// Four corners plus two random pairs.
template <class Check>
void for_sample_pairs(RandomStream& rs, const Interval& a, const Interval& b, Check&& check) {
  const double as[] = {a.lo(), a.hi(), oracle::point_in(rs, a)};
  const double bs[] = {b.lo(), b.hi(), oracle::point_in(rs, b)};
  for (double x : as) {
    for (double y : bs) check(x, y);
  }
}

enum class Exact { Add, Sub, Mul };

void run_exact_binary(const char* name, Exact kind) {
  const FpEnvironmentGuard guard;  // inline operators need the kernel environment (see interval.hpp)
  RandomStream rs(testing::test_seed(name));
  Tally t;
  oracle::WidthStats widths(name);
  Rational qa, qb, qr;
  const std::uint64_t n = testing::scaled_cases(kCases);
  for (std::uint64_t i = 0; i < n; ++i) {
    const Interval a = oracle::hostile_interval(rs);
    const Interval b = oracle::hostile_interval(rs);
    const Interval r = kind == Exact::Add ? a + b : (kind == Exact::Sub ? a - b : a * b);
    ++t.cases;
    for_sample_pairs(rs, a, b, [&](double x, double y) {
      if (std::isinf(x) || std::isinf(y)) return;
      qa.set(x);
      qb.set(y);
      if (kind == Exact::Add) oracle::add(qr, qa, qb);
      if (kind == Exact::Sub) oracle::sub(qr, qa, qb);
      if (kind == Exact::Mul) oracle::mul(qr, qa, qb);
      ++t.checks;
      if (!oracle::encloses(r, qr)) t.fail(name, a, b, x, y, r);
    });
    if (a.is_point() && b.is_point()) widths.add(r.hi() - r.lo(), std::fabs(qr.to_double()));
  }
  widths.print();
  std::printf("[ cases    ] %s: %llu cases, %llu point checks, %llu violations\n", name,
              static_cast<unsigned long long>(t.cases), static_cast<unsigned long long>(t.checks),
              static_cast<unsigned long long>(t.violations));
  EXPECT_EQ(t.violations, 0u);
  EXPECT_GE(t.cases, n);
}

TEST(IntervalArithmeticProperty, SumEnclosesEveryExactSum) { run_exact_binary("interval_add", Exact::Add); }
TEST(IntervalArithmeticProperty, DifferenceEnclosesEveryExactDifference) {
  run_exact_binary("interval_sub", Exact::Sub);
}
TEST(IntervalArithmeticProperty, ProductEnclosesEveryExactProduct) { run_exact_binary("interval_mul", Exact::Mul); }

TEST(IntervalArithmeticProperty, QuotientEnclosesEveryQuotientCertifiedByMpfr) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("interval_div"));
  Tally t;
  oracle::WidthStats widths("interval_div");
  BigFloat fa, fb, down, up;
  const std::uint64_t n = testing::scaled_cases(kCases);
  std::uint64_t divisor_with_zero = 0;
  // n cases with a divisor free of zero, besides the (many) whose divisor contains zero.
  for (std::uint64_t nonzero_cases = 0; nonzero_cases < n;) {
    const Interval a = oracle::hostile_interval(rs);
    const Interval b = oracle::hostile_interval(rs);
    const Interval r = a / b;
    ++t.cases;
    if (!b.contains_zero()) ++nonzero_cases;
    if (b.contains_zero()) {
      ++divisor_with_zero;
      // The quotient set is unbounded (or empty): the whole line is the only enclosure we promise.
      ++t.checks;
      if (!(r.lo() == -oracle::kInf && r.hi() == oracle::kInf)) t.fail("div-by-zero-range", a, b, 0, 0, r);
      continue;
    }
    double last_width_exact = 0.0;
    for_sample_pairs(rs, a, b, [&](double x, double y) {
      if (std::isinf(x) || std::isinf(y) || y == 0.0) return;
      mpfr_set_d(fa.get(), x, MPFR_RNDN);  // exact: 53 <= 256 bits
      mpfr_set_d(fb.get(), y, MPFR_RNDN);
      mpfr_div(down.get(), fa.get(), fb.get(), MPFR_RNDD);
      mpfr_div(up.get(), fa.get(), fb.get(), MPFR_RNDU);
      ++t.checks;
      if (!oracle::bound_at_most(r.lo(), down) || !oracle::bound_at_least(r.hi(), up)) {
        t.fail("div", a, b, x, y, r);
      }
      last_width_exact = std::fabs(mpfr_get_d(down.get(), MPFR_RNDN));
    });
    if (a.is_point() && b.is_point()) widths.add(r.hi() - r.lo(), last_width_exact);
  }
  widths.print();
  std::printf("[ cases    ] interval_div: %llu cases (%llu divisors containing 0), %llu checks, %llu violations\n",
              static_cast<unsigned long long>(t.cases), static_cast<unsigned long long>(divisor_with_zero),
              static_cast<unsigned long long>(t.checks), static_cast<unsigned long long>(t.violations));
  EXPECT_EQ(t.violations, 0u);
}

// Samples of x for unary functions: end points, a random point, and 0 when X contains it (the
// minimum of x^2 and |x|), which together attain the exact range.
template <class Check>
void for_sample_points(RandomStream& rs, const Interval& x, Check&& check) {
  check(x.lo());
  check(x.hi());
  check(oracle::point_in(rs, x));
  if (x.contains_zero()) check(0.0);
}

TEST(IntervalArithmeticProperty, SquareEnclosesEveryExactSquareAndStartsAtZeroAcrossZero) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("interval_square"));
  Tally t;
  oracle::WidthStats widths("interval_square");
  Rational q, r2;
  const std::uint64_t n = testing::scaled_cases(kCases);
  for (std::uint64_t i = 0; i < n; ++i) {
    const Interval x = oracle::hostile_interval(rs);
    const Interval r = square(x);
    ++t.cases;
    ++t.checks;
    if (r.lo() < 0.0) t.fail("square-negative", x, x, 0, 0, r);
    for_sample_points(rs, x, [&](double v) {
      if (std::isinf(v)) return;
      q.set(v);
      oracle::mul(r2, q, q);
      ++t.checks;
      if (!oracle::encloses(r, r2)) t.fail("square", x, x, v, v, r);
    });
    if (x.is_point()) widths.add(r.hi() - r.lo(), x.lo() * x.lo());
  }
  widths.print();
  EXPECT_EQ(t.violations, 0u);
}

TEST(IntervalArithmeticProperty, AbsIsTheExactRange) {
  RandomStream rs(testing::test_seed("interval_abs"));
  Tally t;
  const std::uint64_t n = testing::scaled_cases(kCases);
  for (std::uint64_t i = 0; i < n; ++i) {
    const Interval x = oracle::hostile_interval(rs);
    const Interval r = abs(x);
    ++t.cases;
    for_sample_points(rs, x, [&](double v) {
      ++t.checks;
      if (!r.contains(std::fabs(v))) t.fail("abs", x, x, v, v, r);
    });
    // Tightness: abs is exact (no rounding), so its ends are the range's ends.
    const double expect_lo = x.contains_zero() ? 0.0 : std::min(std::fabs(x.lo()), std::fabs(x.hi()));
    const double expect_hi = std::max(std::fabs(x.lo()), std::fabs(x.hi()));
    ++t.checks;
    if (r.lo() != expect_lo || r.hi() != expect_hi) t.fail("abs-tight", x, x, 0, 0, r);
  }
  EXPECT_EQ(t.violations, 0u);
}

// Square roots: certified by MPFR (RNDD / RNDU) at each sample; checked_sqrt must refuse an
// interval reaching below zero, and sqrt_of_nonnegative_part must enclose sqrt on the part >= 0
// and report the sign verdict correctly.
TEST(IntervalArithmeticProperty, SquareRootsEncloseMpfrAndNeverClampSilently) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("interval_sqrt"));
  Tally checked, partial;
  oracle::WidthStats widths("checked_sqrt");
  BigFloat fx, down, up;
  const std::uint64_t n = testing::scaled_cases(kCases);
  std::uint64_t refused = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    Interval x = oracle::hostile_interval(rs);
    if ((rs.next_u64() & 3u) != 0) x = abs(x);  // mostly non-negative, some reaching below zero
    const auto r = checked_sqrt(x);
    const SqrtOfNonnegativePart p = sqrt_of_nonnegative_part(x);
    ++checked.cases;
    ++partial.cases;
    ++checked.checks;
    if (x.lo() < 0.0) {
      ++refused;
      if (r.has_value() || r.error().code != ErrorCode::math_domain) checked.fail("sqrt-not-refused", x, x, 0, 0, {});
    } else if (!r.has_value()) {
      checked.fail("sqrt-refused", x, x, 0, 0, {});
    }
    const Verdict expected_verdict =
        x.lo() >= 0.0 ? Verdict::Proven : (x.hi() < 0.0 ? Verdict::Refuted : Verdict::Unknown);
    ++partial.checks;
    if (p.argument_nonnegative != expected_verdict) partial.fail("sqrt-verdict", x, x, 0, 0, p.value);
    for_sample_points(rs, x, [&](double v) {
      if (v < 0.0 || std::isinf(v)) return;
      mpfr_set_d(fx.get(), v, MPFR_RNDN);
      mpfr_sqrt(down.get(), fx.get(), MPFR_RNDD);
      mpfr_sqrt(up.get(), fx.get(), MPFR_RNDU);
      if (r.has_value()) {
        ++checked.checks;
        if (!oracle::bound_at_most(r->lo(), down) || !oracle::bound_at_least(r->hi(), up)) {
          checked.fail("checked_sqrt", x, x, v, v, *r);
        }
      }
      ++partial.checks;
      if (!oracle::bound_at_most(p.value.lo(), down) || !oracle::bound_at_least(p.value.hi(), up)) {
        partial.fail("sqrt_of_nonnegative_part", x, x, v, v, p.value);
      }
    });
    if (x.is_point() && r.has_value()) widths.add(r->hi() - r->lo(), std::sqrt(x.lo()));
  }
  widths.print();
  std::printf("[ cases    ] sqrt: %llu cases (%llu refused), %llu + %llu checks, %llu + %llu violations\n",
              static_cast<unsigned long long>(checked.cases), static_cast<unsigned long long>(refused),
              static_cast<unsigned long long>(checked.checks), static_cast<unsigned long long>(partial.checks),
              static_cast<unsigned long long>(checked.violations), static_cast<unsigned long long>(partial.violations));
  EXPECT_EQ(checked.violations, 0u);
  EXPECT_EQ(partial.violations, 0u);
}

// min, max, hull and intersection are exact (no rounding): the result must contain the image of
// every sampled pair and equal the exact range's ends.
TEST(IntervalArithmeticProperty, MinMaxHullIntersectionAreExactRanges) {
  RandomStream rs(testing::test_seed("interval_lattice"));
  Tally t;
  const std::uint64_t n = testing::scaled_cases(kCases);
  for (std::uint64_t i = 0; i < n; ++i) {
    const Interval a = oracle::hostile_interval(rs);
    const Interval b = oracle::hostile_interval(rs);
    const Interval mn = min(a, b);
    const Interval mx = max(a, b);
    const Interval h = hull(a, b);
    const auto common = intersection(a, b);
    ++t.cases;
    for_sample_pairs(rs, a, b, [&](double x, double y) {
      t.checks += 3;
      if (!mn.contains(std::min(x, y))) t.fail("min", a, b, x, y, mn);
      if (!mx.contains(std::max(x, y))) t.fail("max", a, b, x, y, mx);
      if (!h.contains(x) || !h.contains(y)) t.fail("hull", a, b, x, y, h);
      if (a.contains(y) && !(common.has_value() && common->contains(y))) t.fail("intersection", a, b, x, y, h);
      if (b.contains(x) && !(common.has_value() && common->contains(x))) t.fail("intersection", a, b, x, y, h);
    });
    t.checks += 4;
    if (mn.lo() != std::min(a.lo(), b.lo()) || mn.hi() != std::min(a.hi(), b.hi())) t.fail("min-tight", a, b, 0, 0, mn);
    if (mx.lo() != std::max(a.lo(), b.lo()) || mx.hi() != std::max(a.hi(), b.hi())) t.fail("max-tight", a, b, 0, 0, mx);
    if (h.lo() != std::min(a.lo(), b.lo()) || h.hi() != std::max(a.hi(), b.hi())) t.fail("hull-tight", a, b, 0, 0, h);
    const double lo = std::max(a.lo(), b.lo());
    const double hi = std::min(a.hi(), b.hi());
    if (lo <= hi) {
      if (!common.has_value() || common->lo() != lo || common->hi() != hi) t.fail("intersection-tight", a, b, lo, hi, h);
    } else if (common.has_value()) {
      t.fail("intersection-disjoint", a, b, lo, hi, *common);
    }
  }
  std::printf("[ cases    ] min/max/hull/intersection: %llu cases, %llu checks, %llu violations\n",
              static_cast<unsigned long long>(t.cases), static_cast<unsigned long long>(t.checks),
              static_cast<unsigned long long>(t.violations));
  EXPECT_EQ(t.violations, 0u);
}

// round_down / round_up, the base of every bound above: strictly outward at every sampled double,
// including the binade edges and the subnormal range, in all four rounding modes.
TEST(IntervalArithmeticProperty, OutwardStepsAreStrictlyOutwardInEveryRoundingMode) {
  RandomStream rs(testing::test_seed("round_down_up"));
  std::uint64_t violations = 0;
  const std::uint64_t n = testing::scaled_cases(kCases);
  const int modes[] = {FE_TONEAREST, FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO};
  for (int mode : modes) {
    std::fesetround(mode);
    for (std::uint64_t i = 0; i < n / 4; ++i) {
      double x = oracle::hostile_double(rs);
      if ((i & 7u) == 0) x = std::ldexp(1.0, static_cast<int>(rs.uniform_index(2000)) - 1000);  // binade edge
      if (!std::isfinite(x) || std::fabs(x) == DBL_MAX) continue;
      volatile double vx = x;  // evaluated at run time under `mode`
      const double d = round_down(vx);
      const double u = round_up(vx);
      if (!(d <= std::nextafter(x, -oracle::kInf)) || !(u >= std::nextafter(x, oracle::kInf))) {
        if (violations++ < 5) std::printf("VIOLATION mode %d x=%a down=%a up=%a\n", mode, x, d, u);
      }
    }
  }
  std::fesetround(FE_TONEAREST);
  EXPECT_EQ(violations, 0u);
}

}  // namespace
}  // namespace auvplan
