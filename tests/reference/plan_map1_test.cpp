// The optimiser's Map 1 acceptance run (docs/optimiser.md): IMOSBOA with the paper's settings (N = 30, T = 600) on the built-in
// Map 1 gives a spread archive of feasible routes that respect the seabed and the region and
// trade navigation time against danger (docs/design/algorithms.md 8.1-8.2; Table 1 of the seed lists 7 such
// routes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/sboa_strategy.hpp"
#include "auvplan/planning/path_problem.hpp"
#include "auvplan/planning/planner.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

TEST(PlanMap1, PaperSettingsGiveASpreadArchiveOfFeasibleRoutesTradingTimeAgainstDanger) {
  auto scenario = builtin_scenario("paper-map1");
  ASSERT_TRUE(scenario.has_value()) << scenario.error().describe();
  PlanRequest request;
  request.strategy = "sboa";
  request.optimiser.seed = testing::test_seed("PlanMap1", 1);
  request.optimiser.population_size = 30;
  request.optimiser.budget.max_iterations = 600;
  request.optimiser.threads = 2;
  auto plan = plan_routes(*scenario, request);
  ASSERT_TRUE(plan.has_value()) << plan.error().describe();

  ASSERT_GE(plan->routes.size(), 3u) << "archive too small to show a front";
  const RegionBox& region = plan->environment->region;
  std::size_t chosen = 0;
  for (const PlannedRoute& route : plan->routes) {
    const EvaluationResult& e = route.evaluation;
    EXPECT_TRUE(e.feasible()) << "archived route infeasible, " << e.violation_count << " violations";
    EXPECT_EQ(e.violation_count, 0u);
    // Seabed: the proven lower bound of the clearance is at least the margin (0 on Map 1).
    EXPECT_GE(e.min_clearance_m.lo(), plan->scenario.seabed_clearance_m);
    for (const Vec3& p : route.samples) {
      EXPECT_GE(p.x, region.min_x_m - 1e-6);
      EXPECT_LE(p.x, region.max_x_m + 1e-6);
      EXPECT_GE(p.y, region.min_y_m - 1e-6);
      EXPECT_LE(p.y, region.max_y_m + 1e-6);
      EXPECT_GE(p.z, region.min_z_m - 1e-6);
      EXPECT_LE(p.z, region.max_z_m + 1e-6);
    }
    EXPECT_TRUE(e.time_s.is_finite());
    EXPECT_LT(e.time_s.lo(), e.time_s.hi()) << "uncertain currents must give a time interval of positive width";
    chosen += route.chosen ? 1 : 0;
    std::printf("  time [%.1f, %.1f] ks  danger [%.4f, %.4f]  S %.4f%s\n", e.time_s.lo() / 1e3, e.time_s.hi() / 1e3,
                e.danger.lo(), e.danger.hi(), e.smoothness, route.chosen ? "  (chosen)" : "");
  }
  EXPECT_EQ(chosen, 1u);

  // Trade-off: sorted by mean time, the mean danger never increases (midpoint Pareto front,
  // docs/design/algorithms.md#sec-2-1 property 3), and both objectives actually vary across the archive.
  std::vector<std::pair<double, double>> front;
  for (const PlannedRoute& route : plan->routes) {
    front.emplace_back(route.evaluation.time_s.midpoint(), route.evaluation.danger.midpoint());
  }
  std::sort(front.begin(), front.end());
  for (std::size_t k = 1; k < front.size(); ++k) EXPECT_LE(front[k].second, front[k - 1].second + 1e-12);
  EXPECT_GT(front.back().first - front.front().first, 100.0) << "times do not spread (s)";
  EXPECT_GT(front.front().second - front.back().second, 0.05) << "dangers do not spread";
}

// Determinism on the real problem (the golden tests use ZDT): a short Map 1 plan gives the same
// archive at 1 and 2 threads, and the smoothness the search skips (PathProblem evaluates with
// EvaluationPurpose::search) is the one a full evaluation reports for every archive member.
TEST(PlanMap1, ShortPlanIsThreadIndependentAndArchiveSmoothnessIsTheFullEvaluations) {
  auto scenario = builtin_scenario("paper-map1");
  ASSERT_TRUE(scenario.has_value()) << scenario.error().describe();
  auto built = build_environment(*scenario);
  ASSERT_TRUE(built.has_value()) << built.error().describe();
  auto env = std::make_shared<const Environment>(std::move(*built));
  auto ev = Evaluator::create(env, evaluator_options_for(*scenario));
  ASSERT_TRUE(ev.has_value()) << ev.error().describe();
  auto evaluator = std::make_shared<const Evaluator>(std::move(*ev));
  const PathProblem problem(evaluator);
  optimise::OptimiserOptions options;
  options.seed = testing::test_seed("PlanMap1.Threads", 11);
  options.population_size = 30;
  options.budget.max_iterations = 40;
  options.mutation.block_size = 3;
  std::uint64_t hash[2] = {0, 0};
  for (std::size_t threads : {1u, 2u}) {
    options.threads = threads;
    optimise::SboaStrategy sboa;
    auto run = optimise::optimise(problem, sboa, options);
    ASSERT_TRUE(run.has_value()) << run.error().describe();
    hash[threads - 1] = optimise::archive_hash(*run);
    auto ws = evaluator->make_workspace();
    for (const optimise::ArchiveEntry& e : run->archive) {
      EXPECT_TRUE(std::isnan(e.fitness.smoothness)) << "the search is expected to skip the smoothness";
      const EvaluationResult& full = evaluator->evaluate(e.decision, ws);
      EXPECT_EQ(e.smoothness, full.smoothness);
      EXPECT_EQ(e.fitness.objectives[0].lo(), full.time_s.lo());
      EXPECT_EQ(e.fitness.constraint_violation, full.constraint_violation);
    }
  }
  std::printf("[ archive  ] %016llx\n", static_cast<unsigned long long>(hash[0]));
  EXPECT_EQ(hash[0], hash[1]);
}

}  // namespace
}  // namespace auvplan
