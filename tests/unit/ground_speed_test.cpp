// Ground-speed extremes over a current box against a dense brute force (docs/design/algorithms.md oracle
// 10.7): m > V, direction arcs wrapping past +-pi, wide and full arcs, climbing and vertical legs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "auvplan/evaluation/ground_speed.hpp"
#include "auvplan/random/random_stream.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

constexpr double kPi = std::numbers::pi;

struct Brute {
  double max = 0.0;     // over feasible points
  double min = 1e300;   // over all points (0 if any infeasible)
  bool any_infeasible = false;
};

// Grid of n x n over (m, alpha) plus the two critical directions (along and against the track)
// when they lie in the arc, each at every grid magnitude.
Brute brute_force(const Vec3& dir, double m_lo, double m_hi, double a_lo, double a_hi, double V, int n) {
  const double len = std::sqrt(dot(dir, dir));
  const double ex = dir.x / len, ey = dir.y / len;
  Brute b;
  auto visit = [&](double m, double a) {
    const double g = realised_ground_speed(m * std::cos(a), m * std::sin(a), ex, ey, V);
    if (g <= 0.0) {
      b.any_infeasible = true;
      b.min = 0.0;
    } else {
      b.max = std::max(b.max, g);
      b.min = std::min(b.min, g);
    }
  };
  const double beta = std::atan2(dir.y, dir.x);
  for (int i = 0; i < n; ++i) {
    const double m = m_lo + (m_hi - m_lo) * i / (n - 1);
    for (int j = 0; j < n; ++j) visit(m, a_lo + (a_hi - a_lo) * j / (n - 1));
    for (double crit : {beta, beta + kPi}) {
      for (int turn = -3; turn <= 3; ++turn) {
        const double a = crit + 2 * kPi * turn;
        if (a >= a_lo && a <= a_hi) visit(m, a);
      }
    }
  }
  return b;
}

TEST(GroundSpeed, BoundsEqualDenseBruteForceOnRandomBoxes) {
  RandomStream rs(auvplan::testing::test_seed("GroundSpeed.BruteForce"));
  const double V = 0.9;
  const std::uint64_t cases = auvplan::testing::scaled_cases(3000);
  int strong = 0, wrapped = 0, vertical = 0, wide = 0, infeasible = 0;
  for (std::uint64_t c = 0; c < cases; ++c) {
    // Magnitude box, sometimes beyond V.
    const double m_lo = rs.uniform01() < 0.3 ? rs.uniform(0.7, 1.4) : rs.uniform(0.0, 0.6);
    const double m_hi = m_lo + (rs.uniform01() < 0.2 ? 0.0 : rs.uniform(0.0, 0.3));
    // Direction arc: narrow, across +-pi, wide (> pi) or full.
    double centre = rs.uniform(-kPi, kPi);
    const double kind = rs.uniform01();
    double half = kind < 0.6 ? rs.uniform(0.0, 0.5) : (kind < 0.85 ? rs.uniform(1.4, 3.0) : rs.uniform(3.15, 3.3));
    if (kind < 0.2) centre = (rs.uniform01() < 0.5 ? 1 : -1) * rs.uniform(kPi - 0.3, kPi + 0.3);
    if (rs.uniform01() < 0.1) half = 0.0;
    const double a_lo = centre - half, a_hi = centre + half;
    // Track direction: horizontal, climbing, steep or vertical.
    Vec3 dir{rs.uniform(-1, 1), rs.uniform(-1, 1), 0.0};
    const double tilt = rs.uniform01();
    if (tilt < 0.1) {
      dir = {0.0, 0.0, rs.uniform01() < 0.5 ? 1.0 : -1.0};
      ++vertical;
    } else if (tilt < 0.5) {
      dir.z = rs.uniform(-3, 3);
    }
    strong += m_hi > V;
    wrapped += (a_lo < -kPi || a_hi > kPi);
    wide += half > kPi / 2;
    const GroundSpeedBounds g = ground_speed_bounds(dir, Interval(m_lo, m_hi), Interval(a_lo, a_hi), V);
    const Brute b = brute_force(dir, m_lo, m_hi, a_lo, a_hi, V, 121);
    infeasible += b.any_infeasible;
    // Enclosure (one-sided, exact up to rounding of the brute force).
    EXPECT_GE(g.max_upper_mps, b.max * (1 - 1e-12)) << "case " << c;
    if (g.all_passable) {
      EXPECT_FALSE(b.any_infeasible) << "case " << c;
      EXPECT_LE(g.min_lower_mps, b.min * (1 + 1e-12)) << "case " << c;
      // Tightness: the brute force grid gets within its resolution of the exact extremes.
      EXPECT_NEAR(g.min_lower_mps, b.min, 1e-4 + 1e-3 * b.min) << "case " << c;
    } else {
      EXPECT_TRUE(b.any_infeasible) << "case " << c << " m=[" << m_lo << "," << m_hi << "] a=[" << a_lo << ","
                                    << a_hi << "] dir=" << dir.x << "," << dir.y << "," << dir.z;
    }
    if (b.max > 0.0) {
      EXPECT_NEAR(g.max_upper_mps, b.max, 2e-3 * (1 + b.max)) << "case " << c;
    }
  }
  // The generator covers every regime the oracle names (thresholds scale with the case count, so
  // that AUVPLAN_TEST_CASES_SCALE=0.1 in the sanitizer run keeps the same proportions).
  const auto share = [cases](std::uint64_t divisor) { return static_cast<int>(cases / divisor); };
  EXPECT_GT(strong, share(30));
  EXPECT_GT(wrapped, share(30));
  EXPECT_GT(vertical, share(60));
  EXPECT_GT(wide, share(30));
  EXPECT_GT(infeasible, share(30));
}

