// The smoothness angle (src/evaluation/smoothness_atan2.hpp) against MPFR's atan2 at 256 bits:
// absolute error at most 2e-15 rad over random arguments in every quadrant and octant, spread over
// 600 binary orders of magnitude, plus the axes, the diagonals and the octant boundary tan(pi/8);
// and libm's conventions for signed zeros, infinities and NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "evaluation/smoothness_atan2.hpp"
#include "property/exact_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using evaluation_detail::smoothness_atan2;
using oracle::BigFloat;

constexpr double kAbsoluteTolerance_rad = 2e-15;

// |smoothness_atan2(y, x) - atan2(y, x)| in radians, the exact value from MPFR.
double absolute_error(double y, double x) {
  BigFloat fy, fx, exact, got;
  mpfr_set_d(fy.get(), y, MPFR_RNDN);
  mpfr_set_d(fx.get(), x, MPFR_RNDN);
  mpfr_atan2(exact.get(), fy.get(), fx.get(), MPFR_RNDN);
  mpfr_set_d(got.get(), smoothness_atan2(y, x), MPFR_RNDN);
  mpfr_sub(got.get(), got.get(), exact.get(), MPFR_RNDN);
  return std::fabs(mpfr_get_d(got.get(), MPFR_RNDN));
}

TEST(SmoothnessAtan2, IsWithinTwoTimesTenToTheMinusFifteenOfMpfrEverywhere) {
  RandomStream rs(testing::test_seed("SmoothnessAtan2.Mpfr"));
  const std::uint64_t cases = testing::scaled_cases(200000);
  double worst = 0.0;
  std::uint64_t violations = 0;
  auto check = [&](double y, double x) {
    const double e = absolute_error(y, x);
    worst = std::max(worst, e);
    if (!(e <= kAbsoluteTolerance_rad) && violations++ < 5) {
      std::printf("VIOLATION y=%a x=%a error=%g\n", y, x, e);
    }
  };
  for (std::uint64_t n = 0; n < cases; ++n) {
    // A random direction, then a random scale (both components scaled alike: the angle is kept,
    // the division t = small / big meets every exponent), random signs.
    const double angle = rs.uniform(0.0, 1.5707963267948966);
    const double scale = std::ldexp(1.0, static_cast<int>(rs.uniform_index(600)) - 300);
    double y = std::sin(angle) * scale;
    double x = std::cos(angle) * scale;
    if (rs.uniform_index(2) == 0) y = -y;
    if (rs.uniform_index(2) == 0) x = -x;
    check(y, x);
    // Independent magnitudes too (very flat and very steep directions).
    check(rs.uniform(-1.0, 1.0) * std::ldexp(1.0, static_cast<int>(rs.uniform_index(80)) - 40),
          rs.uniform(-1.0, 1.0) * std::ldexp(1.0, static_cast<int>(rs.uniform_index(80)) - 40));
  }
  // Axes, diagonals and both sides of the octant split t = tan(pi/8).
  const double tan_pi_8 = 0.41421356237309503;
  for (const double s : {1.0, -1.0}) {
    for (const double c : {1.0, -1.0}) {
      check(0.0 * s, c);
      check(s, 0.0 * c);
      check(s, c);
      check(s * tan_pi_8, c);
      check(s * std::nextafter(tan_pi_8, 0.0), c);
      check(s * std::nextafter(tan_pi_8, 1.0), c);
      check(s, c * tan_pi_8);
      check(s * 1e-300, c);
      check(s, c * 1e-300);
    }
  }
  std::printf("[ atan2    ] worst absolute error %.3g rad over %llu random pairs\n", worst,
              static_cast<unsigned long long>(2 * cases));
  EXPECT_EQ(violations, 0u);
}

TEST(SmoothnessAtan2, KeepsLibmConventionsForZerosInfinitiesAndNaN) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double y : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
    for (const double x : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
      const double got = smoothness_atan2(y, x);
      const double want = std::atan2(y, x);
      EXPECT_NEAR(got, want, kAbsoluteTolerance_rad) << "y=" << y << " x=" << x;
      EXPECT_EQ(std::signbit(got), std::signbit(want)) << "y=" << y << " x=" << x;
    }
  }
  EXPECT_TRUE(std::isnan(smoothness_atan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(smoothness_atan2(1.0, nan)));
  EXPECT_TRUE(std::isnan(smoothness_atan2(nan, nan)));
}

}  // namespace
}  // namespace auvplan
