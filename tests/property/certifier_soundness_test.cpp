// Soundness of the route certificate (docs/certification.md, "Validation"): on random routes over
// the built-in paper-map1, no exactly enclosed curve point (rigorous point evaluation, the exact
// oracle of the curve) contradicts a certified lower bound or a Proven verdict; and adversarial
// curves (dipping under the seabed between samples, grazing a hazard, tangent to the seabed) are
// never Proven.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/ground_speed.hpp"
#include "auvplan/geometry/interval_math.hpp"
#include "auvplan/random/random_stream.hpp"
#include "support/builtin_environment.hpp"
#include "support/synthetic_environment.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

std::shared_ptr<const Environment> map1() { return testing::builtin_environment("paper-map1"); }

// A flat synthetic world: seabed at -1000 m on a 11 x 11 grid over [0, 10 km]^2, one calm current
// cell, one hazard at (5 km, 5 km, -500 m) with r = 100 m, l_min = 200 m.
std::shared_ptr<const Environment> flat_world(double seabed_m = -1000.0) {
  Environment env = testing::open_water(10000.0, 2000.0, seabed_m, {1000.0, 1000.0, -500.0}, {9000.0, 9000.0, -500.0});
  env.name = "flat";
  env.hazards.push_back({"h", {5000.0, 5000.0, -500.0}, 100.0, 200.0, 2000.0});
  return std::make_shared<const Environment>(std::move(env));
}

CertifyOptions loose_limits() {
  CertifyOptions o;
  o.max_pitch_deg = 90.0;
  o.min_turning_radius_m = 0.0;
  o.max_boxes = 1u << 14;
  return o;
}

