// What a certificate may call Proven at the places its subdivision cannot see (docs/certification.md,
// "Turning radius"): a stop where C' = 0 and the curve leaves in another direction (three equal free
// points, or a knot of multiplicity 3 through the C++ API) is a corner, so the turning radius is
// never Proven there; the plan view's curvature is limited as well as the 3-D curvature; a
// hand-built environment with NaN fields is refused as Evaluator::create refuses it; the reported
// clearance agrees with the proven seabed margin; and the timed pieces tile the curve and enclose
// the time to every point.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/geometry/bspline_enclosure.hpp"
#include "auvplan/random/random_stream.hpp"
#include "support/builtin_environment.hpp"
#include "support/synthetic_environment.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Deep water, one calm cell, no hazard: only the shape of the curve matters.
Environment open_water() {
  return testing::open_water(20000.0, 2000.0, -1500.0, {1000.0, 1000.0, -500.0}, {19000.0, 1000.0, -500.0});
}

CertifyOptions turning_limit(double radius_m) {
  CertifyOptions o;
  o.max_pitch_deg = 90.0;
  o.min_turning_radius_m = radius_m;
  o.max_boxes = 1u << 15;
  return o;
}

Verdict turning_verdict(const Environment& env, const std::vector<Vec3>& free, double radius_m) {
  auto certifier = Certifier::create(std::make_shared<const Environment>(env), turning_limit(radius_m));
  EXPECT_TRUE(certifier.has_value()) << certifier.error().describe();
  auto cert = certifier->certify_free_points(free);
  EXPECT_TRUE(cert.has_value()) << cert.error().describe();
  return cert->at(CertifiedProperty::turning_radius).verdict;
}

TEST(CertificateCorners, ThreeEqualFreePointsWithATurnAreNeverProvenForTheTurningRadius) {
  const Environment env = open_water();
  // F, F, F, G: the curve stops at F (C' = 0) and leaves towards G at a right angle.
  const Vec3 f{8000.0, 1000.0, -500.0};
  const std::vector<Vec3> corner = {f, f, f, {8000.0, 9000.0, -500.0}};
  EXPECT_EQ(turning_verdict(env, corner, 50.0), Verdict::Refuted);
  // The same stop with the next point straight on: no direction change, nothing to refute.
  const std::vector<Vec3> straight_on = {f, f, f, {12000.0, 1000.0, -500.0}};
  EXPECT_NE(turning_verdict(env, straight_on, 50.0), Verdict::Refuted);
  // Four equal points in the middle: the curve rests at F for a span, then turns.
  const std::vector<Vec3> rest = {{4000.0, 1000.0, -500.0}, f, f, f, f, {8000.0, 9000.0, -500.0}};
  EXPECT_EQ(turning_verdict(env, rest, 50.0), Verdict::Refuted);
}

TEST(CertificateCorners, AKnotOfMultiplicityThreeIsNotProvenForTheTurningRadius) {
  const Environment env = open_water();
  // A cubic B-spline that is only C0 at u = 0.5: control points around a right-angle corner.
  const std::vector<Vec3> control = {env.start,
                                     {3000.0, 1000.0, -500.0},
                                     {6000.0, 1000.0, -500.0},
                                     {9000.0, 1000.0, -500.0},
                                     {9000.0, 5000.0, -500.0},
                                     {9000.0, 9000.0, -500.0},
                                     {9000.0, 12000.0, -500.0}};
  const std::vector<double> knots = {0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0};
  auto spline = CubicBSpline::create(control, knots);
  ASSERT_TRUE(spline.has_value()) << spline.error().describe();
  auto certifier = Certifier::create(std::make_shared<const Environment>(env), turning_limit(50.0));
  ASSERT_TRUE(certifier.has_value());
  auto cert = certifier->certify(*spline);
  ASSERT_TRUE(cert.has_value()) << cert.error().describe();
  EXPECT_EQ(cert->at(CertifiedProperty::turning_radius).verdict, Verdict::Refuted);
  EXPECT_NE(cert->overall, Verdict::Proven);
}

TEST(CertificateTurningRadius, ThePlanViewsCurvatureIsLimitedToo) {
  // A climbing turn: in plan view a quarter circle of about 1 km radius, rising steeply, so its 3-D
  // curvature is well below the plan view's. With the limit between the two, a 3-D check alone
  // would prove it; the horizontal turning radius it promises is not met.
  Environment env = open_water();
  env.start = {5000.0, 5000.0, -1900.0};
  env.end = {6000.0, 6000.0, -100.0};
  const double r = 1000.0;
  std::vector<Vec3> free;
  for (int k = 1; k <= 6; ++k) {
    const double a = 1.5707963267948966 * k / 7.0;
    free.push_back({5000.0 + r * std::sin(a), 6000.0 - r * std::cos(a), -1900.0 + 1800.0 * k / 7.0});
  }
  // The spline's curvature in plan view is about 1/1000 m; in 3-D under half of it (the route climbs
  // 1800 m over a 1.6 km arc). A 1100 m horizontal radius is not met; a 3-D check would pass it.
  EXPECT_NE(turning_verdict(env, free, 1100.0), Verdict::Proven);
  EXPECT_EQ(turning_verdict(env, free, 50.0), Verdict::Proven);
}

