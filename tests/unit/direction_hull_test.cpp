// DirectionHull (src/environment/direction_hull.hpp): the smallest arc containing direction arcs,
// against a brute force (the smallest covering arc starts at the start of one of the arcs).
#include "environment/direction_hull.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/test_seed.hpp"

namespace auvplan {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double mod_two_pi(double a) {
  double r = std::fmod(a, kTwoPi);
  return r < 0 ? r + kTwoPi : r;
}

bool in_arc(double angle, const Interval& arc) {
  return mod_two_pi(angle - arc.lo()) <= arc.hi() - arc.lo() + 1e-12;
}

TEST(DirectionHull, EqualsTheBruteForceSmallestCoveringArcOnRandomArcSets) {
  RandomStream rng(testing::test_seed("DirectionHull.BruteForce"));
  for (std::uint64_t n = 0; n < testing::scaled_cases(20000); ++n) {
    const std::size_t count = 1 + static_cast<std::size_t>(rng.uniform01() * 6.0);
    const bool clustered = rng.uniform01() < 0.5;  // exercise both the fast and the general path
    const double centre = rng.uniform(-10.0, 10.0);
    std::vector<std::pair<double, double>> arcs;
    detail::DirectionHull hull;
    for (std::size_t a = 0; a < count; ++a) {
      const double lo = clustered ? centre + rng.uniform(-0.5, 0.5) : rng.uniform(-10.0, 10.0);
      const double w = rng.uniform01() * (clustered ? 0.4 : 2.0);
      arcs.emplace_back(lo, w);
      hull.add(lo, lo + w);
    }
    const Interval h = hull.hull();
    ASSERT_GT(h.lo(), -std::numbers::pi - 1e-12);
    ASSERT_LE(h.lo(), std::numbers::pi + 1e-12);
    for (const auto& [lo, w] : arcs) {
      for (double f : {0.0, 0.5, 1.0}) ASSERT_TRUE(in_arc(lo + f * w, h)) << "arc point outside the hull";
    }
    double best = kTwoPi;
    for (const auto& [s, ws] : arcs) {
      double need = 0.0;
      for (const auto& [lo, w] : arcs) need = std::max(need, mod_two_pi(lo - s) + w);
      (void)ws;
      best = std::min(best, need);
    }
    if (best >= kTwoPi) best = kTwoPi;
    ASSERT_NEAR(h.hi() - h.lo(), best, 1e-9) << "not the smallest covering arc";
  }
}

TEST(DirectionHull, FullCircleWhenAnArcReachesTwoPiOrArcsCoverTheCircle) {
  detail::DirectionHull a;
  a.add(0.0, kTwoPi);
  EXPECT_EQ(a.hull().lo(), -std::numbers::pi);
  EXPECT_EQ(a.hull().hi(), std::numbers::pi);
  detail::DirectionHull b;
  for (int k = 0; k < 4; ++k) b.add(k * std::numbers::pi / 2.0, k * std::numbers::pi / 2.0 + 1.7);
  EXPECT_EQ(b.hull().hi() - b.hull().lo(), kTwoPi);
}

TEST(DirectionHull, ArcsAcrossPiStayNarrow) {
  detail::DirectionHull h;
  h.add(3.0, 3.1);
  h.add(-3.1, -3.0);  // the same as 3.18 .. 3.28
  const Interval r = h.hull();
  EXPECT_NEAR(r.hi() - r.lo(), 0.28318530717958623, 1e-9);
  EXPECT_TRUE(in_arc(3.0, r));
  EXPECT_TRUE(in_arc(-3.0, r));
}

}  // namespace
}  // namespace auvplan
