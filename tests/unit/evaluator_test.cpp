// Evaluator behaviour on small hand-made environments: deterministic limit (oracle 10.9), cell
// coverage between samples, hazards between samples, constraints and their reasons, smoothness.
#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <limits>
#include <numbers>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/geometry/height_field.hpp"
#include "evaluation/shape_checks.hpp"
#include "support/evaluator_enclosure.hpp"
#include "support/hostile_fp.hpp"
#include "support/search_skip_check.hpp"
#include "support/synthetic_environment.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

constexpr double kPi = std::numbers::pi;

// nx x ny x nz cells of `cell` metres (z from -nz*cell_z to 0), uniform current (m, a) +- (phi, theta).
std::shared_ptr<Environment> small_environment(std::size_t nx, std::size_t ny, std::size_t nz, double m, double a,
                                               double phi, double theta, double cell = 1000.0, double cell_z = 100.0) {
  auto env = std::make_shared<Environment>();
  auto D = [](std::size_t v) { return static_cast<double>(v); };
  env->region = {0, D(nx) * cell, 0, D(ny) * cell, -(D(nz) * cell_z), 0};
  env->auv_speed_mps = 0.9;
  CurrentGrid& g = env->currents;
  for (std::size_t i = 0; i <= nx; ++i) g.x_edges_m.push_back(D(i) * cell);
  for (std::size_t j = 0; j <= ny; ++j) g.y_edges_m.push_back(D(j) * cell);
  for (std::size_t k = 0; k <= nz; ++k) g.z_edges_m.push_back(-(static_cast<double>(nz - k)) * cell_z);
  g.times_s = {0.0};
  CurrentCell c;
  c.valid = true;
  c.east_mps = m * std::cos(a);
  c.north_mps = m * std::sin(a);
  c.speed_mps = Interval(std::max(0.0, m - phi), m + phi);
  c.direction_rad = Interval(a - theta, a + theta);
  for (std::size_t n = 0; n < nx * ny * nz; ++n) g.cells.push_back(c);
  return env;
}

EvaluatorOptions straight_leg_options() {
  EvaluatorOptions o;
  o.route = {1, 2};  // two samples: the polyline is the single leg start -> end
  return o;
}

Realisation nominal_realisation(const Evaluator& ev) {
  Realisation r;
  const Environment& env = ev.environment();
  const auto& g = env.currents;
  for (const auto& c : g.cells) {
    r.current_east_mps.push_back(c.valid ? c.east_mps : 0.0);
    r.current_north_mps.push_back(c.valid ? c.north_mps : 0.0);
  }
  for (const auto& h : env.hazards) r.hazard_positions.push_back(h.centre);
  return r;
}

bool has_reason(const EvaluationResult& r, ConstraintKind kind) {
  for (const auto& v : r.violations) {
    if (v.kind == kind) return true;
  }
  return false;
}

// The synthetic map's seabed as a height field of nodes x nodes over the region, with ripples
// amplitude_m sin(x / wave_x_m) cos(y / wave_y_m) and each node passed through `node`.
template <class NodeTransform>
Expected<HeightField> rippled_synthetic_seabed(const Environment& env, const testing::SyntheticOptions& so,
                                               std::size_t nodes, double amplitude_m, double wave_x_m,
                                               double wave_y_m, NodeTransform&& node) {
  const double sx = env.region.max_x_m / static_cast<double>(nodes - 1);
  const double sy = env.region.max_y_m / static_cast<double>(nodes - 1);
  std::vector<double> z(nodes * nodes);
  for (std::size_t j = 0; j < nodes; ++j) {
    for (std::size_t i = 0; i < nodes; ++i) {
      const double x = static_cast<double>(i) * sx, y = static_cast<double>(j) * sy;
      z[j * nodes + i] = node(testing::synthetic_seabed_m(x, y, so) +
                              amplitude_m * std::sin(x / wave_x_m) * std::cos(y / wave_y_m));
    }
  }
  return HeightField::create(0.0, 0.0, sx, sy, nodes, nodes, std::move(z));
}

TEST(Evaluator, DeterministicLimitCollapsesToTheNominalTimeAndDanger) {
  testing::SyntheticOptions so;
  so.speed_halfwidth_mps = 0.0;
  so.direction_halfwidth_rad = 0.0;
  so.hazard_radius_m = 0.0;
  auto env = testing::make_synthetic_environment(so);
  auto ev = Evaluator::create(env, {});
  ASSERT_TRUE(ev) << ev.error().describe();
  auto ws = ev->make_workspace();
  RandomStream rs(auvplan::testing::test_seed("Evaluator.DeterministicLimit"));
  const Realisation nominal = nominal_realisation(*ev);
  int finite = 0;
  for (int n = 0; n < 200; ++n) {
    std::vector<double> d(12);
    const auto ub = ev->frame().upper_bounds();
    for (std::size_t i = 0; i < 12; ++i) d[i] = rs.uniform(0.0, ub[i]);
    for (std::size_t i = 2; i < 12; i += 3) d[i] = rs.uniform(900.0, 1580.0);  // 20-700 m deep
    const EvaluationResult& r = ev->evaluate(d, ws);
    const RealisedValues v = ev->evaluate_realisation(d, nominal, ws);
    if (!std::isfinite(r.time_s.hi())) {
      EXPECT_FALSE(std::isfinite(v.time_s) && v.passable) << n;
      continue;
    }
    ++finite;
    // The grid stores its boxes in binary32 rounded outwards (packed_current_cells.hpp): a point
    // box keeps a width of about one float ulp (2^-24 of the speed, up to 2.4e-7 rad of the
    // direction), which leaves the time enclosure about 6e-8 wide, relative. The nominal time is
    // inside it.
    EXPECT_LE(r.time_s.width(), 0x1p-22 * r.time_s.hi()) << n;
    EXPECT_LE(r.time_s.lo(), v.time_s * (1 + 1e-12)) << n;
    EXPECT_GE(r.time_s.hi(), v.time_s * (1 - 1e-12)) << n;
    EXPECT_LE(r.danger.width(), 1e-12) << n;
    EXPECT_NEAR(r.danger.hi(), v.danger, 1e-12) << n;
  }
  EXPECT_GT(finite, 50);
}

