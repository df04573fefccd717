// Enclosure property of sin, cos and atan2 on intervals against MPFR (256 bits, directed rounding).
//
// Per case: the libm-based result must contain MPFR's certified value at the end points and at
// random interior points, and must reach the extremum (+1 or -1) whenever X contains a critical
// point (pi/2 + 2 pi k etc., located with MPFR at 1200 bits, enough for every double argument).
// Since sin and cos are monotone between critical points, these checks together prove that the
// result contains the true range of that case (end point values + attained extrema). For atan2 the
// range over a box that neither contains the origin nor meets the branch cut is attained at the
// corners; boxes that do must give the whole [-pi, pi] (interval_atan2_property_test.cpp).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval_math.hpp"
#include "property/exact_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using oracle::BigFloat;

constexpr std::uint64_t kCases = 1'000'000;

// Higher-precision scratch for locating critical points of huge arguments.
class WideFloat {
 public:
  WideFloat() { mpfr_init2(x_, 1200); }  // 1024-bit exponents + 176 bits
  ~WideFloat() { mpfr_clear(x_); }
  WideFloat(const WideFloat&) = delete;
  WideFloat& operator=(const WideFloat&) = delete;
  mpfr_t& get() { return x_; }

 private:
  mpfr_t x_;
};

// Does [lo, hi] contain phase + 2 pi k for some integer k (phase = offset_quarters * pi / 2)?
class CriticalPoints {
 public:
  bool contains(const Interval& x, int offset_quarters) {
    mpfr_const_pi(pi_.get(), MPFR_RNDN);
    mpfr_mul_si(phase_.get(), pi_.get(), offset_quarters, MPFR_RNDN);
    mpfr_div_2ui(phase_.get(), phase_.get(), 1, MPFR_RNDN);
    mpfr_mul_2ui(two_pi_.get(), pi_.get(), 1, MPFR_RNDN);
    mpfr_set_d(t_.get(), x.lo(), MPFR_RNDN);
    mpfr_sub(t_.get(), t_.get(), phase_.get(), MPFR_RNDN);
    mpfr_div(t_.get(), t_.get(), two_pi_.get(), MPFR_RNDN);
    mpfr_ceil(t_.get(), t_.get());
    mpfr_mul(t_.get(), t_.get(), two_pi_.get(), MPFR_RNDN);
    mpfr_add(t_.get(), t_.get(), phase_.get(), MPFR_RNDN);  // smallest critical point >= lo
    return mpfr_cmp_d(t_.get(), x.hi()) <= 0;
  }

 private:
  WideFloat pi_, phase_, two_pi_, t_;
};

struct Tally {
  std::uint64_t cases = 0, checks = 0, violations = 0;
  void fail(const char* what, const Interval& x, double v, const Interval& r) {
    if (violations++ < 5) {
      std::printf("VIOLATION %s: X=[%a,%a] x=%a result=[%a,%a]\n", what, x.lo(), x.hi(), v, r.lo(), r.hi());
    }
  }
};

// Trigonometric stress intervals: hostile intervals, plus intervals around multiples of pi/2 of
// every size (near-degenerate: an end point a few ulps from a critical point).
Interval trig_interval(RandomStream& rs) {
  if ((rs.next_u64() & 1u) != 0) return oracle::hostile_interval(rs);
  const double k = static_cast<double>(static_cast<std::int64_t>(rs.uniform_index(2'000'001)) - 1'000'000);
  const double centre = k * (M_PI / 2.0) * ((rs.next_u64() & 1u) != 0 ? 1.0 : 1e-3);
  const double half_width_mantissa = rs.uniform01();
  const double half_width = std::ldexp(half_width_mantissa, -static_cast<int>(rs.uniform_index(60)));
  const double offset = rs.uniform(-1.0, 1.0) * half_width;
  return Interval::spanning(centre + offset - half_width, centre + offset + 4.0 * half_width * rs.uniform01());
}

enum class Trig { Sin, Cos };

