// A plan does not depend on whether the search skips the objectives of infeasible routes
// (EvaluatorOptions::search_skips_infeasible_objectives; docs/evaluator.md §5, docs/optimiser.md
// "Infeasible individuals"): on the built-in Map 1, every strategy's archive is bit-identical with
// the skip on and off.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "auvplan/planning/path_problem.hpp"

namespace auvplan {
namespace {

std::shared_ptr<const PathProblem> map1_problem(bool skip) {
  auto sc = builtin_scenario("paper-map1");
  EXPECT_TRUE(sc.has_value());
  auto env = build_environment(*sc);
  EXPECT_TRUE(env.has_value());
  EvaluatorOptions options = evaluator_options_for(*sc);
  options.search_skips_infeasible_objectives = skip;
  auto ev = Evaluator::create(std::make_shared<const Environment>(std::move(*env)), options);
  EXPECT_TRUE(ev.has_value());
  return std::make_shared<const PathProblem>(std::make_shared<const Evaluator>(std::move(*ev)));
}

class SearchSkipPlan : public ::testing::TestWithParam<const char*> {};

TEST_P(SearchSkipPlan, ArchiveIsTheSameWithTheSkipOnAndOff) {
  const auto on = map1_problem(true);
  const auto off = map1_problem(false);
  auto strategy = optimise::make_strategy(GetParam());
  ASSERT_TRUE(strategy.has_value());
  optimise::OptimiserOptions options;
  options.seed = 1003;
  options.population_size = 32;
  options.budget.max_iterations = 40;
  options.threads = 1;
  auto a = optimise::optimise(*on, **strategy, options);
  auto b = optimise::optimise(*off, **strategy, options);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(optimise::archive_hash(*a), optimise::archive_hash(*b)) << GetParam();
  EXPECT_EQ(a->chosen, b->chosen);
}

INSTANTIATE_TEST_SUITE_P(Strategies, SearchSkipPlan, ::testing::Values("sboa", "woa", "jaya", "boa", "sswo"));

}  // namespace
}  // namespace auvplan