// A route whose first legs leave the current grid contributes nothing to T- there; the outward
// rounding of the running sum must not take T- (or an arrival window's lower end) below zero. The
// evaluator fuzz harness found T- = -2.2e-306 on such a route: a hundred round_down
// steps of 0 + 0, each DBL_MIN lower. Decisions 5 % outside the decision box on one axis, as the
// harness draws them, for every free point, then only for the first; on Map 1 (whose current grid
// ends at the region's edges, like the harness's) and on the synthetic map.
TEST(Evaluator, TimeLowerBoundsStayNonNegativeWhenLegsLeaveTheCurrentGrid) {
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc) << sc.error().describe();
  auto map1 = build_environment(*sc);
  ASSERT_TRUE(map1) << map1.error().describe();
  for (const auto& env : {std::shared_ptr<const Environment>(testing::make_synthetic_environment()),
                          std::make_shared<const Environment>(std::move(*map1))}) {
  auto ev = Evaluator::create(env, {});
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const auto ub = ev->frame().upper_bounds();
  for (const std::size_t outside_points : {ev->route().free_point_count(), std::size_t{1}}) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      std::vector<double> d(ub.size());
      for (std::size_t i = 0; i < d.size(); ++i) d[i] = 0.5 * ub[i];
      // x and y before the box's lower edge, z above the surface (the box's upper edge).
      for (std::size_t k = 0; k < outside_points; ++k) d[3 * k + axis] = (axis == 2 ? 1.05 : -0.05) * ub[3 * k + axis];
      for (const EvaluationPurpose purpose : {EvaluationPurpose::report, EvaluationPurpose::search}) {
        const EvaluationResult& r = ev->evaluate(d, ws, purpose);
        EXPECT_FALSE(r.feasible());
        EXPECT_GE(r.time_s.lo(), 0.0) << "axis " << axis << " points " << outside_points;
        for (const LegRecord& leg : ws.legs()) {
          EXPECT_GE(leg.arrival_s.lo(), 0.0) << "axis " << axis << " points " << outside_points;
          EXPECT_GE(leg.time_s.lo(), 0.0) << "axis " << axis << " points " << outside_points;
        }
      }
    }
  }
  }
}

// A route a few subnormals long at the region's corner: each leg's length is far below DBL_MIN,
// so every piece's T- term rounds down from a subnormal to below zero; each leg's T- must still be
// at least zero.
TEST(Evaluator, TimeLowerBoundsStayNonNegativeOnLegsShorterThanTheSmallestNormalDouble) {
  auto env = testing::make_synthetic_environment();
  env->start = {0.0, 0.0, -50.0};
  env->end = {4e-310, 0.0, -50.0};
  auto ev = Evaluator::create(env, {});
  ASSERT_TRUE(ev) << ev.error().describe();
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free(ev->route().free_point_count(), Vec3{2e-310, 0.0, -50.0});
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  std::size_t moving = 0;
  for (const LegRecord& leg : ws.legs()) {
    moving += leg.pieces > 0 ? 1 : 0;
    EXPECT_GE(leg.time_s.lo(), 0.0);
    EXPECT_GE(leg.arrival_s.lo(), 0.0);
  }
  EXPECT_GT(moving, 0u);  // some legs were bounded, not skipped as points
  EXPECT_GE(r.time_s.lo(), 0.0);
}

TEST(Evaluator, ResultsDoNotDependOnTheCallersRoundingModeOrFlushToZero) {
  auto env = testing::make_synthetic_environment();
  auto ev = Evaluator::create(env, {});
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  RandomStream rs(auvplan::testing::test_seed("Evaluator.CallerFpEnvironment"));
  const auto ub = ev->frame().upper_bounds();
  for (int n = 0; n < 50; ++n) {
    std::vector<double> d(ub.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = rs.uniform(0.0, ub[i]);
    const EvaluationResult reference = ev->evaluate(d, ws);
    for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
      std::fesetround(mode);
#if defined(__SSE2__)
      const unsigned int csr = _mm_getcsr();
      _mm_setcsr(csr | 0x8040u);  // FTZ and DAZ on, as a -ffast-math library would leave them
#endif
      const EvaluationResult& r = ev->evaluate(d, ws);
      const Interval time = r.time_s, danger = r.danger;
      const double cv = r.constraint_violation;
#if defined(__SSE2__)
      _mm_setcsr(csr);
#endif
      std::fesetround(FE_TONEAREST);
      EXPECT_EQ(time, reference.time_s) << n << " mode " << mode;
      EXPECT_EQ(danger, reference.danger) << n;
      EXPECT_EQ(cv, reference.constraint_violation) << n;
    }
  }
}

// Evaluator::create precomputes the decision frame, the cell boxes' sin/cos enclosures and the
// snapshot boundaries (CurrentModel::create): it holds a guard, so an evaluator created by a caller
// in a directed rounding mode or with FTZ/DAZ evaluates every route to the very bits of one created
// in the default environment (before the guard, the boxes followed the caller's mode: still
// enclosures, other bits; EvaluatorTimeVarying.OneSnapshotIsBitIdenticalToTheSnapshotEvaluator
// failed in the hostile-FP run).
TEST(Evaluator, CreateDoesNotDependOnTheCallersFpEnvironment) {
  testing::SyntheticOptions small;  // a coarser grid keeps the 4 creations per map cheap
  small.nx = small.ny = 16;
  small.cell_m = 27750.0;
  for (const auto& env : {testing::make_synthetic_environment(), testing::make_time_varying_environment(small, 4)}) {
    auto reference = Evaluator::create(env, {});
    ASSERT_TRUE(reference);
    auto ws = reference->make_workspace();
    for (const testing::HostileFpEnvironment& e : testing::kHostileFpEnvironments) {
      if (!e.flush_denormals) continue;  // each of these is also a directed rounding mode (time)
      auto ev = testing::in_fp_environment(e, [&] { return Evaluator::create(env, {}); });
      ASSERT_TRUE(ev) << e.name;
      auto ws2 = ev->make_workspace();
      EXPECT_EQ(ev->decision_upper_bounds(), reference->decision_upper_bounds()) << e.name;
      RandomStream rs(auvplan::testing::test_seed("Evaluator.CreateCallerFpEnvironment"));
      for (int n = 0; n < 20; ++n) {
        const std::vector<double> d = testing::random_decision(*reference, rs);
        const EvaluationResult& a = reference->evaluate(d, ws);
        const EvaluationResult& b = ev->evaluate(d, ws2);
        EXPECT_EQ(a.time_s, b.time_s) << e.name << " route " << n;
        EXPECT_EQ(a.danger, b.danger) << e.name << " route " << n;
        EXPECT_EQ(a.min_clearance_m, b.min_clearance_m) << e.name << " route " << n;
        EXPECT_EQ(a.constraint_violation, b.constraint_violation) << e.name << " route " << n;
      }
    }
  }
}

