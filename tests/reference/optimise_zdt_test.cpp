// Every strategy's archive approaches the known front of interval ZDT1 and ZDT2 (docs/optimiser.md).
//
// Setting: n = 10 variables (the path problem has 12), N = 30, T = 300 iterations, archive of 50,
// default framework options otherwise (possibility dominance, midpoint crowding, mutation on).
// Measure: IGD of the archive midpoints against 1000 points of the analytical front (g = 1).
// Threshold and why (docs/optimiser.md "test thresholds"): an archive of 50 points spread evenly
// on the front itself has IGD = 0.0075; the archive of the random initial population has IGD > 1.
// IGD < 0.02 (under 3x the ideal) therefore demands an archive that is both on the front (a
// uniform offset of 0.02 alone would reach the bound) and spread along all of it (a single point
// on the front has IGD > 0.35). Measured: 0.0077-0.0085 for every strategy (printed by the test).
// SSWO runs with clamping here: the Pareto set of ZDT lies on the bound x_2..x_n = 0, and SWO.m's
// uniform re-draw of out-of-bounds coordinates throws every overshoot back into the box, so with
// its original rule the IGD stalls near 0.2-0.36 (tested separately, bound 0.5).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/sswo_strategy.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "support/optimiser_test_problems.hpp"
#include "support/test_seed.hpp"

namespace auvplan::optimise {
namespace {

constexpr double igd_threshold = 0.02;
// SSWO with SWO.m's uniform re-draw on a front that lies on the bounds: measured 0.18-0.36 over 9
// seeds at T = 300; the initial archive has IGD > 1.5, so < 0.5 still means "most of the way".
constexpr double igd_threshold_sswo_redraw = 0.5;

std::vector<std::array<double, 2>> archive_midpoints(const OptimiserResult& result) {
  std::vector<std::array<double, 2>> points;
  for (const ArchiveEntry& e : result.archive) {
    points.push_back({e.fitness.objectives[0].midpoint(), e.fitness.objectives[1].midpoint()});
  }
  return points;
}

std::unique_ptr<Strategy> strategy_for_zdt(std::string_view name, bool sswo_redraw) {
  if (name == "sswo") {
    SswoOptions o;
    o.bound_repair = sswo_redraw ? BoundRepair::redraw : BoundRepair::clamp;
    return std::make_unique<SswoStrategy>(o);
  }
  auto strategy = make_strategy(name);
  EXPECT_TRUE(strategy.has_value());
  return std::move(*strategy);
}

double run_igd(testing::ZdtKind kind, std::string_view strategy_name, std::uint64_t seed, bool sswo_redraw = false,
               bool initial_only = false) {
  const testing::IntervalZdtProblem problem(kind, 10);
  auto strategy = strategy_for_zdt(strategy_name, sswo_redraw);
  OptimiserOptions options;
  options.seed = seed;
  options.population_size = 30;
  options.budget.max_iterations = 300;
  if (initial_only) {
    options.budget.kind = BudgetKind::evaluations;
    options.budget.max_evaluations = options.population_size;
  }
  options.archive_capacity = 50;
  auto result = optimise(problem, *strategy, options);
  EXPECT_TRUE(result.has_value()) << (result ? "" : result.error().describe());
  if (!result) return 1e9;
  const auto front = problem.true_front(1000);
  const double value = testing::igd(front, archive_midpoints(*result));
  std::printf("[ igd      ] %s %s: %.5f (archive %zu, evaluations %zu)\n",
              kind == testing::ZdtKind::zdt1 ? "ZDT1" : "ZDT2", std::string(strategy_name).c_str(), value,
              result->archive.size(), result->evaluations);
  return value;
}

class ZdtEveryStrategy : public ::testing::TestWithParam<const char*> {};

TEST_P(ZdtEveryStrategy, ArchiveApproachesTheIntervalZdt1Front) {
  const std::uint64_t seed = testing::test_seed("ArchiveApproachesTheIntervalZdt1Front");
  EXPECT_LT(run_igd(testing::ZdtKind::zdt1, GetParam(), seed), igd_threshold);
}

TEST_P(ZdtEveryStrategy, ArchiveApproachesTheIntervalZdt2Front) {
  const std::uint64_t seed = testing::test_seed("ArchiveApproachesTheIntervalZdt2Front");
  EXPECT_LT(run_igd(testing::ZdtKind::zdt2, GetParam(), seed), igd_threshold);
}

TEST(ZdtSswo, OriginalRedrawRuleStillApproachesTheFront) {
  const std::uint64_t seed = testing::test_seed("OriginalRedrawRuleStillApproachesTheFront");
  EXPECT_LT(run_igd(testing::ZdtKind::zdt1, "sswo", seed, true), igd_threshold_sswo_redraw);
  EXPECT_LT(run_igd(testing::ZdtKind::zdt2, "sswo", seed, true), igd_threshold_sswo_redraw);
}

TEST(ZdtReference, InitialPopulationIsFarFromTheFront) {
  const std::uint64_t seed = testing::test_seed("InitialPopulationIsFarFromTheFront");
  EXPECT_GT(run_igd(testing::ZdtKind::zdt1, "sboa", seed, false, true), 1.0);
  EXPECT_GT(run_igd(testing::ZdtKind::zdt2, "sboa", seed, false, true), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Strategies, ZdtEveryStrategy, ::testing::Values("sboa", "woa", "jaya", "boa", "sswo", "mosboa"));

TEST(ZdtReference, EvenlySpreadArchiveOnTheFrontHasSmallIgd) {
  // Calibration of the threshold: 50 points evenly spaced in f1 on the true front.
  for (auto kind : {testing::ZdtKind::zdt1, testing::ZdtKind::zdt2}) {
    const testing::IntervalZdtProblem problem(kind, 10);
    const auto ideal = problem.true_front(50);
    const double value = testing::igd(problem.true_front(1000), ideal);
    std::printf("[ igd      ] ideal 50-point archive: %.5f\n", value);
    EXPECT_LT(value, 0.02);
    const std::array<std::array<double, 2>, 1> single{{{0.25, 0.5}}};
    EXPECT_GT(testing::igd(problem.true_front(1000), single), igd_threshold);
  }
}

}  // namespace
}  // namespace auvplan::optimise