TEST(GroundSpeed, PointBoxGivesTheNominalGroundSpeed) {
  // phi = theta = 0: both bounds equal g(c_v, c_d - beta) up to rounding (oracle 10.9).
  const double V = 0.9;
  const Vec3 dir{3.0, 4.0, 0.0};
  const double m = 0.4, a = 0.3;
  const double g = realised_ground_speed(m * std::cos(a), m * std::sin(a), 0.6, 0.8, V);
  const GroundSpeedBounds b = ground_speed_bounds(dir, Interval(m), Interval(a), V);
  ASSERT_TRUE(b.all_passable);
  // Within the fast path's a-priori margins: 2^-47 (V + m) ~ 9e-15 for g, plus the direction
  // margin (~5e-15) times m (docs/evaluator.md "Fast path").
  EXPECT_NEAR(b.max_upper_mps, g, 2e-14);
  EXPECT_NEAR(b.min_lower_mps, g, 2e-14);
  EXPECT_GE(b.max_upper_mps, b.min_lower_mps);
}

TEST(GroundSpeed, CurrentAlongTrackAddsAndAgainstSubtracts) {
  const double V = 0.9;
  const GroundSpeedBounds along = ground_speed_bounds({1, 0, 0}, Interval(0.5), Interval(-0.1, 0.1), V);
  EXPECT_NEAR(along.max_upper_mps, 1.4, 1e-12);  // u_max = 1 inside the arc: V + m
  const GroundSpeedBounds against = ground_speed_bounds({-1, 0, 0}, Interval(0.5), Interval(-0.1, 0.1), V);
  ASSERT_TRUE(against.all_passable);
  EXPECT_NEAR(against.min_lower_mps, 0.4, 1e-12);  // u_min = -1: V - m
}

TEST(GroundSpeed, VerticalLegIgnoresDirectionAndFailsWhenCurrentExceedsSpeed) {
  const GroundSpeedBounds ok = ground_speed_bounds({0, 0, -1}, Interval(0.3, 0.5), Interval(0, 1), 0.9);
  ASSERT_TRUE(ok.all_passable);
  EXPECT_NEAR(ok.max_upper_mps, std::sqrt(0.81 - 0.09), 1e-12);
  EXPECT_NEAR(ok.min_lower_mps, std::sqrt(0.81 - 0.25), 1e-12);
  const GroundSpeedBounds bad = ground_speed_bounds({0, 0, 1}, Interval(0.95, 1.0), Interval(0, 1), 0.9);
  EXPECT_FALSE(bad.all_passable);
  EXPECT_LE(bad.max_upper_mps, kMinimumGroundSpeed_mps);  // no realisation passes
}

TEST(GroundSpeed, StrongHeadCurrentIsImpassableButTailCurrentIsNot) {
  const GroundSpeedBounds head = ground_speed_bounds({1, 0, 0}, Interval(1.0, 1.2), Interval(kPi - 0.1, kPi + 0.1), 0.9);
  EXPECT_FALSE(head.all_passable);
  const GroundSpeedBounds tail = ground_speed_bounds({1, 0, 0}, Interval(1.0, 1.2), Interval(-0.1, 0.1), 0.9);
  EXPECT_TRUE(tail.all_passable);
  EXPECT_NEAR(tail.max_upper_mps, 2.1, 1e-12);
}

}  // namespace
}  // namespace auvplan