// EvaluationPurpose::search (what the optimiser's PathProblem uses) leaves out P1, P2, S; the
// objectives, feasibility, the violations' kinds and legs and the leg times are bit-identical; the
// minimum clearance is a (possibly wider) enclosure of the exact one; a seabed violation's amount
// may be larger (the cheap bound of a leg certainly short of the margin), every other amount is
// the same, so the search CV is >= the report CV and 0 exactly when the report's is.
TEST(Evaluator, SearchPurposeChangesOnlyTheSmoothnessTheClearanceWidthAndSeabedAmounts) {
  // The synthetic map with its fill-mask seabed, and the same map with a rippled height field
  // (where the clearance pass 2 differs between the purposes).
  testing::SyntheticOptions so;
  auto env = testing::make_synthetic_environment(so);
  auto field = rippled_synthetic_seabed(*env, so, 81, 40.0, 3000.0, 3000.0, [](double h) { return h; });
  ASSERT_TRUE(field.has_value());
  auto with_field = std::make_shared<Environment>(*env);
  with_field->seabed = std::move(*field);
  RandomStream rs(auvplan::testing::test_seed("Evaluator.SearchPurpose"));
  std::size_t infeasible = 0, walks_saved = 0, larger_amounts = 0, compared_minima = 0;
  // The search here computes the objectives of infeasible routes too, so that they can be compared
  // with the report's; that skipping them changes nothing else is SearchSkip's test.
  EvaluatorOptions options;
  options.search_skips_infeasible_objectives = false;
  for (const auto& environment : {env, with_field}) {
    auto ev = Evaluator::create(environment, options);
    ASSERT_TRUE(ev);
    auto full_ws = ev->make_workspace();
    auto skip_ws = ev->make_workspace();
    const auto ub = ev->frame().upper_bounds();
    const auto cases = auvplan::testing::scaled_cases(300);
    for (std::uint64_t n = 0; n < cases; ++n) {
      std::vector<double> d(ub.size());
      for (std::size_t i = 0; i < d.size(); ++i) d[i] = rs.uniform(0.0, ub[i]);
      // Half of the routes near the surface, so that many are feasible and clear the seabed.
      if (n % 2 == 0) {
        for (std::size_t i = 2; i < d.size(); i += 3) d[i] = ub[i] * rs.uniform(0.9, 1.0);
      }
      const EvaluationResult& full = ev->evaluate(d, full_ws);
      const EvaluationResult& skip = ev->evaluate(d, skip_ws, EvaluationPurpose::search);
      infeasible += full.feasible() ? 0 : 1;
      EXPECT_TRUE(std::isfinite(full.smoothness)) << n;
      EXPECT_TRUE(std::isnan(skip.smoothness) && std::isnan(skip.p1_rad) && std::isnan(skip.p2_rad)) << n;
      EXPECT_EQ(skip.time_s, full.time_s) << n;
      EXPECT_EQ(skip.danger, full.danger) << n;
      EXPECT_LE(skip.min_clearance_m.lo(), full.min_clearance_m.lo()) << n;
      EXPECT_GE(skip.min_clearance_m.hi(), full.min_clearance_m.hi()) << n;
      EXPECT_EQ(skip.length_m, full.length_m) << n;
      {
        SCOPED_TRACE("case " + std::to_string(n));
        larger_amounts += testing::expect_search_agrees_with_report(skip, full);
      }
      if (environment->seabed && full.min_clearance_m.lo() > -std::numeric_limits<double>::infinity()) {
        // The report walks only the legs that can matter, lowest cheap bound first; its minimum
        // must be exactly the minimum of the kernel's walk over every leg.
        double all_lo = std::numeric_limits<double>::infinity(), all_hi = all_lo;
        const auto pts = full_ws.points();
        for (std::size_t leg = 0; leg + 1 < pts.size(); ++leg) {
          const auto vc = vertical_clearance(*environment->seabed, Segment3{pts[leg], pts[leg + 1]});
          ASSERT_TRUE(vc.has_value()) << n;
          all_lo = std::min(all_lo, vc->min_clearance_m.lo());
          all_hi = std::min(all_hi, vc->min_clearance_m.hi());
        }
        EXPECT_EQ(full.min_clearance_m.lo(), all_lo) << n;
        EXPECT_EQ(full.min_clearance_m.hi(), all_hi) << n;
        ++compared_minima;
      }
      for (std::size_t leg = 0; leg < skip_ws.legs().size(); ++leg) {
        EXPECT_EQ(skip_ws.legs()[leg].time_s, full_ws.legs()[leg].time_s) << n;
        const LegRecord& a = skip_ws.legs()[leg];
        const LegRecord& b = full_ws.legs()[leg];
        if (a.clearance_exact) {
          EXPECT_EQ(a.clearance_m, b.clearance_m) << n;
        }
        EXPECT_LE(a.clearance_m.lo(), b.clearance_m.lo()) << n;
        EXPECT_GE(a.clearance_m.hi(), b.clearance_m.hi()) << n;
        walks_saved += (b.clearance_exact && !a.clearance_exact) ? 1 : 0;
      }
    }
  }
  // Uniform decisions over the whole box: many routes are infeasible, some are not; and the
  // height field makes the search skip some exact walks.
  EXPECT_GT(infeasible, 0u);
  EXPECT_GT(walks_saved, 0u);
  EXPECT_GT(larger_amounts, 0u);  // some legs were decided short without their walk
  EXPECT_GT(compared_minima, 0u);
}