TEST(CertifierSoundness, DenseExactSamplesNeverContradictTheCertificateOnRandomRoutes) {
  auto env = map1();
  CertifyOptions opt;
  opt.hull_radius_m = 20.0;
  opt.max_boxes = 4096;
  opt.max_subdivision_depth = 10;
  auto certifier = Certifier::create(env, opt);
  ASSERT_TRUE(certifier.has_value()) << certifier.error().describe();
  RandomStream rng(testing::test_seed("CertifierSoundness.DenseExactSamples"));
  const std::uint64_t routes = testing::scaled_cases(10000);
  const RegionBox& r = env->region;
  const FpEnvironmentGuard guard;
  std::size_t samples = 0, proven_checks = 0;
  std::vector<std::size_t> per_span(7, 0);
  for (std::uint64_t k = 0; k < routes; ++k) {
    // Free points near the straight line start -> end, spread by a random amount, at random depth.
    std::vector<Vec3> free;
    const double spread = rng.uniform(0.0, 0.3);
    for (int f = 1; f <= 4; ++f) {
      const double a = f / 5.0;
      Vec3 p = env->start + a * (env->end - env->start);
      p.x += spread * (r.max_x_m - r.min_x_m) * rng.uniform(-0.5, 0.5);
      p.y += spread * (r.max_y_m - r.min_y_m) * rng.uniform(-0.5, 0.5);
      p.z = rng.uniform(r.min_z_m * 0.9, -10.0);
      p.x = std::clamp(p.x, r.min_x_m, r.max_x_m);
      p.y = std::clamp(p.y, r.min_y_m, r.max_y_m);
      free.push_back(p);
    }
    auto spline = route_spline(env->start, free, env->end);
    ASSERT_TRUE(spline.has_value());
    auto cert = certifier->certify(guard, *spline);
    ASSERT_TRUE(cert.has_value()) << cert.error().describe();
    const auto& seabed = cert->at(CertifiedProperty::seabed_clearance);
    const auto& region = cert->at(CertifiedProperty::region);
    const auto& hazard = cert->at(CertifiedProperty::hazard_standoff);
    const auto& depth = cert->at(CertifiedProperty::depth_limits);
    for (std::size_t span = 0; span < spline->span_count(); ++span) {
      for (int s = 0; s < 2; ++s) {
        const double u = rng.uniform(spline->span_u_lo(span), spline->span_u_hi(span));
        auto p = evaluate_enclosure(guard, *spline, u, 0);
        ASSERT_TRUE(p.has_value());
        ++samples;
        ++per_span[span];
        // Region: the certified lower bound of the margin never exceeds the point's margin.
        const double region_hi = std::min({p->x.hi() - r.min_x_m, r.max_x_m - p->x.lo(), p->y.hi() - r.min_y_m,
                                           r.max_y_m - p->y.lo(), p->z.hi() - r.min_z_m, r.max_z_m - p->z.lo()});
        ASSERT_LE(region.margin_m.lo(), region_hi + 1e-9) << "route " << k << " u " << u;
        if (region.verdict == Verdict::Proven) { ASSERT_GE(region_hi, 0.0); }
        const double depth_hi = std::min(p->z.hi() + opt.max_operating_depth_m, -opt.min_depth_m - p->z.lo());
        ASSERT_LE(depth.margin_m.lo(), depth_hi + 1e-9);
        for (const Hazard& h : env->hazards) {
          const double d_hi = std::sqrt(squared_norm(*p - to_interval(h.centre)).hi()) * (1 + 1e-15);
          ASSERT_LE(hazard.margin_m.lo(), d_hi - h.uncertainty_radius_m - h.l_min_m + 1e-6);
          if (hazard.verdict == Verdict::Proven) { ASSERT_GT(d_hi, h.uncertainty_radius_m + h.l_min_m); }
        }
        // Pitch and curvature at the exact derivatives (where C' is certainly non-zero).
        auto d1 = evaluate_enclosure(guard, *spline, u, 1);
        auto d2 = evaluate_enclosure(guard, *spline, u, 2);
        ASSERT_TRUE(d1.has_value() && d2.has_value());
        if (squared_norm(*d1).lo() > 0.0) {
          const Interval h = sqrt_of_nonnegative_part(square(d1->x) + square(d1->y)).value;
          const Interval pitch = atan2(d1->z, h);
          const double max_pitch_hi = (Interval(opt.max_pitch_deg) * interval_pi() / Interval(180.0)).hi();
          const auto& pc = cert->at(CertifiedProperty::pitch);
          ASSERT_LE(pc.margin_m.lo(), max_pitch_hi - pitch.mignitude() + 1e-12) << "route " << k << " u " << u;
          const Interval sp = sqrt_of_nonnegative_part(squared_norm(*d1)).value;
          const Interval kappa = sqrt_of_nonnegative_part(squared_norm(cross(*d1, *d2))).value / (sp * sp * sp);
          const auto& tc = cert->at(CertifiedProperty::turning_radius);
          if (kappa.is_finite()) {
            ASSERT_LE(tc.margin_m.lo(), 1.0 / opt.min_turning_radius_m - kappa.lo() + 1e-12) << "route " << k;
          }
        }
        auto c = exact_point_clearance(guard, *env->seabed, *spline, u);
        if (c) {
          ASSERT_LE(seabed.margin_m.lo(), c->hi() - opt.clearance_margin_m) << "route " << k << " u " << u;
          ASSERT_LE(cert->min_vertical_clearance_m.lo(), c->hi());
          // The vertical gap bounds the Euclidean distance from above.
          ASSERT_LE(cert->min_euclidean_clearance_m.lo(), std::max(c->hi(), 0.0));
          const auto& hull = cert->at(CertifiedProperty::hull_clearance);
          ASSERT_LE(hull.margin_m.lo(), c->hi() - opt.hull_radius_m);
          if (hull.verdict == Verdict::Proven) { ASSERT_GT(c->hi(), opt.hull_radius_m); }
          if (seabed.verdict == Verdict::Proven) {
            ++proven_checks;
            ASSERT_GT(c->hi(), opt.clearance_margin_m) << "Proven clearance contradicted: route " << k << " u " << u;
          }
        }
      }
    }
  }
  for (std::size_t n : per_span) EXPECT_GE(n, testing::scaled_cases(10000));
  std::printf("samples %zu, against a Proven clearance %zu\n", samples, proven_checks);
}

TEST(CertifierSoundness, ProvenOnAClearStraightRouteInAFlatWorld) {
  auto env = flat_world();
  // Free points along the line from start to end, off the hazard (passing 2 km from it).
  std::vector<Vec3> free = {{2000.0, 4000.0, -500.0}, {3000.0, 5000.0, -500.0}, {5000.0, 7000.0, -500.0},
                            {7000.0, 9000.0, -500.0}};
  auto cert = Certifier::create(env, loose_limits())->certify_free_points(free);
  ASSERT_TRUE(cert.has_value()) << cert.error().describe();
  EXPECT_EQ(cert->at(CertifiedProperty::seabed_clearance).verdict, Verdict::Proven);
  EXPECT_EQ(cert->at(CertifiedProperty::region).verdict, Verdict::Proven);
  EXPECT_EQ(cert->at(CertifiedProperty::hazard_standoff).verdict, Verdict::Proven);
  EXPECT_EQ(cert->at(CertifiedProperty::passable).verdict, Verdict::Proven);
  EXPECT_TRUE(cert->time_s.is_finite());
  EXPECT_GT(cert->time_s.lo(), 0.0);
  // Length at least the straight distance start -> end, time at least length / (V + max current).
  EXPECT_GE(cert->length_m.hi(), norm(env->end - env->start));
  EXPECT_GE(cert->time_s.hi(), cert->length_m.lo() / (env->auv_speed_mps + 0.1));
}

