// Monte Carlo robustness (docs/design/algorithms.md#sec-8-5): the sampler's statistics, truncation, the 100 %
// inside-the-enclosure property of truncated draws, thread-count independence, and the
// deterministic limit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "../support/test_seed.hpp"

namespace {

using namespace auvplan;
using namespace auvplan::robustness;

double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

std::shared_ptr<const Evaluator> map1_evaluator(bool uncertain) {
  auto sc = load_scenario("paper-map1");
  EXPECT_TRUE(sc.has_value());
  Scenario s = uncertain ? *sc : without_uncertainty(*sc);
  auto env = build_environment(s);
  EXPECT_TRUE(env.has_value());
  auto ev = Evaluator::create(std::make_shared<const Environment>(std::move(*env)), evaluator_options_for(s));
  EXPECT_TRUE(ev.has_value());
  return std::make_shared<const Evaluator>(std::move(*ev));
}

// One small IMOSBOA plan (N 30, T 50) on paper-map1, shared by the tests below.
const PlanResult& small_plan() {
  static const PlanResult plan = [] {
    auto sc = load_scenario("paper-map1");
    PlanRequest request;
    request.optimiser.seed = 7;
    request.optimiser.population_size = 30;
    request.optimiser.budget.max_iterations = 50;
    request.optimiser.record_history = false;
    auto p = plan_routes(*sc, request);
    EXPECT_TRUE(p.has_value()) << (p ? "" : p.error().describe());
    return std::move(*p);
  }();
  return plan;
}

std::vector<Vec3> free_points(const PlannedRoute& r) {
  return std::vector<Vec3>(r.control_points.begin() + 3, r.control_points.end() - 3);
}

// A cell whose nominal speed exceeds 3 phi, so that the clamp max(0, .) never acts.
std::size_t strong_cell(const RealisationSampler& s, std::size_t skip = 0) {
  for (std::size_t c = 0; c < s.cell_count(); ++c) {
    if (s.cell_valid(c) && s.nominal_speed_mps(c) > 0.2) {
      if (skip == 0) return c;
      --skip;
    }
  }
  return s.cell_count();
}

TEST(RealisationSampler, PerCellDrawsHaveSigmaOneThirdOfTheHalfWidths) {
  const auto ev = map1_evaluator(true);
  MonteCarloOptions o;  // phi 0.05 m/s, theta 10 deg
  auto s = RealisationSampler::create(*ev, o);
  ASSERT_TRUE(s.has_value());
  const std::size_t a = strong_cell(*s), b = strong_cell(*s, 5);
  ASSERT_LT(b, s->cell_count()) << "paper-map1 should have cells with currents above 0.2 m/s";
  const std::uint64_t seed = auvplan::testing::test_seed("PerCellDrawsHaveSigmaOneThirdOfTheHalfWidths");
  const std::vector<std::uint32_t> pair{static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)};
  const std::size_t n = 20000;
  double sm = 0, sm2 = 0, sd = 0, sd2 = 0, sab = 0, sb = 0, sb2 = 0;
  Realisation r;
  for (std::size_t k = 0; k < n; ++k) {
    s->draw_cells(seed, 0, k, pair, r);
    const double dm = std::hypot(r.current_east_mps[a], r.current_north_mps[a]) - s->nominal_speed_mps(a);
    const double dd = wrap_pi(std::atan2(r.current_north_mps[a], r.current_east_mps[a]) - s->nominal_direction_rad(a));
    const double db = std::hypot(r.current_east_mps[b], r.current_north_mps[b]) - s->nominal_speed_mps(b);
    sm += dm; sm2 += dm * dm; sd += dd; sd2 += dd * dd; sb += db; sb2 += db * db; sab += dm * db;
  }
  const double N = static_cast<double>(n);
  const double sigma_m = 0.05 / 3.0, sigma_d = 10.0 * std::numbers::pi / 180.0 / 3.0;
  // Mean within 5 standard errors; standard deviation within 3 % (its s.e. is 0.5 % at n = 20000).
  EXPECT_NEAR(sm / N, 0.0, 5.0 * sigma_m / std::sqrt(N));
  EXPECT_NEAR(sd / N, 0.0, 5.0 * sigma_d / std::sqrt(N));
  EXPECT_NEAR(std::sqrt(sm2 / N - (sm / N) * (sm / N)), sigma_m, 0.03 * sigma_m);
  EXPECT_NEAR(std::sqrt(sd2 / N - (sd / N) * (sd / N)), sigma_d, 0.03 * sigma_d);
  // Independent cells: sample correlation within 5 / sqrt(n) of 0.
  const double cov = sab / N - (sm / N) * (sb / N);
  const double corr = cov / std::sqrt((sm2 / N - (sm / N) * (sm / N)) * (sb2 / N - (sb / N) * (sb / N)));
  EXPECT_LT(std::abs(corr), 5.0 / std::sqrt(N));
  EXPECT_DOUBLE_EQ(s->speed_sigma_mps(), sigma_m);
}