// Routes that hug a height-field seabed (free points from 60 m under it to 100 m over it, or 20 to
// 300 m over it), where
// most legs are left undecided by the node bound and the search decides them by the plane bound
// (docs/evaluator.md §5): the search and a report agree on feasibility, on the violations' kinds
// and legs and on CV = 0; a search seabed amount is >= the report's; and the report is what the
// kernel's walk of every leg gives (each seabed violation's amount is margin - the walk's lower
// bound, the minimum clearance is the minimum over all walks), for a grid with exact and one with
// inexact node differences and for margins 0 and 15 m.
// BetweenSamples::curve (docs/evaluator.md, "Between the samples") on routes hugging a rippled
// seabed with a 15 m margin, a 10 km turning radius and 30 samples: the search and a report agree as in the
// sampled model; the curve mode is stricter (every violation of the sampled model is one of it, so
// a route feasible with the curve is feasible without); and the certificate of the continuous curve
// never refutes the seabed clearance, the depth limits, the pitch or the turning radius of a route
// the curve mode calls feasible (the guarantee the mode exists for). Routes are drawn until enough
// of them are feasible with the curve, and some infeasible with the curve only.
TEST(Evaluator, CurveBetweenSamplesIsStricterAgreesInTheSearchAndTheCertificateConfirmsIt) {
  testing::SyntheticOptions so;
  so.seamount = false;   // every current cell above 900 m is valid
  so.strong_jet = false;  // and passable
  auto env = testing::make_synthetic_environment(so);
  RandomStream rs(auvplan::testing::test_seed("Evaluator.CurveBetweenSamples"));
  // A rippled shelf at 140-260 m (61 x 61 nodes over the region), independent of the currents.
  const std::size_t nodes = 61;
  const double sx = env->region.max_x_m / static_cast<double>(nodes - 1);
  const double sy = env->region.max_y_m / static_cast<double>(nodes - 1);
  std::vector<double> elevation(nodes * nodes);
  for (std::size_t j = 0; j < nodes; ++j) {
    for (std::size_t i = 0; i < nodes; ++i) {
      const double x = static_cast<double>(i) * sx, y = static_cast<double>(j) * sy;
      elevation[j * nodes + i] = -200.0 + 40.0 * std::sin(x / 7000.0) * std::cos(y / 5000.0) + 20.0 * std::sin(x / 23000.0);
    }
  }
  auto field = HeightField::create(0.0, 0.0, sx, sy, nodes, nodes, std::move(elevation));
  ASSERT_TRUE(field.has_value());
  auto with_field = std::make_shared<Environment>(*env);
  with_field->seabed = *field;
  EvaluatorOptions sampled;
  sampled.clearance_margin_m = 15.0;
  sampled.min_turning_radius_m = 10000.0;
  sampled.max_pitch_deg = 20.0;
  sampled.route.samples = 30;  // 20 km legs: the curve strays tens of metres from them
  EvaluatorOptions curve = sampled;
  curve.between_samples = BetweenSamples::curve;
  auto ev_sampled = Evaluator::create(with_field, sampled);
  auto ev_curve = Evaluator::create(with_field, curve);
  ASSERT_TRUE(ev_sampled && ev_curve);
  auto certifier = Certifier::create(with_field, certify_options_for(curve, 0.0));
  ASSERT_TRUE(certifier) << certifier.error().describe();
  auto ws_sampled = ev_sampled->make_workspace();
  auto ws_report = ev_curve->make_workspace();
  auto ws_search = ev_curve->make_workspace();
  const RegionBox& box = with_field->region;
  std::size_t feasible = 0, curve_only = 0, certified = 0;
  std::vector<std::pair<double, std::vector<Vec3>>> candidates;  // feasible with the curve: (clearance, route)
  const std::uint64_t cases = auvplan::testing::scaled_cases(400);
  for (std::uint64_t n = 0; n < cases; ++n) {
    std::vector<Vec3> free(ev_curve->route().free_point_count());
    for (std::size_t k = 0; k < free.size(); ++k) {
      // Along the straight route with a lateral wander (turns from gentle to tight).
      const double f = (static_cast<double>(k) + 1.0) / static_cast<double>(free.size() + 1);
      const Vec3 line = with_field->start + f * (with_field->end - with_field->start);
      Vec3& p = free[k];
      const double wander = n % 3 == 0 ? 30000.0 : 3000.0;
      p.x = std::clamp(line.x + rs.uniform(-wander, wander), box.min_x_m, box.max_x_m);
      p.y = std::clamp(line.y + rs.uniform(-wander, wander), box.min_y_m, box.max_y_m);
      // 5-80 m over the highest seabed within 4 km of the point, so that the legs hug the margin.
      double ground = -std::numeric_limits<double>::infinity();
      for (int a = -4; a <= 4; ++a) {
        for (int b = -4; b <= 4; ++b) {
          const auto g = seabed_elevation(*field, std::clamp(p.x + 1000.0 * a, box.min_x_m, box.max_x_m),
                                          std::clamp(p.y + 1000.0 * b, box.min_y_m, box.max_y_m));
          if (g) ground = std::max(ground, g->hi());
        }
      }
      p.z = std::clamp(ground + rs.uniform(5.0, 80.0), box.min_z_m, box.max_z_m);
    }
    const EvaluationResult without = ev_sampled->evaluate_free_points(free, ws_sampled);
    const EvaluationResult report = ev_curve->evaluate_free_points(free, ws_report);
    const EvaluationResult& search = ev_curve->evaluate_free_points(free, ws_search, EvaluationPurpose::search);
    SCOPED_TRACE("case " + std::to_string(n));
    testing::expect_search_agrees_with_report(search, report);
    // Stricter: the sampled model's violations (kind, leg) are among the curve mode's.
    if (without.violation_count == without.violations.size() && report.violation_count == report.violations.size()) {
      for (const auto& v : without.violations) {
        const bool found = std::any_of(report.violations.begin(), report.violations.end(),
                                       [&](const ConstraintViolation& w) { return w.kind == v.kind && w.leg == v.leg; });
        EXPECT_TRUE(found) << constraint_name(v.kind) << " at leg " << v.leg;
      }
    }
    if (report.feasible()) {
      EXPECT_TRUE(without.feasible());
      ++feasible;
      candidates.push_back({report.min_clearance_m.lo(), free});
    } else if (without.feasible()) {
      ++curve_only;
    }
  }
  // The certificate of the feasible routes closest to the seabed margin (those the allowance decides).
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t c = 0; c < candidates.size() && certified < 25; ++c, ++certified) {
    auto cert = certifier->certify_free_points(candidates[c].second);
    ASSERT_TRUE(cert) << cert.error().describe();
    for (const CertifiedProperty property : {CertifiedProperty::seabed_clearance, CertifiedProperty::depth_limits,
                                             CertifiedProperty::pitch, CertifiedProperty::turning_radius}) {
      EXPECT_NE(cert->at(property).verdict, Verdict::Refuted)
          << "route with clearance " << candidates[c].first << ": " << certified_property_name(property) << " margin ["
          << cert->at(property).margin_m.lo() << ", " << cert->at(property).margin_m.hi() << "]";
    }
  }
  std::printf("[ coverage ] %zu feasible with the curve (%zu certified), %zu infeasible with the curve only\n", feasible,
              certified, curve_only);
  // Both kinds of route occur (at the full size: AUVPLAN_TEST_CASES_SCALE = 0.1 under the sanitizers
  // leaves about one route infeasible with the curve only).
  if (cases >= 400) {
    EXPECT_GE(feasible, 10u);
    EXPECT_GE(curve_only, 10u);
  }
}