TEST(CertifierSoundness, TimeIntervalContainsTheTimeOfSampledCurrentRealisations) {
  // Flat world, one current cell with speed in [0, 0.1] m/s towards [0, 0.5] rad. For constant
  // realisations in that box the time along the continuous curve is approximated by 2 x 10^4
  // chords (error far below the interval's width); it must lie in the certified [T-, T+].
  auto env = flat_world();
  std::vector<Vec3> free = {{2000.0, 4000.0, -500.0}, {3000.0, 5000.0, -600.0}, {5000.0, 7000.0, -400.0},
                            {7000.0, 9000.0, -500.0}};
  auto cert = Certifier::create(env, loose_limits())->certify_free_points(free);
  ASSERT_TRUE(cert.has_value());
  ASSERT_TRUE(cert->time_s.is_finite());
  auto spline = route_spline(env->start, free, env->end);
  RandomStream rng(testing::test_seed("CertifierSoundness.TimeInterval"));
  constexpr int kChords = 20000;
  std::vector<Vec3> pts;
  for (int k = 0; k <= kChords; ++k) pts.push_back(evaluate_plain(*spline, k / static_cast<double>(kChords)));
  for (int r = 0; r < 40; ++r) {
    const double m = r < 4 ? (r % 2) * 0.1 : rng.uniform(0.0, 0.1);
    const double a = r < 4 ? (r / 2) * 0.5 : rng.uniform(0.0, 0.5);
    const double east = m * std::cos(a), north = m * std::sin(a);
    double time = 0.0;
    for (int k = 0; k < kChords; ++k) {
      const Vec3 d = pts[static_cast<std::size_t>(k + 1)] - pts[static_cast<std::size_t>(k)];
      const double len = norm(d);
      if (len == 0.0) continue;
      const double g = realised_ground_speed(east, north, d.x / len, d.y / len, env->auv_speed_mps);
      ASSERT_GT(g, 0.0);
      time += len / g;
    }
    EXPECT_GE(time, cert->time_s.lo() * (1 - 1e-6)) << "m " << m << " a " << a;
    EXPECT_LE(time, cert->time_s.hi() * (1 + 1e-6)) << "m " << m << " a " << a;
  }
}

TEST(CertifierAdversarial, DipUnderTheSeabedBetweenSamplesIsRefuted) {
  auto env = flat_world();
  // A deep middle control point pulls the curve below -1000 m only near the middle.
  std::vector<Vec3> free = {{3000.0, 3000.0, -500.0}, {5000.0, 5000.0, -1900.0}, {5000.0, 5000.0, -1900.0},
                            {7000.0, 7000.0, -500.0}};
  auto cert = Certifier::create(env, loose_limits())->certify_free_points(free);
  ASSERT_TRUE(cert.has_value());
  const auto& s = cert->at(CertifiedProperty::seabed_clearance);
  EXPECT_NE(s.verdict, Verdict::Proven);
  EXPECT_EQ(s.verdict, Verdict::Refuted);
  EXPECT_TRUE(s.has_witness);
  // The witness really is under the seabed.
  auto spline = route_spline(env->start, free, env->end);
  auto c = exact_point_clearance(FpEnvironmentGuard(), *env->seabed, *spline, s.witness_u);
  ASSERT_TRUE(c.has_value());
  EXPECT_LE(c->hi(), 0.0);
}

