// The cubic B-spline value type and the facts of docs/design/algorithms.md#sec-4 and section 10.6:
// validation errors, the clamped uniform knots, end-point interpolation, partition of unity,
// de Boor = Cox-de Boor, the straight first and last spans, convex hull containment, the
// derivative-based bounds (speed, pitch, curvature) on known curves.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/bspline_enclosure.hpp"
#include "support/bspline_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using testing::box_contains_exact;
using testing::cox_de_boor_basis;
using testing::exact;
using testing::ExactSpline;
using testing::ExactVec3;
using testing::exact_jet;

const Vec3 kStart{1000.0, 2000.0, -50.0};
const Vec3 kEnd{41000.0, 37000.0, -400.0};
const std::vector<Vec3> kFree{{9000.0, 3000.0, -200.0}, {15000.0, 20000.0, -1200.0},
                              {30000.0, 18000.0, -800.0}, {36000.0, 30000.0, -300.0}};

CubicBSpline default_route() { return route_spline(kStart, kFree, kEnd).value(); }

ExactVec3 cox_de_boor_point(const ExactSpline& spline, const mpq_class& u) {
  const auto basis = cox_de_boor_basis(spline.knots, spline.points.size(), u);
  ExactVec3 c;
  for (std::size_t i = 0; i < basis.size(); ++i) {
    c.x += basis[i] * spline.points[i].x;
    c.y += basis[i] * spline.points[i].y;
    c.z += basis[i] * spline.points[i].z;
  }
  return c;
}

// ---- construction and validation -----------------------------------------------------------------

TEST(BSpline, ClampedUniformKnotsForTenControlPointsAreSevenths) {
  // docs/design/algorithms.md#sec-4: U = [0,0,0,0, 1/7, ..., 6/7, 1,1,1,1]. The expected j / 7.0 is the
  // round-to-nearest value whatever mode the test runs in (hostile-FP runs round upward).
  const FpEnvironmentGuard fixture_guard;
  const auto knots = clamped_uniform_knots(10).value();
  ASSERT_EQ(knots.size(), 14U);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(knots[static_cast<std::size_t>(i)], 0.0);
  for (int j = 1; j <= 6; ++j) EXPECT_EQ(knots[static_cast<std::size_t>(3 + j)], j / 7.0);
  for (std::size_t i = 10; i < 14; ++i) EXPECT_EQ(knots[i], 1.0);
  const CubicBSpline spline = default_route();
  EXPECT_EQ(spline.control_points().size(), 10U);
  EXPECT_EQ(spline.span_count(), 7U);
  EXPECT_EQ(spline.u_min(), 0.0);
  EXPECT_EQ(spline.u_max(), 1.0);
}

TEST(BSpline, ConfigurableFreePointCountGivesNMinusTwoSpans) {
  for (std::size_t free = 1; free <= 12; ++free) {
    std::vector<Vec3> points(free, Vec3{1.0, 2.0, 3.0});
    const CubicBSpline spline = route_spline(kStart, points, kEnd).value();
    EXPECT_EQ(spline.span_count(), free + 3);
  }
  // 4 control points: one Bezier span.
  EXPECT_EQ(clamped_uniform_knots(4).value(), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
}

TEST(BSpline, TooFewControlPointsIsAnError) {
  EXPECT_EQ(clamped_uniform_knots(3).error().code, ErrorCode::invalid_argument);
  const auto result = CubicBSpline::clamped_uniform({kStart, kEnd, kEnd});
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(result.error().field, "control_points");
  EXPECT_EQ(route_spline(kStart, {}, kEnd).error().code, ErrorCode::invalid_argument);
}

TEST(BSpline, NonFiniteOrHugeControlPointIsAnErrorNamingIt) {
  std::vector<Vec3> points(10, kStart);
  points[4].y = std::numeric_limits<double>::quiet_NaN();
  auto result = CubicBSpline::clamped_uniform(points);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::non_finite_input);
  EXPECT_EQ(result.error().field, "control_points[4]");
  points[4].y = std::numeric_limits<double>::infinity();
  EXPECT_EQ(CubicBSpline::clamped_uniform(points).error().code, ErrorCode::non_finite_input);
  points[4].y = 2e7;
  EXPECT_EQ(CubicBSpline::clamped_uniform(points).error().code, ErrorCode::out_of_domain);
}