TEST(Evaluator, SearchAndReportAgreeOnRoutesHuggingAHeightFieldSeabed) {
  testing::SyntheticOptions so;
  auto env = testing::make_synthetic_environment(so);
  RandomStream rs(auvplan::testing::test_seed("Evaluator.SearchAndReportAgreeHuggingTheSeabed"));
  std::size_t walks_saved = 0, infeasible = 0, feasible = 0, compared_amounts = 0;
  for (const bool integer_nodes : {true, false}) {
    auto field = rippled_synthetic_seabed(*env, so, 61, 60.0, 7000.0, 5000.0, [&](double h) {
      return integer_nodes ? std::round(h) : h + 0.1234567;  // exact node differences, or not
    });
    ASSERT_TRUE(field.has_value());
    EXPECT_EQ(field->exact_node_differences(), integer_nodes);
    auto with_field = std::make_shared<Environment>(*env);
    with_field->seabed = *field;
    for (const double margin : {0.0, 15.0}) {
      EvaluatorOptions options;
      options.clearance_margin_m = margin;
      auto ev = Evaluator::create(with_field, options);
      ASSERT_TRUE(ev);
      auto report_ws = ev->make_workspace();
      auto search_ws = ev->make_workspace();
      const RegionBox& box = with_field->region;
      const std::uint64_t cases = auvplan::testing::scaled_cases(150);
      for (std::uint64_t n = 0; n < cases; ++n) {
        std::vector<Vec3> free(ev->route().free_point_count());
        for (Vec3& p : free) {
          p.x = rs.uniform(box.min_x_m, box.max_x_m);
          p.y = rs.uniform(box.min_y_m, box.max_y_m);
          const auto ground = seabed_elevation(*field, p.x, p.y);
          ASSERT_TRUE(ground.has_value());
          const double offset = n % 2 == 0 ? rs.uniform(-60.0, 100.0) : rs.uniform(20.0, 300.0);
          p.z = std::clamp(ground->midpoint() + offset, box.min_z_m, box.max_z_m);
        }
        const EvaluationResult& full = ev->evaluate_free_points(free, report_ws);
        const EvaluationResult& fast = ev->evaluate_free_points(free, search_ws, EvaluationPurpose::search);
        (full.feasible() ? feasible : infeasible) += 1;
        {
          SCOPED_TRACE("case " + std::to_string(n));
          testing::expect_search_agrees_with_report(fast, full);
        }
        EXPECT_LE(fast.min_clearance_m.lo(), full.min_clearance_m.lo()) << n;
        EXPECT_GE(fast.min_clearance_m.hi(), full.min_clearance_m.hi()) << n;
        // The report against the kernel's walk of every leg.
        const auto pts = report_ws.points();
        std::vector<std::pair<std::size_t, double>> expected_seabed;
        double all_lo = std::numeric_limits<double>::infinity(), all_hi = all_lo;
        for (std::size_t leg = 0; leg + 1 < pts.size(); ++leg) {
          if (pts[leg] == pts[leg + 1]) continue;
          const auto vc = vertical_clearance(*field, Segment3{pts[leg], pts[leg + 1]});
          ASSERT_TRUE(vc.has_value()) << n;
          all_lo = std::min(all_lo, vc->min_clearance_m.lo());
          all_hi = std::min(all_hi, vc->min_clearance_m.hi());
          if (vc->min_clearance_m.lo() < margin) {
            // The amount as the evaluator computes it: under its guard (round to nearest), not in
            // the test process's environment (the hostile-FP run rounds upward here).
            const FpEnvironmentGuard guard;
            expected_seabed.push_back({leg, margin - vc->min_clearance_m.lo()});
          }
        }
        EXPECT_EQ(full.min_clearance_m.lo(), all_lo) << n;
        EXPECT_EQ(full.min_clearance_m.hi(), all_hi) << n;
        if (full.violation_count == full.violations.size()) {  // nothing dropped from the list
          std::vector<std::pair<std::size_t, double>> got;
          for (const auto& v : full.violations) {
            if (v.kind == ConstraintKind::seabed_clearance) got.push_back({v.leg, v.amount});
          }
          EXPECT_EQ(got, expected_seabed) << n;
          ++compared_amounts;
        }
        for (std::size_t leg = 0; leg < search_ws.legs().size(); ++leg) {
          const LegRecord& a = search_ws.legs()[leg];
          const LegRecord& b = report_ws.legs()[leg];
          EXPECT_LE(a.clearance_m.lo(), b.clearance_m.lo()) << n;
          EXPECT_GE(a.clearance_m.hi(), b.clearance_m.hi()) << n;
          walks_saved += (b.clearance_exact && !a.clearance_exact) ? 1 : 0;
        }
      }
    }
  }
  std::printf("[ hugging  ] %zu feasible, %zu infeasible routes; %zu exact walks of the report not made by "
              "the search; report amounts compared on %zu routes\n",
              feasible, infeasible, walks_saved, compared_amounts);
  EXPECT_GT(feasible, 0u);
  EXPECT_GT(infeasible, 0u);
  EXPECT_GT(walks_saved, 0u);
  EXPECT_GT(compared_amounts, 0u);
}

TEST(Evaluator, StraightLegTimeIsLengthOverGroundSpeedWithoutCurrent) {
  auto env = small_environment(4, 1, 1, 0.0, 0.0, 0.0, 0.0);
  env->start = {100, 500, -50};
  env->end = {3900, 500, -50};
  auto ev = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{2000, 500, -50}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  EXPECT_TRUE(r.feasible());
  EXPECT_TRUE(r.time_s.contains(3800.0 / 0.9));
  EXPECT_LT(r.time_s.width(), 1e-9);
  EXPECT_EQ(ws.legs()[0].pieces, 4u);  // one piece per cell crossed
  EXPECT_TRUE(r.length_m.contains(3800.0));
}

TEST(Evaluator, LegThroughASeabedCellBetweenSamplesIsCaught) {
  // Three columns of cells; the bottom layer of the middle column is seabed. Both end points are
  // in water, only the straight leg between them dips into the seabed cell.
  auto env = small_environment(3, 1, 2, 0.2, 0.0, 0.05, 0.1);
  CurrentCell seabed = env->currents.cell(0, 0, 0, 1);  // k = 0 is the deepest layer
  seabed.valid = false;
  env->currents.cells.set(env->currents.index(0, 0, 0, 1), seabed);
  env->start = {100, 500, -120};
  env->end = {2900, 500, -190};
  auto ev = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{1500, 500, -150}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  EXPECT_FALSE(r.feasible());
  EXPECT_TRUE(has_reason(r, ConstraintKind::invalid_current_cell));
  EXPECT_EQ(r.time_s.hi(), std::numeric_limits<double>::infinity());
  // The same leg one layer up is fine.
  env->start.z = -80;
  env->end.z = -90;
  auto ev2 = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev2);
  auto ws2 = ev2->make_workspace();
  EXPECT_TRUE(ev2->evaluate_free_points(free, ws2).feasible());
}

TEST(Evaluator, LegDippingUnderAHeightFieldRidgeBetweenSamplesIsCaught) {
  // Flat seabed at -200 m with a ridge rising to -40 m across the middle of a 3 km leg flown at
  // -60 m: both samples are 140 m above the seabed, the leg between them is not.
  auto env = small_environment(3, 1, 1, 0.1, 0.0, 0.0, 0.0, 1000.0, 300.0);
  std::vector<double> elevation;
  const std::size_t nx = 31, ny = 11;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) elevation.push_back(i == 15 ? -40.0 : -200.0);
  }
  auto field = HeightField::create(0.0, 0.0, 100.0, 100.0, nx, ny, elevation);
  ASSERT_TRUE(field) << field.error().describe();
  env->seabed = std::move(*field);
  env->start = {100, 500, -60};
  env->end = {2900, 500, -60};
  auto ev = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{1500, 500, -60}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  EXPECT_FALSE(r.feasible());
  EXPECT_TRUE(has_reason(r, ConstraintKind::seabed_clearance));
  EXPECT_TRUE(r.min_clearance_m.contains(-20.0));  // exact: -60 - (-40)
  // Flown at -30 m the leg clears the ridge by 10 m, and a 15 m margin is reported as 5 m short.
  env->start.z = env->end.z = -30;
  EvaluatorOptions o = straight_leg_options();
  o.clearance_margin_m = 15.0;
  auto ev2 = Evaluator::create(env, o);
  ASSERT_TRUE(ev2);
  auto ws2 = ev2->make_workspace();
  const std::vector<Vec3> free2 = {{1500, 500, -30}};
  const EvaluationResult& r2 = ev2->evaluate_free_points(free2, ws2);
  EXPECT_TRUE(r2.min_clearance_m.contains(10.0));
  ASSERT_TRUE(has_reason(r2, ConstraintKind::seabed_clearance));
  for (const auto& v : r2.violations) {
    if (v.kind == ConstraintKind::seabed_clearance) {
      EXPECT_NEAR(v.amount, 5.0, 1e-9);
    }
  }
}

TEST(Evaluator, HazardPassedBetweenSamplesIsCaught) {
  auto env = small_environment(60, 1, 1, 0.0, 0.0, 0.0, 0.0);  // 60 km long, no current
  env->start = {500, 500, -50};
  env->end = {59500, 500, -50};
  Hazard h;
  h.centre = {30000, 1500, -50};  // 1 km beside the middle of the leg, 29 km from both ends
  h.uncertainty_radius_m = 500;
  env->hazards.push_back(h);
  auto ev = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{30000, 500, -50}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  EXPECT_EQ(r.danger.hi(), 1.0);  // the leg passes within 1 km of the centre: within l_min of the ball
  // Per-point danger at the two samples would have been H(29 km - r) = 0.
  EXPECT_GT(r.danger.lo(), 0.9);  // even the best case (source pushed 0.5 km away): H(1.5 km) = 1
}

