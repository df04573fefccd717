// B-spline route model (docs/design/algorithms.md#sec-4 and oracle 10.6).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/random/random_stream.hpp"
#include "auvplan/route/bspline_route.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

std::vector<Vec3> random_free(RandomStream& rs, std::size_t n) {
  std::vector<Vec3> f(n);
  for (auto& p : f) p = {rs.uniform(0, 4e5), rs.uniform(0, 4e5), rs.uniform(-1500, 0)};
  return f;
}

TEST(BSplineRoute, DefaultKnotVectorIsClampedUniformWithSevenSpans) {
  auto route = BSplineRoute::create({});
  ASSERT_TRUE(route);
  const std::vector<double> expected = {0, 0, 0, 0, 1.0 / 7, 2.0 / 7, 3.0 / 7, 4.0 / 7, 5.0 / 7, 6.0 / 7, 1, 1, 1, 1};
  ASSERT_EQ(route->knots().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_DOUBLE_EQ(route->knots()[i], expected[i]);
  EXPECT_EQ(route->control_point_count(), 10u);
  EXPECT_EQ(route->decision_size(), 12u);
  EXPECT_EQ(route->sample_count(), 100u);
}

TEST(BSplineRoute, RejectsZeroFreePointsAndTooFewSamples) {
  EXPECT_FALSE(BSplineRoute::create({0, 100}));
  EXPECT_FALSE(BSplineRoute::create({4, 1}));
}

TEST(BSplineRoute, BasisIsAPartitionOfUnityForEveryFreePointCount) {
  for (std::size_t free = 1; free <= 8; ++free) {
    auto route = BSplineRoute::create({free, 50});
    ASSERT_TRUE(route);
    for (int s = 0; s <= 200; ++s) {
      const double u = s / 200.0;
      double sum = 0.0;
      for (std::size_t i = 0; i < route->control_point_count(); ++i) {
        const double b = route->basis(i, u);
        EXPECT_GE(b, -1e-15);
        sum += b;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "free " << free << " u " << u;
    }
  }
}

TEST(BSplineRoute, SamplesInterpolateEndsAndMatchDeBoorAndCoxDeBoor) {
  RandomStream rs(auvplan::testing::test_seed("BSplineRoute.Samples"));
  for (std::size_t free : {1u, 2u, 4u, 6u}) {
    auto route = BSplineRoute::create({free, 37});
    ASSERT_TRUE(route);
    const Vec3 s{1000, 2000, -50};
    const Vec3 e{350000, 320000, -60};
    const auto f = random_free(rs, free);
    std::vector<Vec3> control(route->control_point_count());
    route->assemble_control_points(s, e, f, control);
    std::vector<Vec3> pts(route->sample_count());
    route->sample(control, pts);
    EXPECT_EQ(pts.front(), s);
    EXPECT_EQ(pts.back(), e);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const double u = route->sample_parameters()[k];
      const Vec3 d = route->evaluate(control, u);
      Vec3 c{0, 0, 0};
      for (std::size_t i = 0; i < control.size(); ++i) c = c + route->basis(i, u) * control[i];
      EXPECT_NEAR(pts[k].x, d.x, 1e-6);
      EXPECT_NEAR(pts[k].y, d.y, 1e-6);
      EXPECT_NEAR(pts[k].z, d.z, 1e-6);
      EXPECT_NEAR(c.x, d.x, 1e-6);
      EXPECT_NEAR(c.z, d.z, 1e-6);
    }
  }
}

TEST(BSplineRoute, FirstSpanIsStraightFromStartTowardsF1AndReachesOneSixth) {
  auto route = BSplineRoute::create({});
  ASSERT_TRUE(route);
  const Vec3 s{0, 0, 0};
  const Vec3 e{100, 100, -10};
  const std::vector<Vec3> f = {{60, 0, -30}, {20, 80, -5}, {90, 10, -40}, {50, 50, -20}};
  std::vector<Vec3> control(10);
  route->assemble_control_points(s, e, f, control);
  const Vec3 at = route->evaluate(control, 1.0 / 7.0);
  EXPECT_NEAR(at.x, 10.0, 1e-12);
  EXPECT_NEAR(at.y, 0.0, 1e-12);
  EXPECT_NEAR(at.z, -5.0, 1e-12);
  for (double u : {0.01, 0.05, 0.1}) {
    const Vec3 p = route->evaluate(control, u);
    EXPECT_NEAR(p.y, 0.0, 1e-12);             // on the line S -> F1
    EXPECT_NEAR(p.z, -0.5 * p.x, 1e-12);
  }
}

TEST(BSplineRoute, TabulatedDerivativesMatchFiniteDifferences) {
  RandomStream rs(auvplan::testing::test_seed("BSplineRoute.Derivatives"));
  auto route = BSplineRoute::create({4, 41});
  ASSERT_TRUE(route);
  const auto f = random_free(rs, 4);
  std::vector<Vec3> control(10);
  route->assemble_control_points({0, 0, -10}, {4e5, 4e5, -20}, f, control);
  std::vector<Vec3> d1(41), d2(41);
  route->sample_first_derivative(control, d1);
  route->sample_second_derivative(control, d2);
  const double h = 1e-5;
  for (std::size_t k = 1; k + 1 < 41; ++k) {
    const double u = route->sample_parameters()[k];
    // Skip samples within h of a knot (the second derivative jumps there).
    bool near_knot = false;
    for (double kn : route->knots()) near_knot = near_knot || std::fabs(kn - u) < 2 * h;
    if (near_knot) continue;
    const Vec3 a = route->evaluate(control, u - h);
    const Vec3 b = route->evaluate(control, u + h);
    const Vec3 m = route->evaluate(control, u);
    EXPECT_NEAR(d1[k].x, (b.x - a.x) / (2 * h), 1e-3 * (1 + std::fabs(d1[k].x)));
    EXPECT_NEAR(d2[k].y, (b.y - 2 * m.y + a.y) / (h * h), 1e-2 * (1 + std::fabs(d2[k].y)));
  }
}

// The tabulated samples are the weighted sums of the control points evaluated left to right, bit
// for bit (the evaluator's SSE2 pairing of x and y must not change a single rounding), and the
// fused derivative pass gives exactly what the two separate passes give.
TEST(BSplineRoute, SamplesAreTheLeftToRightWeightedSumsAndTheFusedDerivativesMatch) {
  const std::uint64_t seed = auvplan::testing::test_seed("BSplineRoute.LeftToRightSums");
  RandomStream rs(seed);
  for (std::size_t free : {1u, 4u, 7u}) {
    auto route = BSplineRoute::create({free, 101});
    ASSERT_TRUE(route);
    for (int trial = 0; trial < 20; ++trial) {
      const auto f = random_free(rs, free);
      std::vector<Vec3> control(route->control_point_count());
      route->assemble_control_points({rs.uniform(0, 4e5), rs.uniform(0, 4e5), -10}, {4e5, 4e5, -20}, f, control);
      std::vector<Vec3> pts(101), d1(101), d2(101), f1(101), f2(101);
      route->sample(control, pts);
      // The expected sums in the kernel's environment (round to nearest, no FTZ/DAZ), as the
      // route computes them, whatever the test process's environment (AUVPLAN_HOSTILE_FP).
      const FpEnvironmentGuard guard;
      for (std::size_t k = 1; k + 1 < pts.size(); ++k) {
        const double u = route->sample_parameters()[k];
        double x = 0.0, y = 0.0, z = 0.0;
        for (std::size_t i = 0; i < control.size(); ++i) {
          const double w = route->basis(i, u);
          x = x + w * control[i].x;
          y = y + w * control[i].y;
          z = z + w * control[i].z;
        }
        ASSERT_EQ(pts[k].x, x) << "seed " << seed << " free " << free << " sample " << k;
        ASSERT_EQ(pts[k].y, y) << "seed " << seed << " free " << free << " sample " << k;
        ASSERT_EQ(pts[k].z, z) << "seed " << seed << " free " << free << " sample " << k;
      }
      route->sample_first_derivative(control, d1);
      route->sample_second_derivative(control, d2);
      route->sample_derivatives(control, f1, f2);
      for (std::size_t k = 0; k < d1.size(); ++k) {
        ASSERT_EQ(f1[k], d1[k]) << "seed " << seed << " sample " << k;
        ASSERT_EQ(f2[k], d2[k]) << "seed " << seed << " sample " << k;
      }
    }
  }
}

TEST(DecisionFrame, BoundsStartAtZeroAndMappingRoundTrips) {
  DecisionFrame frame(-1000, 2000, -1600, 5000, 9000, 0, 4);
  const auto lb = frame.lower_bounds();
  const auto ub = frame.upper_bounds();
  ASSERT_EQ(lb.size(), 12u);
  for (double v : lb) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(ub[0], 6000.0);
  EXPECT_EQ(ub[1], 7000.0);
  EXPECT_EQ(ub[2], 1600.0);
  std::vector<double> d = {0, 0, 0, 6000, 7000, 1600, 100, 200, 300, 1, 2, 3};
  std::vector<Vec3> pts(4);
  frame.to_local(d, pts);
  EXPECT_EQ(pts[0], (Vec3{-1000, 2000, -1600}));
  EXPECT_EQ(pts[1], (Vec3{5000, 9000, 0}));
  std::vector<double> back(12);
  frame.to_decision(pts, back);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(back[i], d[i]);
}

}  // namespace
}  // namespace auvplan