TEST(CertifierCreate, RefusesTheEnvironmentsEvaluatorCreateRefuses) {
  struct Case {
    const char* what;
    void (*spoil)(Environment&);
    const char* field;
  };
  const Case cases[] = {
      {"NaN hazard radius", [](Environment& e) { e.hazards.push_back({"h", {5000.0, 5000.0, -500.0}, kNaN, 1.0, 2.0}); },
       "hazards[0]"},
      {"NaN hazard centre",
       [](Environment& e) { e.hazards.push_back({"h", {kNaN, 5000.0, -500.0}, 10.0, 1.0, 2.0}); }, "hazards[0]"},
      {"l_min above l_max",
       [](Environment& e) { e.hazards.push_back({"h", {5000.0, 5000.0, -500.0}, 10.0, 3.0, 2.0}); }, "hazards[0]"},
      {"NaN region bound", [](Environment& e) { e.region.max_x_m = kNaN; }, "region"},
      {"empty region", [](Environment& e) { e.region.max_y_m = e.region.min_y_m; }, "region"},
      {"negative speed", [](Environment& e) { e.auv_speed_mps = -1.0; }, "auv_speed_mps"},
      {"start off the domain", [](Environment& e) { e.start.x = 1e9; }, "start/end"},
  };
  for (const Case& c : cases) {
    Environment env = open_water();
    c.spoil(env);
    auto certifier = Certifier::create(std::make_shared<const Environment>(env), turning_limit(50.0));
    ASSERT_FALSE(certifier.has_value()) << c.what;
    EXPECT_EQ(certifier.error().field, c.field) << c.what << ": " << certifier.error().describe();
  }
}

std::shared_ptr<const Environment> map1() { return testing::builtin_environment("paper-map1"); }

std::vector<Vec3> random_free_points(const Environment& env, RandomStream& rs) {
  std::vector<Vec3> free;
  for (int k = 1; k <= 4; ++k) {
    const Vec3 on_line = env.start + (static_cast<double>(k) / 5.0) * (env.end - env.start);
    free.push_back({on_line.x + rs.uniform(-40000.0, 40000.0), on_line.y + rs.uniform(-40000.0, 40000.0),
                    rs.uniform(-1200.0, -20.0)});
  }
  return free;
}

// Over random Map 1 routes: the reported minimum vertical clearance is never looser than the proven
// seabed margin (lo >= margin.lo + clearance margin), and the timed pieces tile the domain in order
// with time_to_reach growing from [0, 0] to the whole time.
TEST(CertificateReport, ClearanceAgreesWithTheSeabedMarginAndTimedPiecesTileTheCurve) {
  const auto env = map1();
  CertifyOptions options;
  options.clearance_margin_m = 5.0;
  auto certifier = Certifier::create(env, options);
  ASSERT_TRUE(certifier.has_value());
  RandomStream rs(testing::test_seed("CertificateReport", 20261225));
  const std::size_t cases = testing::scaled_cases(40);
  for (std::size_t n = 0; n < cases; ++n) {
    const std::vector<Vec3> free = random_free_points(*env, rs);
    auto cert = certifier->certify_free_points(free);
    ASSERT_TRUE(cert.has_value()) << cert.error().describe();
    const PropertyCertificate& seabed = cert->at(CertifiedProperty::seabed_clearance);
    if (std::isfinite(seabed.margin_m.lo())) {
      EXPECT_GE(cert->min_vertical_clearance_m.lo(), seabed.margin_m.lo() + options.clearance_margin_m - 1e-6)
          << "case " << n;
    }
    ASSERT_FALSE(cert->timed_pieces.empty());
    EXPECT_EQ(cert->timed_pieces.front().u_lo, 0.0);
    EXPECT_EQ(cert->timed_pieces.back().u_hi, 1.0);
    for (std::size_t k = 1; k < cert->timed_pieces.size(); ++k) {
      EXPECT_EQ(cert->timed_pieces[k].u_lo, cert->timed_pieces[k - 1].u_hi) << "case " << n << " piece " << k;
    }
    const Interval at_start = time_to_reach(*cert, 0.0);
    EXPECT_EQ(at_start.lo(), 0.0);
    EXPECT_EQ(at_start.hi(), 0.0);
    const Interval at_end = time_to_reach(*cert, 1.0);
    EXPECT_LE(at_end.lo(), cert->time_s.lo() * (1.0 + 1e-12));
    EXPECT_GE(at_end.hi(), cert->time_s.hi() * (1.0 - 1e-12));
    Interval previous = at_start;
    for (double u = 0.05; u < 1.0; u += 0.05) {
      const Interval t = time_to_reach(*cert, u);
      EXPECT_GE(t.lo(), previous.lo());
      EXPECT_GE(t.hi(), previous.hi());
      EXPECT_LE(t.lo(), t.hi());
      previous = t;
    }
  }
}

}  // namespace
}  // namespace auvplan
