// Levy flight by Mantegna's method (docs/design/algorithms.md#sec-10-4): sigma_u, the median of |Levy| and the
// tail frequency against numerical integrals of the defining distribution, no NaN or infinity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "auvplan/optimise/levy_flight.hpp"
#include "support/test_seed.hpp"

namespace auvplan::optimise {
namespace {

// P(|u| / |v|^(2/3) <= m) = E_v[ erf(m |v|^(2/3) / (sigma sqrt 2)) ], v ~ N(0,1): a numerical
// integral over v (trapezoid on [0, 12], 40000 steps), independent of our generator.
double levy_abs_cdf(double m) {
  const double sigma = mantegna_sigma_u_beta_1_5;
  const int steps = 40000;
  const double h = 12.0 / steps;
  double total = 0.0;
  for (int s = 0; s <= steps; ++s) {
    const double v = s * h;
    const double density = 2.0 * std::exp(-0.5 * v * v) / std::sqrt(2.0 * std::numbers::pi);  // |v| half-normal
    const double inner = std::erf(m * std::cbrt(v * v) / (sigma * std::numbers::sqrt2));
    total += (s == 0 || s == steps ? 0.5 : 1.0) * density * inner;
  }
  return total * h;
}

TEST(LevyFlight, SigmaUMatchesTheClosedForm) {
  EXPECT_NEAR(mantegna_sigma_u(1.5), 0.6965745025576967, 1e-15);
  EXPECT_EQ(mantegna_sigma_u_beta_1_5, 0.6965745025576967);
}

TEST(LevyFlight, MedianAndTailMatchTheDistribution) {
  RandomStream rng(testing::test_seed("MedianAndTailMatchTheDistribution"));
  const std::size_t n = static_cast<std::size_t>(testing::scaled_cases(400000));
  std::vector<double> magnitudes(n);
  std::size_t above_10 = 0;
  std::size_t above_100 = 0;
  for (double& m : magnitudes) {
    const double x = levy_step(rng);
    ASSERT_TRUE(std::isfinite(x));
    m = std::fabs(x);
    above_10 += m > 10.0 ? 1 : 0;
    above_100 += m > 100.0 ? 1 : 0;
  }
  std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(n / 2), magnitudes.end());
  const double sample_median = magnitudes[n / 2];
  // Reference median: bisection on the integral.
  double lo = 0.0;
  double hi = 10.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (levy_abs_cdf(mid) < 0.5 ? lo : hi) = mid;
  }
  const double median = 0.5 * (lo + hi);
  std::printf("[ levy     ] median |Levy|: sample %.5f, integral %.5f\n", sample_median, median);
  EXPECT_NEAR(sample_median / median, 1.0, 0.01);  // standard error of the median ~0.2 % at n = 4e5
  // Tail: P(|L| > 10) from the integral; the sample count is binomial, allow 5 standard deviations.
  const double p10 = 1.0 - levy_abs_cdf(10.0);
  const double expected = p10 * static_cast<double>(n);
  std::printf("[ levy     ] P(|L| > 10): sample %.6f, integral %.6f\n", static_cast<double>(above_10) / static_cast<double>(n), p10);
  EXPECT_NEAR(static_cast<double>(above_10), expected, 5.0 * std::sqrt(expected) + 1.0);
  // Heavy tail with index 1.5: P(>100) / P(>10) -> 10^-1.5 = 0.0316.
  const double ratio = static_cast<double>(above_100) / static_cast<double>(above_10);
  EXPECT_NEAR(ratio, std::pow(10.0, -1.5), 0.012);
}

TEST(LevyFlight, StepsAreDeterministicPerStream) {
  RandomStream a = RandomStream::derive(42, 3, 7, 1);
  RandomStream b = RandomStream::derive(42, 3, 7, 1);
  std::vector<double> x(12), y(12);
  levy_steps(a, x);
  levy_steps(b, y);
  EXPECT_EQ(x, y);
}

}  // namespace
}  // namespace auvplan::optimise
