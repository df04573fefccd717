// Time-varying currents in the evaluator (docs/evaluator.md "Time-varying currents").
#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <utility>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "support/evaluator_enclosure.hpp"
#include "support/synthetic_environment.hpp"

namespace auvplan {
namespace {

std::uint64_t mix(std::uint64_t h, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  for (int b = 0; b < 8; ++b) {
    h ^= (bits >> (8 * b)) & 0xffu;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// FNV-1a over the bits of time, danger, clearance and CV of 300 fixed routes.
std::uint64_t result_hash(const std::shared_ptr<Environment>& env, const EvaluatorOptions& options) {
  auto ev = Evaluator::create(env, options);
  EXPECT_TRUE(ev);
  auto ws = ev->make_workspace();
  RandomStream rs(20260611);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (int n = 0; n < 300; ++n) {
    std::vector<double> d;
    {
      const FpEnvironmentGuard fixture_guard;  // the same routes in every rounding mode (hostile-FP runs)
      d = testing::random_decision(*ev, rs);
    }
    const EvaluationResult& r = ev->evaluate(d, ws);
    for (double v : {r.time_s.lo(), r.time_s.hi(), r.danger.lo(), r.danger.hi(), r.min_clearance_m.lo(),
                     r.min_clearance_m.hi(), r.constraint_violation}) {
      h = mix(h, v);
    }
  }
  return h;
}

// Known answers recorded with the snapshot-only evaluator (commit d7e0b5b: the plain-double fast
// paths of evaluator.md §10, before the time propagation of docs/evaluator.md#time-varying-currents was merged): with one snapshot the
// time-varying evaluator must give bit-identical results. (Commit e0b6702, before the fast paths,
// gave 0xff72316fdb9d2a0d / 0x49ee7101b4d28a4c: the fast ground-speed bound moves enclosures by
// about 1e-14 relative, evaluator.md §10. Commit 55de2b2, before the grid stored its cells in
// binary32, gave 0x0d865dc34cd68699 / 0x6f72c59259e146b2; the values below are what 55de2b2 gives
// when its cells are rounded as PackedCurrentCells rounds them, bounds outwards, nominal to
// nearest, and Map 1's box built around the rounded nominal: so the change is exactly that.)
TEST(EvaluatorTimeVarying, OneSnapshotIsBitIdenticalToTheSnapshotEvaluator) {
  const std::uint64_t synthetic = result_hash(testing::make_synthetic_environment(), EvaluatorOptions{});
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc);
  sc->route.check_curve_between_samples = false;  // the known answer is the sampled model's
  auto env = build_environment(*sc);
  ASSERT_TRUE(env);
  const std::uint64_t map1 =
      result_hash(std::make_shared<Environment>(std::move(*env)), evaluator_options_for(*sc));
  std::printf("[ hashes   ] synthetic 0x%016" PRIx64 " map1 0x%016" PRIx64 "\n", synthetic, map1);
  EXPECT_EQ(synthetic, 0x31fa7e9bed267b83ULL);
  EXPECT_EQ(map1, 0xcc07e69d2c496b0eULL);
}

// A grid with several identical snapshots takes the time-varying path (windows, pairs, hulls on
// demand) and must give exactly the steady result: hulls of equal boxes are those boxes.
TEST(EvaluatorTimeVarying, IdenticalSnapshotsReproduceTheSteadyResultExactly) {
  auto steady = testing::make_synthetic_environment();
  auto repeated = std::make_shared<Environment>(*steady);
  CurrentGrid& g = repeated->currents;
  const PackedCurrentCells one = g.cells;
  g.times_s = {0.0, 4.0 * 3600.0, 8.0 * 3600.0, 12.0 * 3600.0, 16.0 * 3600.0};
  g.cells.clear();
  for (std::size_t s = 0; s < g.times_s.size(); ++s) {
    for (std::size_t n = 0; n < one.size(); ++n) g.cells.push_back(one[n]);  // re-packing a packed cell is exact
  }
  auto a = Evaluator::create(steady, {});
  auto b = Evaluator::create(repeated, {});
  ASSERT_TRUE(a && b);
  ASSERT_TRUE(b->currents().time_varying());
  auto wa = a->make_workspace();
  auto wb = b->make_workspace();
  RandomStream rs(testing::test_seed("EvaluatorTimeVarying.IdenticalSnapshots"));
  std::size_t finite = 0;
  for (int n = 0; n < 300; ++n) {
    const std::vector<double> d = testing::random_decision(*a, rs);
    const EvaluationResult& ra = a->evaluate(d, wa);
    const EvaluationResult& rb = b->evaluate(d, wb);
    ASSERT_EQ(ra.time_s.lo(), rb.time_s.lo()) << n;
    ASSERT_EQ(ra.time_s.hi(), rb.time_s.hi()) << n;
    ASSERT_EQ(ra.danger.lo(), rb.danger.lo()) << n;
    ASSERT_EQ(ra.constraint_violation, rb.constraint_violation) << n;
    finite += std::isfinite(ra.time_s.hi()) ? 1 : 0;
  }
  EXPECT_GT(finite, 100u);
}

TEST(CurrentModelTime, SnapshotSpansFollowTheNearestSnapshotRuleWithEnclosedBoundaries) {
  auto env = testing::make_synthetic_environment();
  CurrentGrid& g = env->currents;
  const PackedCurrentCells one = g.cells;
  g.times_s = {0.0, 100.0, 300.0};  // supports (-inf, 50), [50, 200), [200, +inf)
  g.cells.clear();
  for (int s = 0; s < 3; ++s) {
    for (std::size_t n = 0; n < one.size(); ++n) g.cells.push_back(one[n]);
  }
  auto model = CurrentModel::create(g);
  ASSERT_TRUE(model);
  auto span = [&](double lo, double hi) {
    const SnapshotSpan s = model->snapshots_over(Interval(lo, hi));
    return std::pair<std::size_t, std::size_t>(s.first, s.last);
  };
  using P = std::pair<std::size_t, std::size_t>;
  EXPECT_EQ(span(-1e9, 10.0), P(0, 0));
  EXPECT_EQ(span(60.0, 70.0), P(1, 1));
  EXPECT_EQ(span(40.0, 60.0), P(0, 1));
  EXPECT_EQ(span(50.0, 50.0), P(0, 1));  // on a boundary: both snapshots (the boundary is enclosed)
  EXPECT_EQ(span(0.0, 1000.0), P(0, 2));
  EXPECT_EQ(span(250.0, 1e12), P(2, 2));  // the last snapshot persists after the data
  EXPECT_EQ(model->snapshot_at(49.0), 0u);
  EXPECT_EQ(model->snapshot_at(51.0), 1u);
  EXPECT_EQ(model->snapshot_at(199.0), 1u);
  EXPECT_EQ(model->snapshot_at(201.0), 2u);
  EXPECT_EQ(model->snapshot_at(-1e12), 0u);
  EXPECT_EQ(model->support_end_s(0), 50.0);
  EXPECT_TRUE(std::isinf(model->support_end_s(2)));
}

// trig_over for three or more snapshots assembles the box from the snapshots' pre-computed
// enclosures; it must equal the direct computation make_current_box_trig(hull_of_boxes(...)).
TEST(CurrentModelTime, LongSpanHullsEqualTheDirectComputation) {
  auto env = testing::make_time_varying_environment({}, 12, 3600.0, 0.0, 0.9);  // turns past pi: both paths
  auto model = CurrentModel::create(env->currents);
  ASSERT_TRUE(model);
  const std::size_t cells = model->cell_count();
  RandomStream rs(testing::test_seed("CurrentModelTime.LongSpans"));
  std::size_t compared = 0;
  for (int n = 0; n < 20000; ++n) {
    const std::size_t cell = rs.uniform_index(cells);
    const std::size_t first = rs.uniform_index(10);
    const std::size_t last = std::min<std::size_t>(11, first + 2 + rs.uniform_index(6));
    if (first == 0 && last == 11) continue;
    std::vector<CurrentBox> boxes;
    for (std::size_t s = first; s <= last; ++s) boxes.push_back(model->snapshot_box(s, cell));
    const CurrentBox hull = hull_of_boxes(boxes.data(), boxes.size(), 1);
    if (!hull.valid) continue;
    const CurrentBoxTrig direct = make_current_box_trig(hull.speed_mps, hull.direction_rad, hull.valid);
    CurrentBoxTrig scratch;
    const CurrentBoxTrig& t = model->trig_over(cell, SnapshotSpan{first, last}, scratch);
    ASSERT_EQ(t.speed_lo_mps, direct.speed_lo_mps);
    ASSERT_EQ(t.speed_hi_mps, direct.speed_hi_mps);
    for (auto [a, b] : {std::pair{t.cos_lo, direct.cos_lo}, std::pair{t.sin_lo, direct.sin_lo},
                        std::pair{t.cos_hi, direct.cos_hi}, std::pair{t.sin_hi, direct.sin_hi}}) {
      ASSERT_EQ(a.lo(), b.lo());
      ASSERT_EQ(a.hi(), b.hi());
    }
    ASSERT_EQ(t.arc, direct.arc);
    ASSERT_EQ(t.narrow_trig, direct.narrow_trig);
    ASSERT_EQ(t.cos_lo_mid, direct.cos_lo_mid);
    ++compared;
  }
  EXPECT_GT(compared, 10000u);
}

// A strait 100 km long with a uniform eastward current of 0.6 m/s that reverses (westward) at
// t = 33 h, 6-hourly snapshots; the route runs east; departures allowed in [0, 48 h].
std::shared_ptr<Environment> reversing_strait() {
  auto env = std::make_shared<Environment>();
  env->name = "reversing-strait";
  env->region = {0.0, 100000.0, 0.0, 20000.0, -100.0, 0.0};
  env->start = {5000.0, 10000.0, -50.0};
  env->end = {95000.0, 10000.0, -50.0};
  env->auv_speed_mps = 0.9;
  CurrentGrid& g = env->currents;
  for (int i = 0; i <= 10; ++i) g.x_edges_m.push_back(10000.0 * i);
  g.y_edges_m = {0.0, 10000.0, 20000.0};
  g.z_edges_m = {-100.0, 0.0};
  for (int s = 0; s <= 16; ++s) {
    const double t = 6.0 * 3600.0 * s;
    g.times_s.push_back(t);
    const double east = t < 33.0 * 3600.0 ? 0.6 : -0.6;
    for (int c = 0; c < 20; ++c) {
      CurrentCell cell;
      cell.valid = true;
      cell.east_mps = east;
      cell.speed_mps = Interval(0.55, 0.65);
      const double dir = east > 0.0 ? 0.0 : std::numbers::pi;
      cell.direction_rad = Interval(dir - 0.1, dir + 0.1);
      g.cells.push_back(cell);
    }
  }
  return env;
}

TEST(DepartureChoice, PlannerDepartsBeforeAStrongCurrentReverses) {
  auto env = reversing_strait();
  Scenario sc;
  sc.name = "reversing-strait";
  sc.depth_min_m = 0.0;
  sc.depth_max_m = 100.0;
  sc.route.free_control_points = 2;
  sc.route.samples = 40;
  sc.departure.earliest_s = 0.0;
  sc.departure.latest_s = 48.0 * 3600.0;
  PlanRequest request;
  request.optimiser.seed = testing::test_seed("DepartureChoice.Reversal", 11);
  request.optimiser.population_size = 16;
  request.optimiser.budget.max_iterations = 60;
  auto plan = plan_routes_in(sc, env, request);
  ASSERT_TRUE(plan) << plan.error().describe();
  ASSERT_TRUE(plan->evaluator->departure_is_decision());
  const PlannedRoute* chosen = nullptr;
  for (const PlannedRoute& r : plan->routes) {
    if (r.chosen) chosen = &r;
  }
  ASSERT_NE(chosen, nullptr);
  ASSERT_TRUE(chosen->evaluation.feasible());
  const double departure = chosen->departure_s;
  const double t_hi = chosen->evaluation.time_s.hi();
  std::printf("[ departure] chosen %.0f s (%.2f h), T = [%.0f, %.0f] s, arrival by %.2f h\n", departure,
              departure / 3600.0, chosen->evaluation.time_s.lo(), t_hi, (departure + t_hi) / 3600.0);
  // In the favourable part: the whole trip ends before the reversal (33 h).
  EXPECT_LT(departure + t_hi, 33.0 * 3600.0);
  // The same route departing in the adverse part (36 h, 42 h, 48 h) is proven slower.
  const std::vector<Vec3> free(chosen->control_points.begin() + 3, chosen->control_points.end() - 3);
  auto ws = plan->evaluator->make_workspace();
  for (double late_h : {36.0, 42.0, 48.0}) {
    const EvaluationResult& late = plan->evaluator->evaluate_free_points(free, late_h * 3600.0, ws);
    EXPECT_GT(late.time_s.lo(), t_hi) << "departing at " << late_h << " h";
  }
}

// Monte Carlo on a time-varying grid: truncated draws with the planned phi and theta lie in every
// snapshot's box, so every realisation's time lies in the planned interval.
TEST(MonteCarloTime, TruncatedTimeConsistentRealisationsStayInsideThePlannedInterval) {
  auto env = testing::make_time_varying_environment();
  auto ev = Evaluator::create(env, {});
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  RandomStream rs(testing::test_seed("MonteCarloTime.Truncated"));
  std::size_t routes = 0;
  for (int attempt = 0; attempt < 400 && routes < 5; ++attempt) {
    const std::vector<double> d = testing::random_decision(*ev, rs);
    const EvaluationResult r = ev->evaluate(d, ws);
    if (!r.feasible() || !std::isfinite(r.time_s.hi())) continue;
    ++routes;
    std::vector<Vec3> free(ev->route().free_point_count());
    ev->frame().to_local(d, free);
    robustness::MonteCarloOptions mc;
    mc.samples = 200;
    mc.truncate = true;
    mc.phi_mps = 0.05;
    mc.theta_deg = 10.0;
    auto rob = robustness::assess_route(*ev, free, r.time_s, r.danger, mc, routes);
    ASSERT_TRUE(rob) << rob.error().describe();
    EXPECT_EQ(rob->passable, mc.samples);
    EXPECT_EQ(rob->inside_planned, mc.samples) << "route " << routes;
  }
  EXPECT_EQ(routes, 5u);
}

}  // namespace
}  // namespace auvplan
