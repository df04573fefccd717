// Known answers of the distance bounds (hand-computed from 3-4-5 and 5-12-13 right triangles) and
// the documented edge behaviour: which path answers, degenerate and empty inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Encloses `exact` and is at most `tolerance` wide.
void expect_tight(const Interval& r, double exact, double tolerance) {
  EXPECT_LE(r.lo(), exact);
  EXPECT_GE(r.hi(), exact);
  EXPECT_LE(r.hi() - r.lo(), tolerance);
}

TEST(DistanceBounds, InteriorNearestPointGivesThePerpendicularDistance) {
  // p = (0, 3, 4) above the middle of the x axis segment: distance sqrt(9 + 16) = 5.
  expect_tight(point_segment_distance({0, 3, 4}, {{-1, 0, 0}, {1, 0, 0}}), 5.0, 1e-13);
}

TEST(DistanceBounds, NearestPointBeyondAnEndIsThatEnd) {
  // Beyond b = (1, 0, 0): p - b = (5, 12, 0), distance 13; before a = (-1, 0, 0): (-3, 0, 4) -> 5.
  expect_tight(point_segment_distance({6, 12, 0}, {{-1, 0, 0}, {1, 0, 0}}), 13.0, 1e-13);
  expect_tight(point_segment_distance({-4, 0, 4}, {{-1, 0, 0}, {1, 0, 0}}), 5.0, 1e-13);
}

TEST(DistanceBounds, UtmSizedCoordinatesKeepMillimetreFreeAccuracy) {
  // The same 3-4-5 geometry shifted to x = 5e5 m, y = 4e6 m (all values exact doubles).
  const Segment3 s{{499999.0, 4000000.0, -100.0}, {500001.0, 4000000.0, -100.0}};
  expect_tight(point_segment_distance({500000.0, 4000003.0, -96.0}, s), 5.0, 1e-9);
}

TEST(DistanceBounds, DegenerateSegmentIsItsPoint) {
  expect_tight(point_segment_distance({3, 4, 0}, {{0, 0, 0}, {0, 0, 0}}), 5.0, 1e-13);
}

TEST(DistanceBounds, FastPathDeclinesOnThePerpendicularPlaneAndTheResultStillEncloses) {
  const FpEnvironmentGuard guard;
  // D.E = 0 exactly: the nearest point is a, and the fast path cannot decide the sign.
  const Segment3 s{{0, 0, 0}, {2, 0, 0}};
  const Vec3 p{0, 3, 4};
  EXPECT_FALSE(point_segment_distance_fast_path(guard, p, s).has_value());
  expect_tight(point_segment_distance(guard, p, s), 5.0, 1e-13);
  expect_tight(point_segment_distance_interval_path(guard, p, s), 5.0, 1e-13);
  // Away from the plane it answers.
  EXPECT_TRUE(point_segment_distance_fast_path(guard, {1, 3, 4}, s).has_value());
}

TEST(DistanceBounds, FastPathDeclinesSegmentsShorterThanTwoToTheMinus50Metres) {
  const FpEnvironmentGuard guard;
  const Segment3 s{{0, 0, 0}, {0x1p-60, 0, 0}};
  EXPECT_FALSE(point_segment_distance_fast_path(guard, {0, 3, 4}, s).has_value());
  expect_tight(point_segment_distance(guard, {0, 3, 4}, s), 5.0, 1e-13);
}

TEST(DistanceBounds, SegmentBallRangeIsNearestAndFarthestPossibleDistance) {
  // rho = 5, r = 2: [3, 7]; r = 6 > rho: nearest 0, farthest 11.
  const Segment3 s{{-1, 0, 0}, {1, 0, 0}};
  const Interval r2 = segment_ball_distance_range(s, {{0, 3, 4}, 2.0});
  EXPECT_LE(r2.lo(), 3.0);
  EXPECT_GE(r2.lo(), 3.0 - 1e-13);
  EXPECT_GE(r2.hi(), 7.0);
  EXPECT_LE(r2.hi(), 7.0 + 1e-13);
  const Interval r6 = segment_ball_distance_range(s, {{0, 3, 4}, 6.0});
  EXPECT_EQ(r6.lo(), 0.0);
  EXPECT_GE(r6.hi(), 11.0);
}

TEST(DistanceBounds, PolylineDistanceIsTheMinimumOverLegs) {
  // Legs along x then up y; the point (5, 3, 4) is nearest to the second leg's start (4, 0, 0)
  // region: first leg (0,0,0)-(4,0,0) gives |(1,3,4)| = sqrt(26); second leg (4,0,0)-(4,10,0)
  // gives |(1, 0, 4)| = sqrt(17).
  const std::vector<Vec3> route{{0, 0, 0}, {4, 0, 0}, {4, 10, 0}};
  expect_tight(polyline_point_distance(route, {5, 3, 4}), std::sqrt(17.0), 1e-13);
  const Interval ball = polyline_ball_distance_range(route, {{5, 3, 4}, 1.0});
  EXPECT_LE(ball.lo(), std::sqrt(17.0) - 1.0);
  EXPECT_GE(ball.hi(), std::sqrt(17.0) + 1.0);
  const FpEnvironmentGuard guard;
  const std::vector<Ball> balls{{{5, 3, 4}, 1.0}, {{0, -5, 0}, 2.0}};
  std::vector<Interval> out(2);
  polyline_balls_distance_ranges(guard, route, balls, out);
  EXPECT_EQ(out[0], ball);
  // Nearest vertex (0,0,0) at 5, radius 2: [3, 7].
  EXPECT_LE(out[1].lo(), 3.0);
  EXPECT_GE(out[1].lo(), 3.0 - 1e-13);
  EXPECT_GE(out[1].hi(), 7.0);
  EXPECT_LE(out[1].hi(), 7.0 + 1e-13);
}

TEST(DistanceBounds, SingleVertexPolylineIsAPointAndEmptyIsInfinitelyFar) {
  const std::vector<Vec3> one{{0, 0, 0}};
  expect_tight(polyline_point_distance(one, {3, 4, 0}), 5.0, 1e-13);
  const std::vector<Vec3> none;
  EXPECT_EQ(polyline_point_distance(none, {3, 4, 0}).lo(), kInf);
}

TEST(DistanceBounds, NonFiniteInputGivesTheUninformativeRange) {
  const Interval r = point_segment_distance({std::nan(""), 0, 0}, {{0, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(r.lo(), 0.0);
  EXPECT_EQ(r.hi(), kInf);
  const Interval inf = point_segment_distance({kInf, 0, 0}, {{0, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(inf.lo(), 0.0);
  EXPECT_EQ(inf.hi(), kInf);
}

}  // namespace
}  // namespace auvplan
