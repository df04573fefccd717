// Enclosure property of atan2 on intervals against MPFR (256 bits, directed rounding).
//
// The range of atan2 over a box that neither contains the origin nor meets the branch cut (the
// negative x axis) is attained at the box's corners (the box is convex and seen from the origin
// under an angle below pi; supporting rays through the origin touch it at corners), so checking the
// four corners against MPFR proves the enclosure of the whole range for that case; a random
// interior point is checked too. Boxes that meet the cut or contain the origin must give the whole
// principal range [-pi, pi] (documented behaviour).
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

struct Tally {
  std::uint64_t cases = 0, checks = 0, violations = 0;
  void fail(const char* what, const Interval& x, double v, const Interval& r) {
    if (violations++ < 5) {
      std::printf("VIOLATION %s: X=[%a,%a] x=%a result=[%a,%a]\n", what, x.lo(), x.hi(), v, r.lo(), r.hi());
    }
  }
};

// Boxes for atan2: hostile intervals, plus boxes hugging the axes and the branch cut.
Interval atan2_interval(RandomStream& rs) {
  switch (rs.uniform_index(4)) {
    case 0: return Interval(0.0, rs.uniform(0.0, 10.0));
    case 1: return Interval(-rs.uniform(0.0, 10.0), -0.0);
    default: return oracle::hostile_interval(rs);
  }
}

TEST(IntervalElementaryProperty, Atan2ContainsMpfrValuesAtCornersAndInteriorPoints) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("interval_atan2"));
  Tally t;
  oracle::WidthStats widths("interval_atan2");
  BigFloat fy, fx, down, up, pi_down;
  mpfr_const_pi(pi_down.get(), MPFR_RNDD);
  BigFloat pi_up;
  mpfr_const_pi(pi_up.get(), MPFR_RNDU);
  const std::uint64_t n = testing::scaled_cases(kCases);
  std::uint64_t whole_cases = 0;
  // n boxes away from the cut and origin, besides the boxes that meet them.
  for (std::uint64_t regular = 0; regular < n;) {
    const Interval y = atan2_interval(rs);
    const Interval x = atan2_interval(rs);
    const Interval r = atan2(y, x);
    ++t.cases;
    const bool meets_cut_or_origin = y.contains_zero() && x.lo() <= 0.0;
    if (!meets_cut_or_origin) ++regular;
    if (meets_cut_or_origin) {
      ++whole_cases;
      ++t.checks;
      // Documented: the whole principal range [-pi, pi].
      mpfr_neg(down.get(), pi_up.get(), MPFR_RNDN);
      if (!oracle::bound_at_most(r.lo(), down) || !oracle::bound_at_least(r.hi(), pi_up)) {
        t.fail("atan2 whole", y, x.lo(), r);
      }
    }
    // Regular boxes: the four corners (which attain the range) and, in every fourth case, a random
    // interior point. Boxes meeting the cut or origin were checked against the whole range above.
    if (meets_cut_or_origin) continue;
    const double py = oracle::point_in(rs, y);
    const double px = oracle::point_in(rs, x);
    const double corners[5][2] = {{y.lo(), x.lo()}, {y.lo(), x.hi()}, {y.hi(), x.lo()}, {y.hi(), x.hi()}, {py, px}};
    for (int c = 0; c < ((t.cases & 3u) == 0 ? 5 : 4); ++c) {
      {
        const double vy = corners[c][0];
        const double vx = corners[c][1];
        if (vy == 0.0 && vx == 0.0) continue;  // atan2 is undefined at the origin
        // Real arguments: -0.0 is the real number 0, whose angle on (-pi, pi] is 0 or pi.
        mpfr_set_d(fy.get(), vy == 0.0 ? 0.0 : vy, MPFR_RNDN);
        mpfr_set_d(fx.get(), vx == 0.0 ? 0.0 : vx, MPFR_RNDN);
        const int inexact = mpfr_atan2(down.get(), fy.get(), fx.get(), MPFR_RNDD);
        mpfr_set(up.get(), down.get(), MPFR_RNDN);
        if (inexact != 0) mpfr_nextabove(up.get());
        ++t.checks;
        if (!oracle::bound_at_most(r.lo(), down) || !oracle::bound_at_least(r.hi(), up)) {
          if (t.violations < 5) std::printf("  at y=%a x=%a\n", vy, vx);
          t.fail("atan2", y, vx, r);
        }
      }
    }
    if (y.is_point() && x.is_point() && !meets_cut_or_origin) {
      widths.add(r.hi() - r.lo(), std::fabs(mpfr_get_d(down.get(), MPFR_RNDN)));
    }
  }
  widths.print();
  std::printf("[ cases    ] interval_atan2: %llu cases (%llu meeting the cut or origin), %llu checks, %llu violations\n",
              static_cast<unsigned long long>(t.cases), static_cast<unsigned long long>(whole_cases),
              static_cast<unsigned long long>(t.checks), static_cast<unsigned long long>(t.violations));
  EXPECT_EQ(t.violations, 0u);
}

}  // namespace
}  // namespace auvplan