TEST(CertifierAdversarial, CurveTangentToTheSeabedIsNeverProven) {
  // A straight level route exactly at the seabed elevation touches it everywhere (clearance 0, so
  // "clearance > 0" is false): Refuted or Unknown, never Proven.
  for (double offset : {0.0}) {
    const double z = -1000.0 + offset;
    auto base = flat_world();
    Environment e = *base;
    e.start = {1000.0, 1000.0, z};
    e.end = {9000.0, 1000.0, z};
    e.hazards.clear();
    auto env = std::make_shared<const Environment>(std::move(e));
    std::vector<Vec3> free = {{3000.0, 1000.0, z}, {5000.0, 1000.0, z}, {7000.0, 1000.0, z}, {8000.0, 1000.0, z}};
    auto cert = Certifier::create(env, loose_limits())->certify_free_points(free);
    ASSERT_TRUE(cert.has_value());
    EXPECT_NE(cert->at(CertifiedProperty::seabed_clearance).verdict, Verdict::Proven) << offset;
  }
  // A curve dipping to touch the seabed at its lowest point (parabola-like tangency): the middle
  // free points chosen so the minimum is at -1000 m to within rounding.
  auto env = flat_world(-1000.0);
  for (double dip : {-1333.3333333333333, -1340.0, -1330.0}) {
    std::vector<Vec3> free = {{3000.0, 3000.0, -500.0}, {4000.0, 6000.0, dip}, {6000.0, 4000.0, dip},
                              {7000.0, 7000.0, -500.0}};
    auto cert = Certifier::create(env, loose_limits())->certify_free_points(free);
    ASSERT_TRUE(cert.has_value());
    auto spline = route_spline(env->start, free, env->end);
    // Whatever the verdict, it agrees with dense exact sampling.
    double min_hi = 1e300;
    for (int k = 0; k <= 20000; ++k) {
      const double u = k / 20000.0;
      auto c = exact_point_clearance(FpEnvironmentGuard(), *env->seabed, *spline, u);
      if (c) min_hi = std::min(min_hi, c->hi());
    }
    if (cert->at(CertifiedProperty::seabed_clearance).verdict == Verdict::Proven) { EXPECT_GT(min_hi, 0.0); }
    EXPECT_LE(cert->at(CertifiedProperty::seabed_clearance).margin_m.lo(), min_hi);
  }
}

TEST(CertifierAdversarial, CurveGrazingAHazardBallIsNeverProven) {
  auto base = flat_world();
  // The keep-out sphere has radius r + l_min = 300 m about (5000, 5000, -500). A level straight
  // route along y = 5300 touches it at x = 5000.
  Environment e = *base;
  e.start = {1000.0, 5300.0, -500.0};
  e.end = {9000.0, 5300.0, -500.0};
  auto env = std::make_shared<const Environment>(std::move(e));
  std::vector<Vec3> free = {{3000.0, 5300.0, -500.0}, {5000.0, 5300.0, -500.0}, {5000.0, 5300.0, -500.0},
                            {7000.0, 5300.0, -500.0}};
  auto cert = Certifier::create(env, loose_limits())->certify_free_points(free);
  ASSERT_TRUE(cert.has_value());
  EXPECT_NE(cert->at(CertifiedProperty::hazard_standoff).verdict, Verdict::Proven);
  EXPECT_GE(cert->danger.hi(), 1.0);
  // Grazing from 1 mm outside: still never a wrong Proven (it may be Unknown).
  Environment e2 = *env;
  for (Vec3* p : {&e2.start, &e2.end}) p->y = 5300.001;
  for (Vec3& p : free) p.y = 5300.001;
  auto cert2 = Certifier::create(std::make_shared<const Environment>(e2), loose_limits())->certify_free_points(free);
  ASSERT_TRUE(cert2.has_value());
  EXPECT_NE(cert2->at(CertifiedProperty::hazard_standoff).verdict, Verdict::Refuted);
}

TEST(CertifierBudget, UnknownSaysWhereWhenTheBudgetIsSpent) {
  auto env = flat_world();
  CertifyOptions o = loose_limits();
  o.max_subdivision_depth = 2;
  o.min_subdivision_depth = 0;
  // Level at 1e-6 m above the seabed: provable only with very fine boxes.
  Environment e = *env;
  e.start.z = e.end.z = -1000.0 + 1e-6;
  e.hazards.clear();
  std::vector<Vec3> free = {{3000.0, 3000.0, e.start.z}, {5000.0, 5000.0, e.start.z}, {6000.0, 6000.0, e.start.z},
                            {7000.0, 7000.0, e.start.z}};
  auto cert = Certifier::create(std::make_shared<const Environment>(e), o)->certify_free_points(free);
  ASSERT_TRUE(cert.has_value());
  const auto& s = cert->at(CertifiedProperty::seabed_clearance);
  if (s.verdict == Verdict::Unknown) {
    EXPECT_GT(s.unknown_piece_count, 0u);
    ASSERT_FALSE(s.unknown_pieces.empty());
    EXPECT_LT(s.unknown_pieces[0].u_lo, s.unknown_pieces[0].u_hi);
    EXPECT_TRUE(cert->budget_exhausted);
  }
  EXPECT_LE(cert->max_depth_reached, 2u);
}

TEST(CertifierOptions, RejectsInvalidOptionsWithTheFieldNamed) {
  CertifyOptions o;
  o.hull_radius_m = -1.0;
  auto v = o.validate();
  ASSERT_FALSE(v.has_value());
  EXPECT_EQ(v.error().field, "hull_radius_m");
  EXPECT_EQ(v.error().code, ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace auvplan
