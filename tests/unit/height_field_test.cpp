// HeightField: input validation, known answers, verdicts and degenerate segments.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/geometry/height_field.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

namespace auvplan {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

HeightField flat(double elevation_m, std::size_t n = 11, double spacing_m = 10.0, double origin_m = 0.0) {
  return HeightField::create(origin_m, origin_m, spacing_m, spacing_m, n, n,
                             std::vector<double>(n * n, elevation_m))
      .value();
}

// Flat at -100 m with one spike node at (5, 5) rising to -50 m (grid 11 x 11, spacing 10 m).
HeightField spiked() {
  std::vector<double> z(121, -100.0);
  z[5 * 11 + 5] = -50.0;
  return HeightField::create(0.0, 0.0, 10.0, 10.0, 11, 11, std::move(z)).value();
}

void expect_error(const Expected<HeightField>& r, ErrorCode code, const std::string& field) {
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, code) << r.error().describe();
  EXPECT_EQ(r.error().field, field) << r.error().describe();
  EXPECT_EQ(r.error().source, "HeightField::create");
  EXPECT_FALSE(r.error().message.empty());
}

// ---- create --------------------------------------------------------------------------------------

TEST(HeightFieldCreate, AcceptsValidGridAndKeepsItsLayout) {
  std::vector<double> z = {1, 2, 3, 4, 5, 6};
  const auto f = HeightField::create(100.0, 200.0, 2.0, 3.0, 3, 2, z);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->node_elevation_m(2, 1), 6.0);
  EXPECT_EQ(f->node_elevation_m(1, 0), 2.0);
  EXPECT_EQ(f->max_x_m(), 104.0);
  EXPECT_EQ(f->max_y_m(), 203.0);
}

TEST(HeightFieldCreate, RejectsTooFewNodesNamingTheAxis) {
  expect_error(HeightField::create(0, 0, 1, 1, 1, 2, {0, 0}), ErrorCode::invalid_argument, "nx");
  expect_error(HeightField::create(0, 0, 1, 1, 2, 0, {}), ErrorCode::invalid_argument, "ny");
}

TEST(HeightFieldCreate, RejectsElevationCountMismatch) {
  expect_error(HeightField::create(0, 0, 1, 1, 2, 2, {0, 0, 0}), ErrorCode::invalid_argument, "elevation_m");
}

TEST(HeightFieldCreate, RejectsNonFiniteOrigin) {
  expect_error(HeightField::create(kNan, 0, 1, 1, 2, 2, {0, 0, 0, 0}), ErrorCode::non_finite_input,
               "origin_x_m");
  expect_error(HeightField::create(0, -kInf, 1, 1, 2, 2, {0, 0, 0, 0}), ErrorCode::non_finite_input,
               "origin_y_m");
}

TEST(HeightFieldCreate, RejectsOriginOutsideInputDomain) {
  expect_error(HeightField::create(2e7, 0, 1, 1, 2, 2, {0, 0, 0, 0}), ErrorCode::out_of_domain, "origin_x_m");
}

TEST(HeightFieldCreate, RejectsNonPositiveOrNonFiniteSpacing) {
  expect_error(HeightField::create(0, 0, 0.0, 1, 2, 2, {0, 0, 0, 0}), ErrorCode::invalid_argument,
               "spacing_x_m");
  expect_error(HeightField::create(0, 0, 1, -1.0, 2, 2, {0, 0, 0, 0}), ErrorCode::invalid_argument,
               "spacing_y_m");
  expect_error(HeightField::create(0, 0, kNan, 1, 2, 2, {0, 0, 0, 0}), ErrorCode::non_finite_input,
               "spacing_x_m");
  expect_error(HeightField::create(0, 0, 1, kInf, 2, 2, {0, 0, 0, 0}), ErrorCode::non_finite_input,
               "spacing_y_m");
}

TEST(HeightFieldCreate, RejectsGridReachingOutsideInputDomain) {
  expect_error(HeightField::create(9e6, 0, 1e6, 1, 3, 2, std::vector<double>(6, 0.0)),
               ErrorCode::out_of_domain, "spacing_x_m");
}

TEST(HeightFieldCreate, RejectsNonFiniteElevationNamingItsIndexAndNode) {
  std::vector<double> z(6, -10.0);
  z[4] = kNan;
  const auto r = HeightField::create(0, 0, 1, 1, 3, 2, z);
  expect_error(r, ErrorCode::non_finite_input, "elevation_m[4]");
  EXPECT_NE(r.error().message.find("i=1, j=1"), std::string::npos) << r.error().message;
}