TEST(BSpline, WrongKnotVectorsAreErrors) {
  const std::vector<Vec3> points(6, kStart);
  // Wrong length.
  EXPECT_EQ(CubicBSpline::create(points, {0, 0, 0, 0, 1, 1, 1, 1}).error().field, "knots");
  // Decreasing.
  auto r = CubicBSpline::create(points, {0, 0, 0, 0, 0.6, 0.4, 1, 1, 1, 1});
  EXPECT_EQ(r.error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(r.error().field, "knots[5]");
  // NaN knot.
  EXPECT_EQ(CubicBSpline::create(points, {0, 0, 0, 0, std::nan(""), 0.5, 1, 1, 1, 1}).error().code,
            ErrorCode::non_finite_input);
  // Not clamped at the start or the end.
  EXPECT_EQ(CubicBSpline::create(points, {0, 0, 0, 0.1, 0.3, 0.6, 1, 1, 1, 1}).error().code,
            ErrorCode::invalid_argument);
  EXPECT_EQ(CubicBSpline::create(points, {0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 2}).error().code,
            ErrorCode::invalid_argument);
  // End multiplicity above 4.
  EXPECT_EQ(CubicBSpline::create(points, {0, 0, 0, 0, 0, 0.6, 1, 1, 1, 1}).error().code,
            ErrorCode::invalid_argument);
  // Interior multiplicity 4 (the curve would break apart).
  const std::vector<Vec3> eight(8, kStart);
  EXPECT_EQ(CubicBSpline::create(eight, {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1}).error().code,
            ErrorCode::invalid_argument);
  // Multiplicity 3 is allowed, and general domains too.
  EXPECT_TRUE(CubicBSpline::create(eight, {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.7, 1, 1, 1, 1}).has_value());
  EXPECT_TRUE(CubicBSpline::create(points, {3, 3, 3, 3, 5, 8, 10, 10, 10, 10}).has_value());
}

TEST(BSpline, ParameterOutsideTheDomainIsAnError) {
  const CubicBSpline spline = default_route();
  EXPECT_EQ(evaluate_enclosure(spline, -0.1).error().code, ErrorCode::out_of_domain);
  EXPECT_EQ(evaluate_enclosure(spline, 1.5).error().code, ErrorCode::out_of_domain);
  EXPECT_EQ(evaluate_enclosure(spline, std::nan("")).error().code, ErrorCode::non_finite_input);
  EXPECT_EQ(evaluate_enclosure(spline, 0.5, 3).error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(span_bezier(spline, 7).error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(span_bezier(spline, 0, 0.1, 0.2).error().code, ErrorCode::invalid_argument);  // beyond 1/7
  EXPECT_EQ(span_enclosures(spline, 0, kMaxSubdivisionDepth + 1).error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(range_enclosure(spline, 0.6, 0.5).error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(range_enclosure(spline, -0.5, 0.5).error().code, ErrorCode::out_of_domain);
  EXPECT_EQ(range_enclosure(spline, 0.5, std::nan("")).error().code, ErrorCode::non_finite_input);
  EXPECT_TRUE(box_contains(range_enclosure(spline, 0.0, 0.0).value(), kStart));
  EXPECT_TRUE(box_contains(range_enclosure(spline, 1.0, 1.0).value(), kEnd));
  const FpEnvironmentGuard guard;
  const CurvePiece piece = span_bezier(guard, spline, 0).value().curve;
  EXPECT_EQ(split(guard, piece, piece.u_lo).error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(split(guard, piece, piece.u_hi).error().code, ErrorCode::invalid_argument);
}

TEST(BSpline, FindSpanUsesHalfOpenSpansAndClosesTheLast) {
  const FpEnvironmentGuard fixture_guard;  // 1.0 / 7.0 below must be the knot's round-to-nearest value
  const CubicBSpline spline = default_route();
  EXPECT_EQ(spline.find_span(0.0).value(), 0U);
  EXPECT_EQ(spline.find_span(1.0 / 7.0).value(), 1U);
  EXPECT_EQ(spline.find_span(std::nextafter(1.0 / 7.0, 0.0)).value(), 0U);
  EXPECT_EQ(spline.find_span(1.0).value(), 6U);
  // Repeated interior knots: the empty spans are skipped.
  const std::vector<Vec3> eight(8, kStart);
  const auto multi = CubicBSpline::create(eight, {0, 0, 0, 0, 0.5, 0.5, 0.5, 0.7, 1, 1, 1, 1}).value();
  EXPECT_EQ(multi.span_count(), 3U);
  EXPECT_EQ(multi.span_u_lo(1), 0.5);
  EXPECT_EQ(multi.find_span(0.5).value(), 1U);
}

TEST(BSpline, SelfGuardedOverloadsGiveTheSameBoxesAsTheGuardedOnes) {
  const CubicBSpline spline = default_route();
  const FpEnvironmentGuard guard;
  const SpanBezier b = span_bezier(guard, spline, 2).value();
  const double middle = 0.5 * (b.curve.u_lo + b.curve.u_hi);
  const auto same = [](const IntervalVec3& p, const IntervalVec3& q) { return box_contains(p, q) && box_contains(q, p); };
  EXPECT_TRUE(same(hull_box(split(b.curve, middle).value().first), hull_box(split(guard, b.curve, middle).value().first)));
  EXPECT_TRUE(same(hull_box(split_midpoint(b.first_derivative).value().second),
                   hull_box(split_midpoint(guard, b.first_derivative).value().second)));
  EXPECT_TRUE(same(hull_box(subdivide(b.second_derivative, 3).value()[5]),
                   hull_box(subdivide(guard, b.second_derivative, 3).value()[5])));
  EXPECT_TRUE(same(hull_box(split(b, middle).value().second.curve), hull_box(split(guard, b, middle).value().second.curve)));
  EXPECT_TRUE(same(hull_box(split_midpoint(b).value().first.curve), hull_box(split_midpoint(guard, b).value().first.curve)));
  EXPECT_EQ(subdivide(b, 2).value().size(), 4U);
  EXPECT_EQ(span_length_enclosure(spline, 2, 3).value(), span_length_enclosure(guard, spline, 2, 3).value());
  EXPECT_EQ(length_enclosure(b.curve), length_enclosure(guard, b.curve));
  EXPECT_EQ(speed_enclosure(b.first_derivative), speed_enclosure(guard, b.first_derivative));
  EXPECT_EQ(pitch_enclosure_rad(b.first_derivative), pitch_enclosure_rad(guard, b.first_derivative));
  EXPECT_EQ(curvature_enclosure(b.first_derivative, b.second_derivative),
            curvature_enclosure(guard, b.first_derivative, b.second_derivative));
}

// ---- facts of docs/design/algorithms.md#sec-4 ------------------------------------------------------------

TEST(BSpline, EndPointsAreInterpolated) {
  const CubicBSpline spline = default_route();
  EXPECT_TRUE(box_contains(evaluate_enclosure(spline, 0.0).value(), kStart));
  EXPECT_TRUE(box_contains(evaluate_enclosure(spline, 1.0).value(), kEnd));
  const Vec3 s = evaluate_plain(spline, 0.0);
  const Vec3 e = evaluate_plain(spline, 1.0);
  EXPECT_EQ(s, kStart);
  EXPECT_EQ(e, kEnd);
  // The Bezier extraction agrees: the first and last control boxes hold S and E, and C'(0) = 0.
  const auto beziers = all_span_beziers(spline);
  EXPECT_TRUE(box_contains(beziers.front().curve.control[0], kStart));
  EXPECT_TRUE(box_contains(beziers.back().curve.control[3], kEnd));
  EXPECT_TRUE(box_contains(beziers.front().first_derivative.control[0], Vec3{}));
  EXPECT_TRUE(box_contains(beziers.back().first_derivative.control[2], Vec3{}));
}

TEST(BSpline, BasisIsAPartitionOfUnityExactly) {
  const std::uint64_t seed = testing::test_seed("BSpline.PartitionOfUnity");
  RandomStream rng(seed);
  const ExactSpline exact_spline(default_route());
  for (int k = 0; k < 500; ++k) {
    const mpq_class u = k == 0 ? mpq_class(1) : testing::rational(static_cast<long>(rng.uniform_index(100000)), 99999L);
    const auto basis = cox_de_boor_basis(exact_spline.knots, exact_spline.points.size(), u);
    mpq_class sum = 0;
    for (const auto& b : basis) {
      EXPECT_GE(sgn(b), 0);
      sum += b;
    }
    EXPECT_EQ(sum, 1) << "u = " << u.get_str();
  }
}

TEST(BSpline, DeBoorEqualsCoxDeBoor) {
  // The exact Cox-de Boor sum (full recursion, half-open rule) against (a) the rigorous interval
  // de Boor box, which must contain it, and (b) plain double de Boor, within rounding.
  const std::uint64_t seed = testing::test_seed("BSpline.DeBoorEqualsCoxDeBoor");
  RandomStream rng(seed);
  for (int c = 0; c < 200; ++c) {
    std::vector<Vec3> free(1 + rng.uniform_index(6));
    for (auto& f : free) f = {rng.uniform(-1e5, 1e5), rng.uniform(-1e5, 1e5), rng.uniform(-5000.0, 0.0)};
    const CubicBSpline spline = route_spline(kStart, free, kEnd).value();
    const ExactSpline exact_spline(spline);
    for (int k = 0; k <= 20; ++k) {
      const double u = k == 20 ? 1.0 : rng.uniform01();
      const ExactVec3 oracle = cox_de_boor_point(exact_spline, mpq_class(u));
      EXPECT_TRUE(box_contains_exact(evaluate_enclosure(spline, u).value(), oracle)) << "u = " << u;
      const Vec3 plain = evaluate_plain(spline, u);
      EXPECT_NEAR(plain.x, oracle.x.get_d(), 1e-9);
      EXPECT_NEAR(plain.y, oracle.y.get_d(), 1e-9);
      EXPECT_NEAR(plain.z, oracle.z.get_d(), 1e-9);
      // The span-restricted oracle used by the property tests is the same polynomial.
      const auto jet = exact_jet(exact_spline, spline.span_knot_index(spline.find_span(u).value()), mpq_class(u));
      EXPECT_EQ(jet.value.x, oracle.x);
      EXPECT_EQ(jet.value.y, oracle.y);
      EXPECT_EQ(jet.value.z, oracle.z);
    }
  }
}

TEST(BSpline, FirstSpanIsStraightFromStartTowardsF1AndLastTowardsEnd) {
  // docs/design/algorithms.md#sec-4: on the first span C(u) = S + N_{3,3}(u) (F1 - S), reaching
  // S + (F1 - S)/6 at u = 1/7 (exactly 1/6 for exact sevenths; the double knot 1/7 moves it by
  // about 1e-17 relative).
  const CubicBSpline spline = default_route();
  const ExactSpline exact_spline(spline);
  const ExactVec3 s = exact(kStart);
  const ExactVec3 f1 = exact(kFree[0]);
  const ExactVec3 f4 = exact(kFree[3]);
  const ExactVec3 e = exact(kEnd);
  for (int k = 0; k <= 64; ++k) {
    const mpq_class u_first = mpq_class(spline.span_u_hi(0)) * testing::rational(k, 64);
    const auto a = exact_jet(exact_spline, spline.span_knot_index(0), u_first).value;
    // cross(C - S, F1 - S) == 0 exactly.
    const mpq_class dx = a.x - s.x, dy = a.y - s.y, dz = a.z - s.z;
    const mpq_class fx = f1.x - s.x, fy = f1.y - s.y, fz = f1.z - s.z;
    EXPECT_EQ(dy * fz - dz * fy, 0);
    EXPECT_EQ(dz * fx - dx * fz, 0);
    EXPECT_EQ(dx * fy - dy * fx, 0);
    const mpq_class u_last = mpq_class(spline.span_u_lo(6)) + (1 - mpq_class(spline.span_u_lo(6))) * testing::rational(k, 64);
    const auto b = exact_jet(exact_spline, spline.span_knot_index(6), u_last).value;
    const mpq_class ex = b.x - e.x, ey = b.y - e.y, ez = b.z - e.z;
    const mpq_class gx = f4.x - e.x, gy = f4.y - e.y, gz = f4.z - e.z;
    EXPECT_EQ(ey * gz - ez * gy, 0);
    EXPECT_EQ(ez * gx - ex * gz, 0);
    EXPECT_EQ(ex * gy - ey * gx, 0);
  }
  const IntervalVec3 at_knot = evaluate_enclosure(spline, 1.0 / 7.0).value();
  const Vec3 sixth = kStart + (1.0 / 6.0) * (kFree[0] - kStart);
  EXPECT_NEAR(at_knot.x.midpoint(), sixth.x, 1e-9);
  EXPECT_NEAR(at_knot.y.midpoint(), sixth.y, 1e-9);
  EXPECT_NEAR(at_knot.z.midpoint(), sixth.z, 1e-9);
  // The first span's box is thin across the S -> F1 line: its Bezier points lie on it.
  const CurvePiece first = span_bezier(spline, 0).value().curve;
  for (const auto& box : first.control) {
    EXPECT_LT(max_width(box), 1e-9);
  }
}

TEST(BSpline, CurveLiesInTheConvexHullOfItsControlPointsBox) {
  const CubicBSpline spline = default_route();
  IntervalVec3 control_box = to_interval(spline.control_points()[0]);
  for (const Vec3& p : spline.control_points()) control_box = hull(control_box, to_interval(p));
  for (std::size_t span = 0; span < spline.span_count(); ++span) {
    const IntervalVec3 box = hull_box(span_bezier(spline, span).value().curve);
    // Up to rounding, every span box lies in the box of all control points.
    EXPECT_GE(box.x.lo(), control_box.x.lo() - 1e-9);
    EXPECT_LE(box.x.hi(), control_box.x.hi() + 1e-9);
    EXPECT_GE(box.z.lo(), control_box.z.lo() - 1e-9);
    EXPECT_LE(box.z.hi(), control_box.z.hi() + 1e-9);
  }
}

TEST(BSpline, CoincidentControlPointsAtUtmOffsetGiveBoxesNearTheRoundingFloor) {
  // All control points equal: the exact curve is the point itself. The boxes then show the pure
  // rounding width of the method at 1e6 m (about 4 ulp of 1e6 = 5e-10 m).
  const Vec3 p{612345.678, 1000000.125, -1234.5};
  const CubicBSpline spline = route_spline(p, {p, p, p, p}, p).value();
  const FpEnvironmentGuard guard;
  for (std::size_t span = 0; span < spline.span_count(); ++span) {
    const auto pieces = subdivide(guard, span_bezier(guard, spline, span).value().curve, 6).value();
    for (const auto& piece : pieces) {
      const IntervalVec3 box = hull_box(piece);
      EXPECT_TRUE(box_contains(box, p));
      EXPECT_LT(max_width(box), 2e-9);
    }
  }
  const Interval length = curve_length_enclosure(guard, spline, 4).value();
  EXPECT_EQ(length.lo(), 0.0);
  EXPECT_LT(length.hi(), 1e-5);
}

// ---- derivative-based bounds on known curves ------------------------------------------------------

TEST(BSpline, StraightLineHasExactLengthSpeedAndZeroCurvatureInsideItsBounds) {
  // Control points evenly spaced on a line with uniform knots on a single Bezier span: the curve
  // is the line traversed at constant speed |E - S| (a degree-elevated linear Bezier).
  const Vec3 s{0.0, 0.0, -100.0};
  const Vec3 e{3000.0, 4000.0, -100.0};  // length 5000 m
  std::vector<Vec3> points;
  for (int k = 0; k <= 3; ++k) points.push_back(s + (k / 3.0) * (e - s));
  const CubicBSpline line = CubicBSpline::clamped_uniform(points).value();
  const FpEnvironmentGuard guard;
  const SpanBezier b = span_bezier(guard, line, 0).value();
  const Interval length = curve_length_enclosure(guard, line, 0).value();
  EXPECT_TRUE(length.contains(5000.0));
  EXPECT_LT(length.width(), 1e-9);
  const Interval speed = speed_enclosure(b.first_derivative);
  EXPECT_TRUE(speed.contains(5000.0));
  EXPECT_LT(speed.width(), 1e-8);
  const Interval pitch = pitch_enclosure_rad(b.first_derivative);
  EXPECT_TRUE(pitch.contains(0.0));
  EXPECT_LT(pitch.width(), 1e-12);
  const Interval curvature = curvature_enclosure(b.first_derivative, b.second_derivative);
  EXPECT_TRUE(curvature.contains(0.0));
  EXPECT_LT(curvature.hi(), 1e-12);
}

TEST(BSpline, ClimbingLineHasItsPitchInsideTheBound) {
  const Vec3 s{0.0, 0.0, -1000.0};
  const Vec3 e{1000.0, 0.0, 0.0};  // climbs at 45 degrees
  std::vector<Vec3> points;
  for (int k = 0; k <= 3; ++k) points.push_back(s + (k / 3.0) * (e - s));
  const CubicBSpline line = CubicBSpline::clamped_uniform(points).value();
  const SpanBezier b = span_bezier(line, 0).value();
  const Interval pitch = pitch_enclosure_rad(b.first_derivative);
  EXPECT_TRUE(pitch.contains(std::atan(1.0)));
  EXPECT_LT(pitch.width(), 1e-9);
}

TEST(BSpline, CurvatureBoundContainsTheExactCurvatureOfACircleLikeArc) {
  // A cubic approximating a quarter circle of radius 1000 m (Bezier handles 0.5523 R): its
  // curvature is 1/1000 within 3 percent everywhere; the bound from subdivided derivative pieces
  // contains the sampled curvature and tightens towards it.
  const double r = 1000.0;
  const double h = 0.5522847498 * r;
  const CubicBSpline arc =
      CubicBSpline::clamped_uniform({{r, 0.0, -50.0}, {r, h, -50.0}, {h, r, -50.0}, {0.0, r, -50.0}}).value();
  const FpEnvironmentGuard guard;
  const SpanBezier b = span_bezier(guard, arc, 0).value();
  const auto firsts = subdivide(guard, b.first_derivative, 4).value();
  const auto seconds = subdivide(guard, b.second_derivative, 4).value();
  double widest = 0.0;
  for (std::size_t i = 0; i < firsts.size(); ++i) {
    const Interval kappa = curvature_enclosure(firsts[i], seconds[i]);
    for (int k = 0; k <= 8; ++k) {
      const double u = firsts[i].u_lo + (firsts[i].u_hi - firsts[i].u_lo) * k / 8.0;
      const IntervalVec3 d1 = evaluate_enclosure(guard, arc, u, 1).value();
      const IntervalVec3 d2 = evaluate_enclosure(guard, arc, u, 2).value();
      const double vx = d1.x.midpoint(), vy = d1.y.midpoint();
      const double ax = d2.x.midpoint(), ay = d2.y.midpoint();
      const double sampled = std::fabs(vx * ay - vy * ax) / std::pow(std::hypot(vx, vy), 3.0);
      EXPECT_GE(sampled, kappa.lo() * (1.0 - 1e-12));
      EXPECT_LE(sampled, kappa.hi() * (1.0 + 1e-12));
      EXPECT_NEAR(sampled, 1.0 / r, 0.03 / r);
    }
    widest = std::max(widest, kappa.width());
  }
  EXPECT_LT(widest, 0.5 / r);  // depth 4 pins the turning radius within a factor of about 2
}

TEST(BSpline, ClampedEndsHaveZeroVelocityAndUnboundedCurvature) {
  const CubicBSpline spline = default_route();
  const SpanBezier first = span_bezier(spline, 0).value();
  EXPECT_EQ(speed_enclosure(first.first_derivative).lo(), 0.0);
  EXPECT_EQ(curvature_enclosure(first.first_derivative, first.second_derivative).hi(),
            std::numeric_limits<double>::infinity());
  // C'(0) and C'(1) are carried as exactly zero Bezier points.
  const SpanBezier last = span_bezier(spline, spline.span_count() - 1).value();
  for (const Interval& c : {first.first_derivative.control[0].x, first.first_derivative.control[0].y,
                            first.first_derivative.control[0].z, last.first_derivative.control[2].x,
                            last.first_derivative.control[2].y, last.first_derivative.control[2].z}) {
    EXPECT_EQ(c.lo(), 0.0);
    EXPECT_EQ(c.hi(), 0.0);
  }
}

TEST(BSpline, PitchOfTheClampedEndSpansIsThatOfTheirStraightDirection) {
  // The first span runs straight from S towards F1 and the last from F4 into E (docs/design/algorithms.md
  // section 4), so their pitch is that of F1 - S and E - F4, although C' vanishes at the ends.
  const CubicBSpline spline = default_route();
  const FpEnvironmentGuard guard;
  const auto pitch_of = [](const Vec3& d) { return std::atan2(d.z, std::hypot(d.x, d.y)); };
  const double first_pitch = pitch_of(kFree[0] - kStart);
  const double last_pitch = pitch_of(kEnd - kFree[3]);
  const SpanBezier first = span_bezier(guard, spline, 0).value();
  const SpanBezier last = span_bezier(guard, spline, spline.span_count() - 1).value();
  for (unsigned depth = 0; depth <= 4; ++depth) {
    const auto first_pieces = subdivide(guard, first.first_derivative, depth).value();
    const auto last_pieces = subdivide(guard, last.first_derivative, depth).value();
    const Interval p0 = pitch_enclosure_rad(first_pieces.front());
    const Interval p1 = pitch_enclosure_rad(last_pieces.back());
    EXPECT_NEAR(p0.midpoint(), first_pitch, 1e-12) << "depth " << depth;
    EXPECT_LT(p0.width(), 1e-9) << "depth " << depth;
    EXPECT_NEAR(p1.midpoint(), last_pitch, 1e-12) << "depth " << depth;
    EXPECT_LT(p1.width(), 1e-9) << "depth " << depth;
  }
  // A piece whose derivative boxes are all exactly zero: the pitch is undefined, the whole range.
  const Vec3 p{10.0, 20.0, -30.0};
  const CubicBSpline still = route_spline(p, {p}, p).value();
  const Interval undefined = pitch_enclosure_rad(span_bezier(guard, still, 0).value().first_derivative);
  EXPECT_LE(undefined.lo(), -1.5707963267948966);
  EXPECT_GE(undefined.hi(), 1.5707963267948966);
}

}  // namespace
}  // namespace auvplan
