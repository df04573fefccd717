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

}  // namespace
}  // namespace auvplan