TEST(Evaluator, StrongHeadCurrentGivesInfiniteUpperTimeWithReason) {
  auto env = small_environment(4, 1, 1, 1.0, kPi, 0.1, 0.2);  // 0.9-1.1 m/s against the track
  env->start = {100, 500, -50};
  env->end = {3900, 500, -50};
  auto ev = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{2000, 500, -50}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  EXPECT_FALSE(r.feasible());
  EXPECT_TRUE(has_reason(r, ConstraintKind::impassable_leg));
  EXPECT_EQ(r.time_s.hi(), std::numeric_limits<double>::infinity());
  EXPECT_GT(r.constraint_violation, 0.0);
}

TEST(Evaluator, AdversarialRealisationsReachTheTimeBoundsButNeverCrossThem) {
  // One straight, climbing leg through 4 x 3 x 2 cells of identical boxes: the worst and best
  // realisations (found by a dense search over the box for this leg's direction) give times equal
  // to T+ and T- up to rounding, and never outside.
  const double m = 0.5, a = 2.5, phi = 0.1, theta = 0.4;
  auto env = small_environment(4, 3, 2, m, a, phi, theta);
  env->start = {150, 170, -190};
  env->end = {3850, 2790, -20};
  auto ev = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{2000, 1500, -100}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  ASSERT_TRUE(std::isfinite(r.time_s.hi()));
  const Interval time = r.time_s;
  const Vec3 d = env->end - env->start;
  const double len = norm(d);
  double best_g = 0.0, worst_g = 1e300, best_e = 0, best_n = 0, worst_e = 0, worst_n = 0;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      const double mm = m - phi + 2 * phi * i / 400.0;
      const double aa = a - theta + 2 * theta * j / 400.0;
      const double ce = mm * std::cos(aa), cn = mm * std::sin(aa);
      const double g = realised_ground_speed(ce, cn, d.x / len, d.y / len, 0.9);
      if (g > best_g) { best_g = g; best_e = ce; best_n = cn; }
      if (g < worst_g) { worst_g = g; worst_e = ce; worst_n = cn; }
    }
  }
  Realisation worst = nominal_realisation(*ev), best = nominal_realisation(*ev);
  for (std::size_t c = 0; c < worst.current_east_mps.size(); ++c) {
    worst.current_east_mps[c] = worst_e;
    worst.current_north_mps[c] = worst_n;
    best.current_east_mps[c] = best_e;
    best.current_north_mps[c] = best_n;
  }
  const double t_worst = ev->evaluate_realisation_free_points(free, worst, ws).time_s;
  const double t_best = ev->evaluate_realisation_free_points(free, best, ws).time_s;
  EXPECT_LE(t_worst, time.hi() * (1 + 1e-12));
  EXPECT_GE(t_best, time.lo() * (1 - 1e-12));
  EXPECT_NEAR(t_worst, time.hi(), 1e-5 * time.hi());  // the grid search resolution
  EXPECT_NEAR(t_best, time.lo(), 1e-5 * time.lo());
}

TEST(Evaluator, LegAlongACellFaceUsesBothCells) {
  // The leg runs exactly on the face y = 1000 between row 0 (still water) and row 1 (head current).
  auto env = small_environment(4, 2, 1, 0.0, 0.0, 0.0, 0.0);
  for (std::size_t i = 0; i < 4; ++i) {
    CurrentCell c = env->currents.cell(0, 0, 1, i);
    c.speed_mps = Interval(0.5, 0.5);
    c.direction_rad = Interval(kPi, kPi);
    env->currents.cells.set(env->currents.index(0, 0, 1, i), c);
  }
  env->start = {100, 1000, -50};
  env->end = {3900, 1000, -50};
  auto ev = Evaluator::create(env, straight_leg_options());
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{2000, 1000, -50}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  EXPECT_TRUE(r.time_s.contains(3800.0 / 0.9));  // in row 0
  EXPECT_TRUE(r.time_s.contains(3800.0 / 0.4));  // in row 1
}