TEST(RealisationSampler, GlobalDrawSharesOnePerturbationAcrossCells) {
  const auto ev = map1_evaluator(true);
  MonteCarloOptions o;
  o.field = FieldDraw::global;
  auto s = RealisationSampler::create(*ev, o);
  ASSERT_TRUE(s.has_value());
  const std::size_t a = strong_cell(*s), b = strong_cell(*s, 5);
  const std::uint64_t seed = auvplan::testing::test_seed("GlobalDrawSharesOnePerturbationAcrossCells");
  const std::vector<std::uint32_t> pair{static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)};
  Realisation r;
  for (std::uint64_t k = 0; k < 50; ++k) {
    s->draw_cells(seed, 0, k, pair, r);
    const double da = std::hypot(r.current_east_mps[a], r.current_north_mps[a]) - s->nominal_speed_mps(a);
    const double db = std::hypot(r.current_east_mps[b], r.current_north_mps[b]) - s->nominal_speed_mps(b);
    EXPECT_NEAR(da, db, 1e-12);
  }
}

TEST(RealisationSampler, TruncatedDrawsStayInsideEveryCellBoxAndHazardBall) {
  const auto ev = map1_evaluator(true);
  MonteCarloOptions o;
  o.truncate = true;
  auto s = RealisationSampler::create(*ev, o);
  ASSERT_TRUE(s.has_value());
  const std::uint64_t seed = auvplan::testing::test_seed("TruncatedDrawsStayInsideEveryCellBoxAndHazardBall");
  Realisation r;
  const std::size_t draws = auvplan::testing::scaled_cases(100);
  for (std::size_t k = 0; k < draws; ++k) {
    s->draw(seed, 0, k, r);
    for (std::size_t c = 0; c < s->cell_count(); ++c) {
      if (!s->cell_valid(c)) continue;
      const CurrentBox& box = ev->currents().box(c);
      const double m = std::hypot(r.current_east_mps[c], r.current_north_mps[c]);
      // hypot of (m cos a, m sin a) recovers m to a few ulps.
      ASSERT_LE(m, box.speed_mps.hi() * (1 + 1e-14)) << "cell " << c;
      ASSERT_GE(m, box.speed_mps.lo() * (1 - 1e-14)) << "cell " << c;
      if (m > 1e-9) {
        const double mid = 0.5 * (box.direction_rad.lo() + box.direction_rad.hi());
        const double half = 0.5 * (box.direction_rad.hi() - box.direction_rad.lo());
        ASSERT_LE(std::abs(wrap_pi(std::atan2(r.current_north_mps[c], r.current_east_mps[c]) - mid)), half + 1e-12);
      }
    }
    const auto& hazards = ev->environment().hazards;
    for (std::size_t h = 0; h < hazards.size(); ++h) {
      const Vec3 d{r.hazard_positions[h].x - hazards[h].centre.x, r.hazard_positions[h].y - hazards[h].centre.y,
                   r.hazard_positions[h].z - hazards[h].centre.z};
      ASSERT_LE(norm(d), hazards[h].uncertainty_radius_m * (1 + 1e-12));
    }
  }
}

TEST(MonteCarloRobustness, DrawingOnlyTheCellsNearTheRouteGivesTheFullFieldsRealisedValues) {
  const PlanResult& plan = small_plan();
  const PlannedRoute& route = plan.routes.front();
  const std::vector<Vec3> fp = free_points(route);
  MonteCarloOptions o;
  auto s = RealisationSampler::create(*plan.evaluator, o);
  ASSERT_TRUE(s.has_value());
  EvaluatorWorkspace ws = plan.evaluator->make_workspace();
  (void)plan.evaluator->evaluate_free_points(fp, ws);
  const auto cells = cells_near_route(plan.evaluator->currents(), ws.points());
  EXPECT_LT(cells.size(), s->cell_count() / 4);
  const std::uint64_t seed = auvplan::testing::test_seed("DrawingOnlyTheCellsNearTheRoute");
  Realisation full, part;
  for (std::uint64_t k = 0; k < 20; ++k) {
    s->draw(seed, 2, k, full);
    part = Realisation{};
    s->draw_cells(seed, 2, k, cells, part);
    const RealisedValues a = plan.evaluator->evaluate_realisation_free_points(fp, full, ws);
    const RealisedValues b = plan.evaluator->evaluate_realisation_free_points(fp, part, ws);
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.danger, b.danger);
    for (std::uint32_t c : cells) ASSERT_EQ(full.current_east_mps[c], part.current_east_mps[c]);
  }
}