TEST(HeightFieldCreate, RejectsElevationOutsideInputDomain) {
  std::vector<double> z(4, 0.0);
  z[3] = -2e7;
  expect_error(HeightField::create(0, 0, 1, 1, 2, 2, z), ErrorCode::out_of_domain, "elevation_m[3]");
}

// ---- seabed elevation ------------------------------------------------------------------------------

TEST(HeightFieldElevation, EnclosesNodeAndInterpolatedValues) {
  const HeightField f = spiked();
  const FpEnvironmentGuard guard;
  const auto at_spike = seabed_elevation(guard, f, 50.0, 50.0);
  ASSERT_TRUE(at_spike.has_value());
  EXPECT_TRUE(at_spike->contains(-50.0));
  EXPECT_LT(at_spike->width(), 1e-9);
  // Halfway along the diagonal from the spike node (5,5) to (6,6): -75 m.
  const auto mid = seabed_elevation(guard, f, 55.0, 55.0);
  ASSERT_TRUE(mid.has_value());
  EXPECT_TRUE(mid->contains(-75.0));
}

TEST(HeightFieldElevation, OutsideTheGridIsOutOfDomain) {
  const HeightField f = flat(-10.0);
  const FpEnvironmentGuard guard;
  const auto r = seabed_elevation(guard, f, -1.0, 5.0);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::out_of_domain);
  EXPECT_EQ(r.error().field, "x_m");
}

// ---- vertical clearance ------------------------------------------------------------------------

TEST(HeightFieldClearance, LevelSegmentAboveFlatSeabedHasExactClearance) {
  const HeightField f = flat(-100.0);
  const auto c = vertical_clearance(f, {{3.0, 7.0, -40.0}, {97.0, 61.0, -40.0}});
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->min_clearance_m.contains(60.0));
  EXPECT_LT(c->min_clearance_m.width(), 1e-9);
  EXPECT_EQ(certainly_clear_by(*c, 59.0), Verdict::Proven);
  EXPECT_EQ(certainly_clear_by(*c, 61.0), Verdict::Refuted);
}

TEST(HeightFieldClearance, SegmentDippingUnderSpikeBetweenItsEndsIsRefuted) {
  // Both ends 40 m above the flat seabed; the middle passes 10 m under the spike's summit.
  const HeightField f = spiked();
  const Segment3 s{{1.0, 50.0, -60.0}, {99.0, 50.0, -60.0}};
  const auto c = vertical_clearance(f, s);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->min_clearance_m.contains(-10.0));
  EXPECT_EQ(certainly_clear_by(*c, 0.0), Verdict::Refuted);
  // The minimum sits at the spike, x = 50 m: t = 49/98.
  EXPECT_NEAR(c->parameter_at_minimum, 0.5, 1e-12);
  // End points alone would have said "40 m clear".
  const FpEnvironmentGuard guard;
  EXPECT_GT(-60.0 - seabed_elevation(guard, f, 1.0, 50.0)->hi(), 39.0);
  EXPECT_GT(-60.0 - seabed_elevation(guard, f, 99.0, 50.0)->hi(), 39.0);
}

TEST(HeightFieldClearance, SegmentTouchingANodeExactlyIsNeverRefutedAtMarginZeroNorProvenAbove) {
  // Over the spike summit exactly at its elevation: exact minimum clearance 0.
  const HeightField f = spiked();
  for (const Segment3& s : {Segment3{{1.0, 50.0, -50.0}, {99.0, 50.0, -50.0}},   // along grid line y = 50
                            Segment3{{13.0, 13.0, -50.0}, {87.0, 87.0, -50.0}},  // along the diagonals
                            Segment3{{20.0, 80.0, -50.0}, {80.0, 20.0, -50.0}},  // across the diagonals
                            Segment3{{50.0, 50.0, -50.0}, {50.0, 50.0, -10.0}},  // vertical, from the node up
                            Segment3{{0.0, 0.0, -50.0}, {50.0, 50.0, -50.0}}}) {  // ending on the node
    const auto c = vertical_clearance(f, s);
    ASSERT_TRUE(c.has_value());
    EXPECT_TRUE(c->min_clearance_m.contains(0.0));
    EXPECT_NE(certainly_clear_by(*c, 0.0), Verdict::Refuted);
    EXPECT_NE(certainly_clear_by(*c, 1e-9), Verdict::Proven);
    EXPECT_EQ(certainly_clear_by(*c, -1e-9), Verdict::Proven);
  }
}