// The time pass queues a leg's cell pieces and bounds their cells in one loop; a full queue is
// emptied early and a box of more cells than it holds is bounded in parts. None of that may change
// a bit of any result: a queue of one cell (every piece flushed alone, every multi-cell box in
// parts) against the default, on the synthetic map (steady and time-varying) and on a grid whose
// edges crowd so closely that a diagonal leg's crossings cannot be ordered (one box of
// thousands of cells, more than the default queue holds).
TEST(Evaluator, QueueSizeDoesNotChangeAnyResult) {
  auto crowded = small_environment(2, 2, 1, 0.3, 0.4, 0.05, 0.1);
  {
    // 60 extra edges within 1e-11 m of x = 1000 and of y = 1000: the diagonal leg meets them all
    // within parameter differences far below the crossings' +-1e-15 enclosures.
    CurrentGrid& g = crowded->currents;
    std::vector<double> xe = {0.0, 1000.0};
    for (int k = 1; k <= 60; ++k) xe.push_back(std::nextafter(xe.back(), 2000.0));
    xe.push_back(2000.0);
    std::vector<double> ye = xe;
    const std::size_t nx = xe.size() - 1, ny = ye.size() - 1;
    g.x_edges_m = xe;
    g.y_edges_m = ye;
    // Currents that differ from cell to cell, so that the box's bounds depend on every cell.
    CurrentCell c = g.cell(0, 0, 0, 0);
    g.cells = {};
    for (std::size_t n = 0; n < nx * ny; ++n) {
      const double m = 0.1 + 0.4 * static_cast<double>((n * 7919) % 101) / 100.0;
      const double a = 0.06 * static_cast<double>((n * 104729) % 103);
      c.east_mps = m * std::cos(a);
      c.north_mps = m * std::sin(a);
      c.speed_mps = Interval(m - 0.05, m + 0.05);
      c.direction_rad = Interval(a - 0.1, a + 0.1);
      g.cells.push_back(c);
    }
    // The last cell of the corner box in the walk's order (k, j, i), which is also the cell of
    // the leg's second half, has the strongest current (a head current): the box's bounds depend
    // on it, so a part of the box left out would show.
    c.east_mps = -0.55;
    c.north_mps = -0.55;
    c.speed_mps = Interval(0.75, 0.8);
    c.direction_rad = Interval(-0.75 * kPi - 0.05, -0.75 * kPi + 0.05);
    g.cells.set(g.index(0, 0, 61, 61), c);
    crowded->start = {10.0, 10.0, -50.0};
    crowded->end = {1990.0, 1990.0, -50.0};
  }
  auto same_results = [](const EvaluationResult& a, const EvaluatorWorkspace& wa, const EvaluationResult& b,
                          const EvaluatorWorkspace& wb) {
    ASSERT_EQ(a.time_s.lo(), b.time_s.lo());
    ASSERT_EQ(a.time_s.hi(), b.time_s.hi());
    ASSERT_EQ(a.constraint_violation, b.constraint_violation);
    ASSERT_EQ(a.violation_count, b.violation_count);
    ASSERT_EQ(a.violations.size(), b.violations.size());
    for (std::size_t v = 0; v < a.violations.size(); ++v) {
      EXPECT_EQ(a.violations[v].kind, b.violations[v].kind);
      EXPECT_EQ(a.violations[v].leg, b.violations[v].leg);
      EXPECT_EQ(a.violations[v].amount, b.violations[v].amount);
    }
    ASSERT_EQ(wa.legs().size(), wb.legs().size());
    for (std::size_t leg = 0; leg < wa.legs().size(); ++leg) {
      const LegRecord& x = wa.legs()[leg];
      const LegRecord& y = wb.legs()[leg];
      ASSERT_EQ(x.time_s.lo(), y.time_s.lo()) << "leg " << leg;
      ASSERT_EQ(x.time_s.hi(), y.time_s.hi()) << "leg " << leg;
      ASSERT_EQ(x.arrival_s.lo(), y.arrival_s.lo()) << "leg " << leg;
      ASSERT_EQ(x.arrival_s.hi(), y.arrival_s.hi()) << "leg " << leg;
      ASSERT_EQ(x.pieces, y.pieces) << "leg " << leg;
    }
  };
  testing::SyntheticOptions so;
  const std::shared_ptr<Environment> maps[2] = {
      testing::make_synthetic_environment(so), testing::make_time_varying_environment(so, 12, 10.0 * 3600.0, 0.0, 0.7)};
  RandomStream rs(auvplan::testing::test_seed("Evaluator.QueueSize"));
  for (const auto& env : maps) {
    auto ev = Evaluator::create(env, {});
    ASSERT_TRUE(ev);
    auto queued = ev->make_workspace();
    auto single = ev->make_workspace(1);
    const auto ub = ev->decision_upper_bounds();
    const std::uint64_t cases = auvplan::testing::scaled_cases(200);
    for (std::uint64_t n = 0; n < cases; ++n) {
      std::vector<double> d(ub.size());
      for (std::size_t i = 0; i < d.size(); ++i) d[i] = rs.uniform(0.0, ub[i]);
      for (const EvaluationPurpose purpose : {EvaluationPurpose::report, EvaluationPurpose::search}) {
        const EvaluationResult a = ev->evaluate(d, queued, purpose);
        const EvaluationResult& b = ev->evaluate(d, single, purpose);
        SCOPED_TRACE("case " + std::to_string(n));
        same_results(a, queued, b, single);
      }
    }
  }
  // The corner leg: its unordered crossings make one box of 61 x 61 cells or more.
  auto ev = Evaluator::create(crowded, straight_leg_options());
  ASSERT_TRUE(ev);
  auto queued = ev->make_workspace();
  auto single = ev->make_workspace(1);
  const std::vector<Vec3> free = {{1000.0, 1000.0, -50.0}};
  const EvaluationResult a = ev->evaluate_free_points(free, queued);
  const EvaluationResult& b = ev->evaluate_free_points(free, single);
  same_results(a, queued, b, single);
  EXPECT_TRUE(a.feasible());
  // The cell before the corner, the box of the crossings there (62 x 62 cells: more than the
  // default queue holds, so it is bounded in parts), the cell after.
  EXPECT_EQ(queued.legs()[0].pieces, 3u);
  const RealisedValues nominal = ev->evaluate_realisation_free_points(free, nominal_realisation(*ev), single);
  EXPECT_TRUE(a.time_s.contains(nominal.time_s)) << a.time_s.lo() << " " << a.time_s.hi() << " " << nominal.time_s;
}