TEST(MonteCarloRobustness, TruncatedDrawsGiveEveryRealisationInsideThePlannedIntervals) {
  const PlanResult& plan = small_plan();
  ASSERT_FALSE(plan.routes.empty());
  MonteCarloOptions o;
  o.truncate = true;
  o.samples = 300;
  o.seed = auvplan::testing::test_seed("TruncatedDrawsGiveEveryRealisationInsideThePlannedIntervals");
  std::size_t checked = 0;
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const PlannedRoute& r = plan.routes[k];
    if (!r.evaluation.feasible()) continue;
    auto rob = assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, k);
    ASSERT_TRUE(rob.has_value());
    EXPECT_EQ(rob->inside_planned, rob->samples) << "route " << k;
    EXPECT_EQ(rob->impassable, 0u) << "a feasible route's enclosure says every realisation in the box passes";
    ++checked;
  }
  EXPECT_GT(checked, 0u);
}

TEST(MonteCarloRobustness, ResultsAreIdenticalForAnyThreadCount) {
  const PlanResult& plan = small_plan();
  const PlannedRoute& r = plan.routes.front();
  MonteCarloOptions o;
  o.samples = 200;
  o.seed = auvplan::testing::test_seed("ResultsAreIdenticalForAnyThreadCount");
  o.threads = 1;
  auto one = assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, 3);
  o.threads = 3;
  auto three = assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, 3);
  ASSERT_TRUE(one && three);
  EXPECT_EQ(one->time_samples_s, three->time_samples_s);
  EXPECT_EQ(one->danger_samples, three->danger_samples);
  EXPECT_EQ(one->time_variance_s2, three->time_variance_s2);
  EXPECT_EQ(one->infeasible, three->infeasible);
  // Another route index draws other realisations.
  auto other = assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, 4);
  ASSERT_TRUE(other);
  EXPECT_NE(one->time_samples_s, other->time_samples_s);
}

TEST(MonteCarloRobustness, ZeroUncertaintyGivesZeroVarianceAndTheNominalTime) {
  const PlanResult& plan = small_plan();
  const auto nominal = map1_evaluator(false);  // phi = theta = r = 0 (MOSBOA's environment)
  const PlannedRoute& r = plan.routes.front();
  EvaluatorWorkspace ws = nominal->make_workspace();
  const std::vector<Vec3> fp = free_points(r);
  const EvaluationResult e = nominal->evaluate_free_points(fp, ws);
  ASSERT_TRUE(e.feasible());
  MonteCarloOptions o;
  o.samples = 20;
  o.phi_mps = 0.0;
  o.theta_deg = 0.0;
  o.hazard_radius_m = 0.0;
  auto rob = assess_route(*nominal, fp, e.time_s, e.danger, o, 0);
  ASSERT_TRUE(rob.has_value());
  EXPECT_EQ(rob->time_variance_s2, 0.0);
  EXPECT_EQ(rob->danger_variance, 0.0);
  EXPECT_EQ(rob->infeasible, 0u);
  // The enclosure of the nominal time is a few float ulps wide (the grid's binary32 boxes,
  // packed_current_cells.hpp); the plain evaluation lies in it.
  EXPECT_LE(e.time_s.width(), 0x1p-22 * e.time_s.hi());
  EXPECT_GE(rob->time_mean_s, e.time_s.lo() * (1 - 1e-12));
  EXPECT_LE(rob->time_mean_s, e.time_s.hi() * (1 + 1e-12));
  EXPECT_NEAR(rob->danger_mean, e.danger.lo(), 1e-9);
}

TEST(MonteCarloRobustness, RejectsBadOptionsAndWrongPointCounts) {
  const PlanResult& plan = small_plan();
  const PlannedRoute& r = plan.routes.front();
  MonteCarloOptions o;
  o.samples = 0;
  EXPECT_FALSE(assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, 0));
  // More realisations than the kept arrays may take: an error naming the field, not std::bad_alloc
  // out of assess_route (10^14 samples used to throw it).
  o.samples = MonteCarloOptions::kMaxSamples + 1;
  const auto too_many = assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, 0);
  ASSERT_FALSE(too_many);
  EXPECT_EQ(too_many.error().code, ErrorCode::invalid_argument);
  EXPECT_EQ(too_many.error().field, "samples");
  o.samples = 100000000000000;
  EXPECT_FALSE(assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, 0));
  o.samples = MonteCarloOptions::kMaxSamples;
  EXPECT_TRUE(o.validate());
  o.threads = MonteCarloOptions::kMaxThreads + 1;
  ASSERT_FALSE(o.validate());
  EXPECT_EQ(o.validate().error().field, "threads");
  o.threads = 1;
  o.samples = 5;
  o.phi_mps = -1.0;
  EXPECT_FALSE(assess_route(*plan.evaluator, free_points(r), r.evaluation.time_s, r.evaluation.danger, o, 0));
  o.phi_mps = 0.05;
  std::vector<Vec3> fp = free_points(r);
  fp.pop_back();
  EXPECT_FALSE(assess_route(*plan.evaluator, fp, r.evaluation.time_s, r.evaluation.danger, o, 0));
}

}  // namespace