TEST(HeightFieldClearance, VerticalSegmentTakesItsLowerEnd) {
  const HeightField f = spiked();
  const auto c = vertical_clearance(f, {{55.0, 55.0, -20.0}, {55.0, 55.0, -70.0}});
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->min_clearance_m.contains(5.0));  // -70 - (-75)
  EXPECT_EQ(c->parameter_at_minimum, 1.0);
  EXPECT_GE(c->cells_crossed, 1u);
}

TEST(HeightFieldClearance, CountsCellsCrossedAlongARow) {
  const HeightField f = flat(-10.0);
  const auto c = vertical_clearance(f, {{1.0, 15.0, 0.0}, {99.0, 15.0, 0.0}});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->cells_crossed, 10u);
}

TEST(HeightFieldClearance, TiltedPlaneAtUtmOffsetsKnownAnswer) {
  // z = -1000 + 0.01 (x - x0) exactly at the nodes (x0 = 600000 m, spacing 100 m): on a plane every
  // triangle agrees, so the clearance is linear and its minimum is at an end.
  const double x0 = 600000.0, y0 = 4500000.0;
  std::vector<double> z(21 * 21);
  for (std::size_t j = 0; j < 21; ++j)
    for (std::size_t i = 0; i < 21; ++i) z[j * 21 + i] = -1000.0 + static_cast<double>(i);
  const auto f = HeightField::create(x0, y0, 100.0, 100.0, 21, 21, z).value();
  const auto c = vertical_clearance(f, {{x0 + 150.0, y0 + 1234.5, -900.0}, {x0 + 1950.0, y0 + 10.0, -900.0}});
  ASSERT_TRUE(c.has_value());
  // Lowest clearance at the high end of the slope: x - x0 = 1950 -> seabed -980.5, clearance 80.5.
  EXPECT_TRUE(c->min_clearance_m.contains(80.5));
  EXPECT_LT(c->min_clearance_m.width(), 1e-8);
}

TEST(HeightFieldClearance, SegmentLeavingTheGridNamesTheCoordinate) {
  const HeightField f = flat(-10.0);
  const auto c = vertical_clearance(f, {{5.0, 5.0, 0.0}, {150.0, 5.0, 0.0}});
  ASSERT_FALSE(c.has_value());
  EXPECT_EQ(c.error().code, ErrorCode::position_outside_data);
  EXPECT_EQ(c.error().field, "segment.b.x");
  const auto below = vertical_clearance(f, {{5.0, -0.5, 0.0}, {15.0, 5.0, 0.0}});
  ASSERT_FALSE(below.has_value());
  EXPECT_EQ(below.error().field, "segment.a.y");
}

TEST(HeightFieldClearance, SegmentOnTheGridBorderIsInside) {
  const HeightField f = flat(-10.0);
  const auto c = vertical_clearance(f, {{0.0, 0.0, 0.0}, {100.0, 0.0, 0.0}});
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->min_clearance_m.contains(10.0));
}

TEST(HeightFieldClearance, NonFiniteSegmentIsRejected) {
  const HeightField f = flat(-10.0);
  const auto c = vertical_clearance(f, {{5.0, 5.0, kNan}, {15.0, 5.0, 0.0}});
  ASSERT_FALSE(c.has_value());
  EXPECT_EQ(c.error().code, ErrorCode::non_finite_input);
  EXPECT_EQ(c.error().field, "segment.a.z");
}

TEST(HeightFieldClearance, HostileCallerEnvironmentStillGivesEnclosures) {
  const HeightField f = spiked();
  const Segment3 s{{1.0, 50.0, -60.0}, {99.0, 50.0, -60.0}};
  const int saved_mode = std::fegetround();
#if defined(__x86_64__) || defined(__i386__)
  const unsigned saved_csr = _mm_getcsr();
  _mm_setcsr(saved_csr | (1u << 15) | (1u << 6));  // FTZ and DAZ on
#endif
  std::fesetround(FE_DOWNWARD);
  const auto c = vertical_clearance(f, s);
  std::fesetround(saved_mode);
#if defined(__x86_64__) || defined(__i386__)
  _mm_setcsr(saved_csr);
#endif
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->min_clearance_m.contains(-10.0));
}

