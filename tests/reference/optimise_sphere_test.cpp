// SBOA alone on the sphere function (docs/design/algorithms.md#sec-10-5): D = 10, N = 30, T = 500 reaches below
// 1e-6. This validates the operator code independently of the path problem.
//
// "SBOA alone" = the original single-objective algorithm inside our framework: one objective
// (point intervals, so dominance is ordinary comparison through the degenerate rule docs/design/algorithms.md#z1), an archive
// that then holds the best point (the leader), greedy acceptance, and no Gaussian mutation (the
// original SBOA has none). The sphere's optimum is at the origin of [-100, 100]^10; the test runs
// in the problem's own coordinates (frame = native) as the literature's SBOA does, and also in
// the default lower-bound-origin frame (docs/design/algorithms.md#z32), where the optimum sits at z = 100 in every axis.
// Measured best values: ~1e-12 in both frames (printed).
#include <gtest/gtest.h>

#include <cstdio>

#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/sboa_strategy.hpp"
#include "support/optimiser_test_problems.hpp"
#include "support/test_seed.hpp"

namespace auvplan::optimise {
namespace {

double best_sphere_value(DecisionFrame frame, UpdateMode update, std::uint64_t seed) {
  const testing::SphereProblem sphere(10);
  SboaStrategy sboa;
  OptimiserOptions options;
  options.seed = seed;
  options.population_size = 30;
  options.budget.max_iterations = 500;
  options.mutation.enabled = false;
  options.frame = frame;
  options.update = update;
  auto result = optimise(sphere, sboa, options);
  EXPECT_TRUE(result.has_value());
  if (!result) return 1e300;
  EXPECT_EQ(result->archive.size(), 1U);
  EXPECT_EQ(result->evaluations, 30U + 2U * 30U * 500U);
  const double best = result->archive[result->chosen].fitness.objectives[0].lo();
  std::printf("[ sphere   ] frame %s, %s: best %.3g\n", frame == DecisionFrame::native ? "native" : "lower_bound_origin",
              update == UpdateMode::synchronous ? "synchronous" : "asynchronous", best);
  return best;
}

TEST(SboaSphere, SynchronousSboaReachesBelow1eMinus6) {
  const std::uint64_t seed = testing::test_seed("SynchronousSboaReachesBelow1eMinus6");
  EXPECT_LT(best_sphere_value(DecisionFrame::native, UpdateMode::synchronous, seed), 1e-6);
  EXPECT_LT(best_sphere_value(DecisionFrame::lower_bound_origin, UpdateMode::synchronous, seed), 1e-6);
}

TEST(SboaSphere, AsynchronousInPlaceSboaReachesBelow1eMinus6) {
  const std::uint64_t seed = testing::test_seed("AsynchronousInPlaceSboaReachesBelow1eMinus6");
  EXPECT_LT(best_sphere_value(DecisionFrame::native, UpdateMode::asynchronous, seed), 1e-6);
}

}  // namespace
}  // namespace auvplan::optimise
