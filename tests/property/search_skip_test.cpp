// The search leaves out the objectives of infeasible routes (docs/evaluator.md §5, "Infeasible
// routes in the search"). Property: over random routes
// on the synthetic map (its jet faster than the vehicle, so some cells are not quiet), the same map
// with a clearance margin, and the built-in Map 1, the constraint side of the result is bit for bit
// that of a search that computes everything; the objectives are too whenever they are computed.
// The real Paria scenario is in tests/integration/evaluator_scenarios_test.cpp.
#include <gtest/gtest.h>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "support/search_skip_check.hpp"
#include "support/synthetic_environment.hpp"

namespace auvplan {
namespace {

TEST(SearchSkip, KeepsTheConstraintsBitForBitOnTheSyntheticMap) {
  const auto env = testing::make_synthetic_environment();
  const auto counts = testing::expect_search_skip_keeps_the_constraints(env, {}, "SearchSkip.Synthetic",
                                                                        testing::scaled_cases(3000));
  // The check must have met both branches: skipped routes and legs left unbounded.
  EXPECT_GT(counts.skipped, 0u);
  EXPECT_GT(counts.legs_skipped, 0u);
}

TEST(SearchSkip, KeepsTheConstraintsBitForBitWithAClearanceMarginAndTightLimits) {
  const auto env = testing::make_synthetic_environment();
  EvaluatorOptions options;
  options.clearance_margin_m = 150.0;
  options.max_pitch_deg = 10.0;
  options.min_turning_radius_m = 2000.0;
  const auto counts = testing::expect_search_skip_keeps_the_constraints(env, options, "SearchSkip.Margin",
                                                                        testing::scaled_cases(2000));
  EXPECT_GT(counts.skipped, 0u);
  EXPECT_GT(counts.legs_skipped, 0u);
}

TEST(SearchSkip, KeepsTheConstraintsBitForBitOnTheBuiltinMap1) {
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_TRUE(env) << env.error().describe();
  const auto counts = testing::expect_search_skip_keeps_the_constraints(
      std::make_shared<const Environment>(std::move(*env)), evaluator_options_for(*sc), "SearchSkip.Map1",
      testing::scaled_cases(3000));
  EXPECT_GT(counts.skipped, 0u);
  EXPECT_GT(counts.legs_skipped, 0u);
}

// The quiet-cell threshold matters where it excludes cells: every valid cell's current is set to
// `factor` times the vehicle's speed (the synthetic cells' directions kept), and a turning radius
// that every route violates makes every search skip from its first leg. Above the speed (factor
// 1.02-1.05) many legs are impassable and must still be walked and recorded (a threshold that
// let such cells count as quiet would drop those records and fail here); below half of it (factor
// 0.2-0.45) every leg is quiet and is left unbounded.
std::shared_ptr<const Environment> synthetic_with_uniform_speed(double lo_factor, double hi_factor) {
  const FpEnvironmentGuard guard;  // the fixture's cells in the default FP environment
  auto env = testing::make_synthetic_environment();
  const double v = env->auv_speed_mps;
  for (std::size_t n = 0; n < env->currents.cells.size(); ++n) {
    CurrentCell cell = env->currents.cells[n];
    if (!cell.valid) continue;
    cell.speed_mps = Interval(lo_factor * v, hi_factor * v);
    env->currents.cells.set(n, cell);
  }
  return env;
}

TEST(SearchSkip, WalksAndRecordsLegsThroughCellsFasterThanHalfTheVehicle) {
  EvaluatorOptions options;
  options.min_turning_radius_m = 1e7;  // every route violates it: every search skips from leg 0
  const auto fast = testing::expect_search_skip_keeps_the_constraints(
      synthetic_with_uniform_speed(1.02, 1.05), options, "SearchSkip.FastCells", testing::scaled_cases(1000));
  EXPECT_EQ(fast.skipped, fast.infeasible);
  EXPECT_EQ(fast.infeasible, fast.routes);
  EXPECT_EQ(fast.legs_skipped, 0u);  // no cell is quiet
  const auto slow = testing::expect_search_skip_keeps_the_constraints(
      synthetic_with_uniform_speed(0.2, 0.45), options, "SearchSkip.SlowCells", testing::scaled_cases(1000));
  EXPECT_EQ(slow.skipped, slow.routes);
  EXPECT_GT(slow.legs_skipped, 50u * slow.routes);  // most of each route's 100 legs
}

}  // namespace
}  // namespace auvplan