TEST(HeightFieldVerdict, NanMarginIsUnknown) {
  VerticalClearance c;
  c.min_clearance_m = Interval(1.0, 2.0);
  EXPECT_EQ(certainly_clear_by(c, kNan), Verdict::Unknown);
  EXPECT_EQ(certainly_clear_by(c, 1.5), Verdict::Unknown);
  EXPECT_EQ(certainly_clear_by(c, 1.0), Verdict::Proven);
  EXPECT_EQ(certainly_clear_by(c, 2.5), Verdict::Refuted);
}

// ---- surface distance -----------------------------------------------------------------------------

TEST(HeightFieldSurfaceDistance, LevelSegmentAboveFlatSeabed) {
  const HeightField f = flat(-100.0);
  const FpEnvironmentGuard guard;
  const auto d = surface_distance(guard, f, {{3.0, 7.0, -95.0}, {97.0, 61.0, -95.0}});
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->contains(5.0));
  EXPECT_LT(d->width(), 1e-9);
}

TEST(HeightFieldSurfaceDistance, SlopedSegmentNearSpikeIsCloserThanVertically) {
  // Passing 10 m beside the spike summit horizontally at summit height: Euclidean distance < 10 m
  // to the spike's flank but the vertical clearance is much larger.
  const HeightField f = spiked();
  const FpEnvironmentGuard guard;
  const auto d = surface_distance(guard, f, {{60.0, 1.0, -50.0}, {60.0, 99.0, -50.0}});
  const auto v = vertical_clearance(guard, f, {{60.0, 1.0, -50.0}, {60.0, 99.0, -50.0}});
  ASSERT_TRUE(d.has_value());
  ASSERT_TRUE(v.has_value());
  EXPECT_LT(d->hi(), 10.0);
  EXPECT_GT(d->lo(), 0.0);
  EXPECT_TRUE(v->min_clearance_m.contains(50.0));
}

TEST(HeightFieldSurfaceDistance, CrossingOrTouchingGivesZero) {
  const HeightField f = spiked();
  const FpEnvironmentGuard guard;
  const auto crossing = surface_distance(guard, f, {{1.0, 50.0, -60.0}, {99.0, 50.0, -60.0}});
  ASSERT_TRUE(crossing.has_value());
  EXPECT_EQ(crossing->lo(), 0.0);
  EXPECT_EQ(crossing->hi(), 0.0);
  const auto touching = surface_distance(guard, f, {{1.0, 50.0, -50.0}, {99.0, 50.0, -50.0}});
  ASSERT_TRUE(touching.has_value());
  EXPECT_TRUE(touching->contains(0.0));
  EXPECT_LT(touching->hi(), 1e-6);
}

TEST(HeightFieldSurfaceDistance, OverloadsWithoutGuardTakeTheirOwnAndAgree) {
  const HeightField f = spiked();
  const Segment3 s{{12.0, 31.0, -40.0}, {77.0, 64.0, -45.0}};
  const FpEnvironmentGuard guard;
  EXPECT_EQ(*surface_distance(f, s), *surface_distance(guard, f, s));
  EXPECT_EQ(*seabed_elevation(f, 55.0, 55.0), *seabed_elevation(guard, f, 55.0, 55.0));
}

TEST(HeightFieldSurfaceDistance, SegmentLeavingTheGridIsAnError) {
  const HeightField f = flat(-10.0);
  const auto d = surface_distance(f, {{5.0, 5.0, 0.0}, {150.0, 5.0, 0.0}});
  ASSERT_FALSE(d.has_value());
  EXPECT_EQ(d.error().code, ErrorCode::position_outside_data);
  EXPECT_EQ(d.error().source, "surface_distance");
}

TEST(HeightFieldSurfaceDistance, SegmentEntirelyBelowTheSurfaceHasPositiveDistance) {
  const HeightField f = flat(-100.0);
  const FpEnvironmentGuard guard;
  const auto d = surface_distance(guard, f, {{3.0, 7.0, -103.0}, {97.0, 61.0, -103.0}});
  ASSERT_TRUE(d.has_value());
  EXPECT_TRUE(d->contains(3.0));
}

}  // namespace
}  // namespace auvplan
