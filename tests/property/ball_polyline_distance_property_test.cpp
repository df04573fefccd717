// Enclosure property of segment_ball_distance_range and of the batch entry points
// (polyline_point_distance, polyline_ball_distance_range, polyline_balls_distance_ranges) against
// exact GMP rationals: the result contains [max(0, rho - r), rho + r] (rho the exact centre-segment
// or centre-polyline distance), decided exactly on squares.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "property/distance_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

constexpr std::uint64_t kCases = 1'000'000;

double hostile_radius(RandomStream& rs) {
  switch (rs.uniform_index(5)) {
    case 0: return 0.0;
    case 1: return rs.uniform(0.0, 1.0);
    case 2: {  // subnormal
      const double m = rs.uniform01();
      return std::ldexp(m, -1022 - static_cast<int>(rs.uniform_index(52)));
    }
    default: return rs.uniform(0.0, 2e4);  // hazard balls of up to 20 km
  }
}

TEST(BallDistanceProperty, SegmentBallRangeEnclosesExactNearestAndFarthestDistances) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("segment_ball_distance_range"));
  oracle::ExactSegmentDistance exact;
  oracle::Rational rho2;
  oracle::WidthStats widths("segment_ball_distance_range (hi-lo)/(rho+r)");
  std::uint64_t violations = 0;
  const std::uint64_t n = testing::scaled_cases(kCases);
  for (std::uint64_t i = 0; i < n; ++i) {
    const oracle::SegmentCase c = oracle::hostile_segment_case(rs);
    const double radius = hostile_radius(rs);
    exact.squared(c.p, c.a, c.b, rho2);
    const Interval r = segment_ball_distance_range(guard, {c.a, c.b}, {c.p, radius});
    if (!oracle::encloses_ball_range(r, rho2, radius)) {
      if (violations++ < 5) {
        std::printf("VIOLATION: p=(%a,%a,%a) a=(%a,%a,%a) b=(%a,%a,%a) r=%a result=[%a,%a]\n", c.p.x, c.p.y, c.p.z,
                    c.a.x, c.a.y, c.a.z, c.b.x, c.b.y, c.b.z, radius, r.lo(), r.hi());
      }
    }
    // Width beyond the exact width 2 min(rho, r) ... reported relative to rho + r.
    const double rho = std::sqrt(rho2.to_double());
    const double exact_width = rho >= radius ? 2.0 * radius : rho + radius;
    widths.add((r.hi() - r.lo()) - exact_width, rho + radius);
  }
  widths.print();
  std::printf("[ cases    ] segment_ball_distance_range: %llu cases, %llu violations\n",
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(violations));
  EXPECT_EQ(violations, 0u);
}

TEST(BallDistanceProperty, InvalidRadiusOrNonFiniteInputGivesTheUninformativeRange) {
  const Segment3 s{{0, 0, 0}, {1, 0, 0}};
  const Interval neg = segment_ball_distance_range(s, {{0, 1, 0}, -1.0});
  EXPECT_EQ(neg.lo(), 0.0);
  EXPECT_EQ(neg.hi(), oracle::kInf);
  const Interval nan_centre = segment_ball_distance_range(s, {{std::nan(""), 1, 0}, 1.0});
  EXPECT_EQ(nan_centre.lo(), 0.0);
  EXPECT_EQ(nan_centre.hi(), oracle::kInf);
}

// Polylines of 2..21 vertices built from the hostile segment families (each leg starts where the
// previous ended); 10^6 legs in all. Oracle: the exact minimum over legs of rho^2.
TEST(BallDistanceProperty, PolylineBatchEntryPointsEncloseTheExactMinimumOverLegs) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("polyline_ball_distance_range"));
  oracle::ExactSegmentDistance exact;
  oracle::Rational rho2, best;
  std::uint64_t violations = 0, legs = 0, polylines = 0;
  const std::uint64_t n = testing::scaled_cases(kCases);
  std::vector<Vec3> v;
  std::vector<Ball> balls(3);
  std::vector<Interval> out(3);
  while (legs < n) {
    const oracle::SegmentCase c = oracle::hostile_segment_case(rs);
    v.assign({c.a, c.b});
    const std::size_t extra = rs.uniform_index(20);
    for (std::size_t k = 0; k < extra; ++k) {
      // Next vertex: a step of the same family's scale from the last one (or a hostile jump).
      const Vec3 step = (rs.next_u64() & 7u) == 0 ? oracle::hostile_vec(rs) : (c.b - c.a);
      v.push_back(v.back() + rs.uniform(-1.5, 1.5) * step);
    }
    if ((rs.next_u64() & 15u) == 0) v.resize(1);  // a single vertex is a point
    for (auto& ball : balls) ball = {(rs.next_u64() & 1u) != 0 ? c.p : oracle::hostile_vec(rs), hostile_radius(rs)};
    polyline_balls_distance_ranges(guard, v, balls, out);
    ++polylines;
    for (std::size_t bi = 0; bi < balls.size(); ++bi) {
      const Vec3& centre = balls[bi].centre;
      exact.squared(centre, v[0], v.size() > 1 ? v[1] : v[0], best);
      for (std::size_t k = 1; k + 1 < v.size(); ++k) {
        exact.squared(centre, v[k], v[k + 1], rho2);
        if (mpq_cmp(rho2.get(), best.get()) < 0) mpq_set(best.get(), rho2.get());
      }
      legs += v.size() > 1 ? v.size() - 1 : 1;
      const Interval point_range = polyline_point_distance(guard, v, centre);
      const Interval ball_range = polyline_ball_distance_range(guard, v, balls[bi]);
      const bool ok = oracle::encloses_sqrt(point_range, best) &&
                      oracle::encloses_ball_range(ball_range, best, balls[bi].radius_m) && out[bi] == ball_range;
      if (!ok && violations++ < 5) {
        std::printf("VIOLATION polyline of %zu vertices, ball %zu: point range [%a,%a] ball range [%a,%a]\n", v.size(),
                    bi, point_range.lo(), point_range.hi(), ball_range.lo(), ball_range.hi());
      }
    }
  }
  std::printf("[ cases    ] polyline batch: %llu polylines, %llu legs x balls, %llu violations\n",
              static_cast<unsigned long long>(polylines), static_cast<unsigned long long>(legs),
              static_cast<unsigned long long>(violations));
  EXPECT_EQ(violations, 0u);
}

TEST(BallDistanceProperty, EmptyPolylineHasNoPointsAndIsInfinitelyFar) {
  const std::vector<Vec3> none;
  const Interval r = polyline_ball_distance_range(none, {{0, 0, 0}, 1.0});
  EXPECT_EQ(r.lo(), oracle::kInf);
  EXPECT_EQ(r.hi(), oracle::kInf);
}

}  // namespace
}  // namespace auvplan