TEST(Evaluator, ReportsPitchRegionDepthAndOutsideGridWithAmounts) {
  auto env = small_environment(4, 4, 4, 0.1, 0.0, 0.0, 0.0);
  env->start = {100, 100, -10};
  env->end = {300, 100, -300};  // 200 m horizontally, 290 m down: pitch 55 deg
  EvaluatorOptions o = straight_leg_options();
  o.min_depth_m = 20.0;
  auto ev = Evaluator::create(env, o);
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<Vec3> free = {{200, 100, -100}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  ASSERT_FALSE(r.feasible());
  bool pitch = false, shallow = false;
  for (const auto& v : r.violations) {
    if (v.kind == ConstraintKind::pitch_limit) {
      pitch = true;
      EXPECT_NEAR(v.amount, std::atan2(290.0, 200.0) - kPi / 6, 1e-9);
    }
    if (v.kind == ConstraintKind::min_depth) {
      shallow = true;
      EXPECT_NEAR(v.amount, 10.0, 1e-12);
      EXPECT_EQ(v.leg, 0u);
    }
  }
  EXPECT_TRUE(pitch);
  EXPECT_TRUE(shallow);
  // A route leaving the region and the current grid.
  auto env2 = small_environment(4, 4, 4, 0.1, 0.0, 0.0, 0.0);
  env2->start = {100, 100, -50};
  env2->end = {3900, 100, -50};
  auto ev2 = Evaluator::create(env2, {});
  ASSERT_TRUE(ev2);
  auto ws2 = ev2->make_workspace();
  const std::vector<Vec3> out = {{2000, -3000, -50}, {2000, -3000, -50}, {2500, -3000, -50}, {3000, -3000, -50}};
  const EvaluationResult& r2 = ev2->evaluate_free_points(out, ws2);
  EXPECT_TRUE(has_reason(r2, ConstraintKind::region_bounds));
  EXPECT_TRUE(has_reason(r2, ConstraintKind::outside_current_grid));
}

TEST(Evaluator, WrongDecisionSizeOrNonFiniteIsInfeasibleNotAnError) {
  auto env = small_environment(4, 4, 4, 0.1, 0.0, 0.0, 0.0);
  env->start = {100, 100, -50};
  env->end = {3900, 3900, -50};
  auto ev = Evaluator::create(env, {});
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const std::vector<double> short_decision(5, 1.0);
  EXPECT_TRUE(has_reason(ev->evaluate(short_decision, ws), ConstraintKind::invalid_decision));
  std::vector<double> nan_decision(12, 1.0);
  nan_decision[3] = std::nan("");
  EXPECT_TRUE(has_reason(ev->evaluate(nan_decision, ws), ConstraintKind::invalid_decision));
}

TEST(Evaluator, RejectsBadEnvironmentsWithNamedFields) {
  auto env = small_environment(2, 2, 2, 0.1, 0.0, 0.0, 0.0);
  env->auv_speed_mps = 0.0;
  auto ev = Evaluator::create(env, {});
  ASSERT_FALSE(ev);
  EXPECT_EQ(ev.error().field, "auv_speed_mps");
  auto env2 = small_environment(2, 2, 2, 0.1, 0.0, 0.0, 0.0);
  env2->currents.cells.pop_back();
  auto ev2 = Evaluator::create(env2, {});
  ASSERT_FALSE(ev2);
  EXPECT_EQ(ev2.error().field, "cells");
  EvaluatorOptions o;
  o.max_pitch_deg = 0.0;
  EXPECT_FALSE(Evaluator::create(small_environment(2, 2, 2, 0.1, 0, 0, 0), o));
}

TEST(Evaluator, ArrivalWindowsGrowLegByLeg) {
  auto env = testing::make_synthetic_environment();
  auto ev = Evaluator::create(env, {});
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  std::vector<Vec3> free = {{100000, 90000, -200}, {170000, 160000, -300}, {240000, 230000, -250}, {300000, 280000, -100}};
  const EvaluationResult& r = ev->evaluate_free_points(free, ws);
  ASSERT_TRUE(std::isfinite(r.time_s.hi()));
  const auto legs = ws.legs();
  for (std::size_t i = 1; i < legs.size(); ++i) {
    EXPECT_GE(legs[i].arrival_s.lo(), legs[i - 1].arrival_s.lo());
    EXPECT_GE(legs[i].arrival_s.hi(), legs[i - 1].arrival_s.hi());
  }
  EXPECT_LE(legs.back().arrival_s.hi(), r.time_s.hi());
}

// ---- time-window lookup (docs/evaluator.md#time-varying-currents) ----

CurrentGrid three_snapshot_grid() {
  CurrentGrid g;
  g.x_edges_m = {0, 1};
  g.y_edges_m = {0, 1};
  g.z_edges_m = {-1, 0};
  g.times_s = {0, 100, 200};
  // Bounds exact in binary32, so that the stored boxes are these (the grid stores floats rounded
  // outwards, packed_current_cells.hpp).
  g.cells.push_back({0, 0, Interval(0.125, 0.25), Interval(3.0, 3.125), true});
  g.cells.push_back({0, 0, Interval(0.3125, 0.375), Interval(-3.125, -3.0), true});  // across -pi from snapshot 0
  g.cells.push_back({0, 0, Interval(0.5, 0.625), Interval(0.0, 0.125), true});
  return g;
}

TEST(CurrentWindow, SingleSnapshotIsReturnedUnchanged) {
  CurrentGrid g = three_snapshot_grid();
  g.times_s = {0};
  g.cells.resize(1);
  const CurrentBox b = current_box_over_window(g, 0, 0, 0, Interval(-1e9, 1e9));
  EXPECT_EQ(b.speed_mps, Interval(0.125, 0.25));
  EXPECT_EQ(b.direction_rad, Interval(3.0, 3.125));
  EXPECT_TRUE(b.valid);
}

TEST(CurrentWindow, HullCoversTheSnapshotsInForceAndUnwrapsDirections) {
  const CurrentGrid g = three_snapshot_grid();
  const CurrentBox only_first = current_box_over_window(g, 0, 0, 0, Interval(0, 40));
  EXPECT_EQ(only_first.speed_mps, Interval(0.125, 0.25));
  const CurrentBox first_two = current_box_over_window(g, 0, 0, 0, Interval(40, 60));
  EXPECT_EQ(first_two.speed_mps.lo(), 0.125);
  EXPECT_EQ(first_two.speed_mps.hi(), 0.375);
  // -3.125..-3.0 unwrapped next to 3.0..3.125 is 3.16..3.28: the hull is about [3.0, 3.29], not [-3.1, 3.1].
  EXPECT_LT(first_two.direction_rad.width(), 0.3);
  EXPECT_TRUE(first_two.direction_rad.contains(-3.05 + 2 * kPi));
  const CurrentBox late = current_box_over_window(g, 0, 0, 0, Interval(170, 1000));
  EXPECT_EQ(late.speed_mps, Interval(0.5, 0.625));
  const CurrentBox boundary = current_box_over_window(g, 0, 0, 0, Interval(150, 150));  // on b_2 exactly
  EXPECT_EQ(boundary.speed_mps.lo(), 0.3125);
  EXPECT_EQ(boundary.speed_mps.hi(), 0.625);
}

// ---- smoothness and turning (docs/design/algorithms.md#sec-7) ----

TEST(Smoothness, HandCasesForP1AndPitchP2) {
  EvaluatorOptions o;
  o.min_turning_radius_m = 0.0;
  const std::vector<Vec3> square = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  auto s = evaluation_detail::route_smoothness(square, o);
  EXPECT_NEAR(s.p1_rad, kPi, 1e-12);
  EXPECT_NEAR(s.p2_rad, 0.0, 1e-12);
  const std::vector<Vec3> ramp = {{0, 0, 0}, {10, 0, 0}, {20, 0, 10}, {30, 0, 10}};
  s = evaluation_detail::route_smoothness(ramp, o);
  EXPECT_NEAR(s.p1_rad, 0.0, 1e-12);
  EXPECT_NEAR(s.p2_rad, kPi / 2, 1e-12);  // up 45 deg, down 45 deg
  // Heading wrap: from 170 deg to -170 deg is a 20 deg turn, not 340.
  const double a = 170 * kPi / 180;
  const std::vector<Vec3> wrap = {{0, 0, 0}, {std::cos(a), std::sin(a), 0}, {std::cos(a) + std::cos(-a), std::sin(a) + std::sin(-a), 0}};
  s = evaluation_detail::route_smoothness(wrap, o);
  EXPECT_NEAR(s.p1_rad, 20 * kPi / 180, 1e-12);
  // A zero-length leg carries the previous heading.
  const std::vector<Vec3> repeated = {{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  s = evaluation_detail::route_smoothness(repeated, o);
  EXPECT_NEAR(s.p1_rad, kPi / 2, 1e-12);
}

TEST(Smoothness, LiteralP2FlipsWhereThePitchVersionDoesNot) {
  EvaluatorOptions o;
  o.min_turning_radius_m = 0.0;
  // Level legs heading north-east then south-east: no pitch change; the seed's atan2(dy, dz) jumps by pi.
  const std::vector<Vec3> pts = {{0, 0, 0}, {10, 10, 0}, {20, 0, 0}};
  auto pitch = evaluation_detail::route_smoothness(pts, o);
  EXPECT_NEAR(pitch.p2_rad, 0.0, 1e-12);
  o.vertical_smoothness = VerticalSmoothness::literal;
  auto literal = evaluation_detail::route_smoothness(pts, o);
  EXPECT_NEAR(literal.p2_rad, kPi, 1e-12);
}

TEST(TurningRadius, HairpinBetweenShortLegsIsReported) {
  EvaluatorOptions o;
  o.min_turning_radius_m = 50.0;
  const std::vector<Vec3> zero(3);
  std::vector<std::pair<std::size_t, double>> found;
  const std::vector<Vec3> gentle = {{0, 0, 0}, {1000, 0, 0}, {2000, 100, 0}};
  evaluation_detail::check_turning(gentle, zero, zero, o, [&](std::size_t s, double v) { found.emplace_back(s, v); });
  EXPECT_TRUE(found.empty());
  const std::vector<Vec3> hairpin = {{0, 0, 0}, {100, 0, 0}, {0, 10, 0}};
  evaluation_detail::check_turning(hairpin, zero, zero, o, [&](std::size_t s, double v) { found.emplace_back(s, v); });
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].first, 1u);
  EXPECT_GT(found[0].second, 0.0);
}

}  // namespace
}  // namespace auvplan