void run_trig(const char* name, Trig kind) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed(name));
  Tally t;
  oracle::WidthStats widths(name);
  BigFloat fx, down, up;
  CriticalPoints critical;
  const std::uint64_t n = testing::scaled_cases(kCases);
  std::uint64_t with_max = 0, with_min = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    const Interval x = trig_interval(rs);
    const Interval r = kind == Trig::Sin ? sin(x) : cos(x);
    ++t.cases;
    ++t.checks;
    if (!(r.lo() >= -1.0 && r.hi() <= 1.0 && r.lo() <= r.hi())) t.fail("range", x, 0, r);
    if (!x.is_finite() || x.hi() - x.lo() >= 6.0) {
      ++t.checks;
      if (r.lo() != -1.0 || r.hi() != 1.0) t.fail("wide", x, 0, r);
      continue;
    }
    const double samples[] = {x.lo(), x.hi(), oracle::point_in(rs, x)};
    for (double v : samples) {
      mpfr_set_d(fx.get(), v, MPFR_RNDN);
      const int inexact = kind == Trig::Sin ? mpfr_sin(down.get(), fx.get(), MPFR_RNDD)
                                            : mpfr_cos(down.get(), fx.get(), MPFR_RNDD);
      mpfr_set(up.get(), down.get(), MPFR_RNDN);
      if (inexact != 0) mpfr_nextabove(up.get());  // exact value in [down, up]
      ++t.checks;
      if (!oracle::bound_at_most(r.lo(), down) || !oracle::bound_at_least(r.hi(), up)) t.fail(name, x, v, r);
    }
    // Critical points (quarters of pi): sin max at 1, min at -1 (i.e. 3); cos max at 0, min at 2.
    if (!x.is_point()) {  // a point never contains an (irrational) critical point
      const int max_q = kind == Trig::Sin ? 1 : 0;
      const int min_q = kind == Trig::Sin ? -1 : 2;
      t.checks += 2;
      if (critical.contains(x, max_q)) {
        ++with_max;
        if (r.hi() != 1.0) t.fail("misses maximum", x, 0, r);
      }
      if (critical.contains(x, min_q)) {
        ++with_min;
        if (r.lo() != -1.0) t.fail("misses minimum", x, 0, r);
      }
    }
    if (x.is_point()) widths.add(r.hi() - r.lo(), std::fabs(mpfr_get_d(down.get(), MPFR_RNDN)));
  }
  widths.print();
  std::printf("[ cases    ] %s: %llu cases (%llu containing a maximum, %llu a minimum), %llu checks, %llu violations\n",
              name, static_cast<unsigned long long>(t.cases), static_cast<unsigned long long>(with_max),
              static_cast<unsigned long long>(with_min), static_cast<unsigned long long>(t.checks),
              static_cast<unsigned long long>(t.violations));
  EXPECT_EQ(t.violations, 0u);
}

TEST(IntervalElementaryProperty, SinContainsMpfrValuesAndReachesAttainedExtrema) { run_trig("interval_sin", Trig::Sin); }
TEST(IntervalElementaryProperty, CosContainsMpfrValuesAndReachesAttainedExtrema) { run_trig("interval_cos", Trig::Cos); }

TEST(IntervalElementaryProperty, PiAndInverseTwoPiIntervalsContainTheirConstants) {
  BigFloat pi;
  mpfr_const_pi(pi.get(), MPFR_RNDN);
  const Interval p = interval_pi();
  EXPECT_GT(mpfr_cmp_d(pi.get(), p.lo()), 0);
  EXPECT_LT(mpfr_cmp_d(pi.get(), p.hi()), 0);
  EXPECT_EQ(std::nextafter(p.lo(), 4.0), p.hi());
  BigFloat inv;
  mpfr_mul_2ui(inv.get(), pi.get(), 1, MPFR_RNDN);
  mpfr_ui_div(inv.get(), 1, inv.get(), MPFR_RNDN);
  const Interval q = interval_inverse_two_pi();
  EXPECT_GT(mpfr_cmp_d(inv.get(), q.lo()), 0);
  EXPECT_LT(mpfr_cmp_d(inv.get(), q.hi()), 0);
}

}  // namespace
}  // namespace auvplan
