// The framework's contract: options validation, budgets, progress and cancellation, errors from
// problems, a user-defined strategy, the encoding hook, constraints, the final choice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/sboa_strategy.hpp"
#include "auvplan/optimise/sswo_strategy.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "support/optimiser_test_problems.hpp"

namespace auvplan::optimise {
namespace {

OptimiserOptions quick(std::size_t iterations = 20) {
  OptimiserOptions o;
  o.seed = 99;
  o.population_size = 12;
  o.budget.max_iterations = iterations;
  return o;
}

TEST(OptimiserOptions, DefaultsAreValidAndMatchTheSpec) {
  const OptimiserOptions o;
  EXPECT_TRUE(o.validate().has_value());
  EXPECT_EQ(o.population_size, 30U);
  EXPECT_EQ(o.budget.max_iterations, 600U);
  EXPECT_EQ(o.archive_capacity, 7U);
  EXPECT_EQ(o.mutation.probability, 0.2);
  EXPECT_EQ(o.mutation.sigma_fraction, 0.1);
  EXPECT_EQ(o.dominance, DominanceRule::pareto_possibility);
  EXPECT_NE(o.describe().find("archive_capacity=7"), std::string::npos);
}

TEST(OptimiserOptions, EachInvalidFieldIsNamed) {
  auto field_of = [](OptimiserOptions o) { return o.validate().error().field; };
  OptimiserOptions o;
  o.population_size = 1;
  EXPECT_EQ(field_of(o), "population_size");
  o = {};
  o.threads = 0;
  EXPECT_EQ(field_of(o), "threads");
  o = {};
  o.archive_capacity = 0;
  EXPECT_EQ(field_of(o), "archive_capacity");
  o = {};
  o.budget.max_iterations = 0;
  EXPECT_EQ(field_of(o), "budget.max_iterations");
  o = {};
  o.budget.kind = BudgetKind::evaluations;
  o.budget.max_evaluations = 10;
  EXPECT_EQ(field_of(o), "budget.max_evaluations");
  o = {};
  o.mutation.probability = 1.5;
  EXPECT_EQ(field_of(o), "mutation.probability");
  o = {};
  o.mutation.sigma_fraction = std::nan("");
  EXPECT_EQ(field_of(o), "mutation.sigma_fraction");
  o = {};
  o.hypervolume_reference = {1.0, HUGE_VAL};
  EXPECT_EQ(field_of(o), "hypervolume_reference");
  EXPECT_EQ(o.validate().error().code, ErrorCode::invalid_argument);
}

TEST(StrategyFactory, KnowsTheBuiltInsAndRejectsOthers) {
  for (std::string_view name : builtin_strategy_names) {
    auto s = make_strategy(name);
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ((*s)->name(), name);
  }
  auto bad = make_strategy("pso");
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("sboa"), std::string::npos);
}

TEST(Optimiser, IterationBudgetCountsEvaluationsAndHistory) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 6);
  SboaStrategy sboa;
  OptimiserOptions o = quick(15);
  o.mutation.enabled = false;
  auto r = optimise(problem, sboa, o);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->evaluations, 12U + 2U * 12U * 15U);
  EXPECT_EQ(r->iterations, 15U);
  EXPECT_EQ(r->history.size(), 16U);  // initial population + every iteration
  EXPECT_EQ(r->stop_reason, StopReason::iterations);
  EXPECT_EQ(r->seed, 99U);
  EXPECT_EQ(r->strategy, "sboa");
  EXPECT_NE(r->strategy_options.find("sboa.stages=seed"), std::string::npos);
  EXPECT_LE(r->archive.size(), 7U);
  // The worst-case hypervolume (problem's reference) never decreases much and ends positive.
  EXPECT_GT(r->history.back().hypervolume, 0.0);
}

TEST(Optimiser, EvaluationBudgetIsNeverExceeded) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 6);
  for (std::size_t budget : {12U, 13U, 100U, 257U}) {
    SboaStrategy sboa;
    OptimiserOptions o = quick();
    o.budget.kind = BudgetKind::evaluations;
    o.budget.max_evaluations = budget;
    auto r = optimise(problem, sboa, o);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->evaluations, budget);
    EXPECT_EQ(r->stop_reason, StopReason::evaluations);
  }
}

TEST(Optimiser, ProgressCallbackSeesEveryIterationAndCanCancel) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 6);
  SboaStrategy sboa;
  std::vector<ProgressReport> seen;
  auto r = optimise(problem, sboa, quick(10), [&](const ProgressReport& p) {
    seen.push_back(p);
    return p.record.iteration < 4;
  });
  ASSERT_TRUE(r.has_value());
  ASSERT_EQ(seen.size(), 4U);
  EXPECT_EQ(seen[0].record.iteration, 1U);
  EXPECT_EQ(seen[0].max_iterations, 10U);
  EXPECT_GT(seen[3].record.evaluations, seen[0].record.evaluations);
  EXPECT_FALSE(std::isnan(seen[3].record.hypervolume));
  EXPECT_EQ(r->stop_reason, StopReason::cancelled);
  EXPECT_EQ(r->iterations, 4U);
}

TEST(Optimiser, EarlyStopNeedsAReferenceAndStopsAStalledRun) {
  const testing::SphereProblem sphere(4);
  SboaStrategy sboa;
  OptimiserOptions o = quick(400);
  o.early_stop.enabled = true;
  auto refused = optimise(sphere, sboa, o);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().field, "early_stop.enabled");
  o.hypervolume_reference = {1e5};
  o.early_stop.window_iterations = 10;
  o.early_stop.min_relative_improvement = 1e-3;
  auto r = optimise(sphere, sboa, o);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->stop_reason, StopReason::early_stop);
  EXPECT_LT(r->iterations, 400U);
}

class FailingProblem final : public optimise::Problem {
 public:
  explicit FailingProblem(int mode) : mode_(mode) {}
  std::size_t dimension() const noexcept override { return 2; }
  std::size_t objective_count() const noexcept override { return 1; }
  std::span<const double> lower_bounds() const noexcept override { return lower_; }
  std::span<const double> upper_bounds() const noexcept override { return mode_ == 3 ? bad_upper_ : upper_; }
  Expected<IntervalFitness> evaluate(std::span<const double> x, EvaluationWorkspace&) const override {
    IntervalFitness f;
    if (mode_ == 0 && x[0] > 0.5) return fail(ErrorCode::invalid_data, "no water here", "test", "x");
    f.set_objectives({Interval(mode_ == 1 ? std::nan("") : x[0])});
    if (mode_ == 2) f.constraint_violation = 1.0;  // claims feasible
    return f;
  }

 private:
  int mode_;
  std::vector<double> lower_{0.0, 0.0}, upper_{1.0, 1.0}, bad_upper_{1.0, 0.0};
};

TEST(Optimiser, ProblemErrorsStopTheRunAndAreReturned) {
  SboaStrategy sboa;
  auto r0 = optimise(FailingProblem(0), sboa, quick());
  ASSERT_FALSE(r0.has_value());
  EXPECT_EQ(r0.error().code, ErrorCode::invalid_data);
  auto r1 = optimise(FailingProblem(1), sboa, quick());
  ASSERT_FALSE(r1.has_value());
  EXPECT_EQ(r1.error().field, "objectives[0]");
  auto r2 = optimise(FailingProblem(2), sboa, quick());
  ASSERT_FALSE(r2.has_value());
  EXPECT_EQ(r2.error().field, "feasible");
  auto r3 = optimise(FailingProblem(3), sboa, quick());
  ASSERT_FALSE(r3.has_value());
  EXPECT_EQ(r3.error().field, "bounds[1]");
}

TEST(Optimiser, ConstrainedProblemEndsWithAFeasibleArchive) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 6, 0.02, 0.03, 0.4);
  for (std::string_view name : builtin_strategy_names) {
    auto s = make_strategy(name);
    auto r = optimise(problem, **s, quick(60));
    ASSERT_TRUE(r.has_value());
    ASSERT_FALSE(r->archive.empty());
    for (const ArchiveEntry& e : r->archive) {
      EXPECT_TRUE(e.fitness.feasible) << name;
      EXPECT_GE(e.decision[0], 0.4) << name;
    }
  }
}

TEST(Optimiser, FinalChoiceIsTheSmoothestArchiveMember) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 6);
  SboaStrategy sboa;
  auto r = optimise(problem, sboa, quick(40));
  ASSERT_TRUE(r.has_value());
  for (const ArchiveEntry& e : r->archive) EXPECT_GE(e.smoothness, r->archive[r->chosen].smoothness);
  EXPECT_DOUBLE_EQ(r->archive[r->chosen].smoothness, std::fabs(r->archive[r->chosen].decision[0] - 0.5));
}

// A strategy written by a user, outside the framework: random search around the leader.
class LeaderJitter final : public Strategy {
 public:
  std::string_view name() const noexcept override { return "leader_jitter"; }
  std::size_t phases_per_iteration() const noexcept override { return 1; }
  void propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const override {
    const auto leader = context.leader(i);
    const double step = 0.2 * (1.0 - context.tau());
    for (std::size_t j = 0; j < context.dimension(); ++j) y[j] = leader[j] + step * rng.normal();
  }
};

TEST(Optimiser, AUserStrategyPlugsInWithoutFrameworkChanges) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 4);
  LeaderJitter jitter;
  OptimiserOptions o = quick(100);
  o.archive_capacity = 20;
  auto r = optimise(problem, jitter, o);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->strategy, "leader_jitter");
  std::vector<std::array<double, 2>> pts;
  for (const auto& e : r->archive) pts.push_back({e.fitness.objectives[0].midpoint(), e.fitness.objectives[1].midpoint()});
  EXPECT_LT(testing::igd(problem.true_front(200), pts), 0.2);
}

// A problem with an encoding: the strategy moves e in [0, 1]^2, the decision is x = 3 e - 1.
class EncodedProblem final : public optimise::Problem, public DecisionEncoding {
 public:
  std::size_t dimension() const noexcept override { return 2; }
  std::size_t objective_count() const noexcept override { return 1; }
  std::span<const double> lower_bounds() const noexcept override { return lower_; }
  std::span<const double> upper_bounds() const noexcept override { return upper_; }
  Expected<IntervalFitness> evaluate(std::span<const double> x, EvaluationWorkspace&) const override {
    IntervalFitness f;
    const bool inside = x[0] >= -1.0 && x[0] <= 2.0 && x[1] >= -1.0 && x[1] <= 2.0;
    f.set_objectives({Interval((x[0] - 1.5) * (x[0] - 1.5) + (x[1] - 1.5) * (x[1] - 1.5))});
    if (!inside) {
      f.feasible = false;
      f.constraint_violation = 1.0;
    }
    return f;
  }
  const DecisionEncoding* encoding() const noexcept override { return this; }
  std::size_t encoded_dimension() const noexcept override { return 2; }
  std::span<const double> encoded_lower_bounds() const noexcept override { return elower_; }
  std::span<const double> encoded_upper_bounds() const noexcept override { return eupper_; }
  void decode(std::span<const double> e, std::span<double> x) const noexcept override {
    for (std::size_t j = 0; j < 2; ++j) x[j] = 3.0 * e[j] - 1.0;
  }
  void encode(std::span<const double> x, std::span<double> e) const noexcept override {
    for (std::size_t j = 0; j < 2; ++j) e[j] = (x[j] + 1.0) / 3.0;
  }

 private:
  std::vector<double> lower_{-1.0, -1.0}, upper_{2.0, 2.0}, elower_{0.0, 0.0}, eupper_{1.0, 1.0};
};

TEST(Optimiser, EncodingHookIsUsedByStrategiesThatAskForIt) {
  const EncodedProblem problem;
  SswoStrategy sswo;
  auto with = optimise(problem, sswo, quick(60));
  ASSERT_TRUE(with.has_value());
  EXPECT_TRUE(with->used_problem_encoding);
  EXPECT_NEAR(with->archive[0].decision[0], 1.5, 1e-2);  // the decision, decoded
  SboaStrategy sboa;
  auto without = optimise(problem, sboa, quick(5));
  ASSERT_TRUE(without.has_value());
  EXPECT_FALSE(without->used_problem_encoding);
  SswoOptions cartesian;
  cartesian.use_problem_encoding = false;
  SswoStrategy plain(cartesian);
  auto plain_run = optimise(problem, plain, quick(5));
  ASSERT_TRUE(plain_run.has_value());
  EXPECT_FALSE(plain_run->used_problem_encoding);
}

TEST(Optimiser, MutationBlockMayEndRaggedButNotExceedTheDimension) {
  // A route's control points (blocks of 3) plus its departure time (docs/evaluator.md#time-varying-currents): 10 = 3 + 3 + 3 + 1.
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 10);
  SboaStrategy sboa;
  OptimiserOptions o = quick();
  o.mutation.block_size = 3;
  auto ragged = optimise(problem, sboa, o);
  ASSERT_TRUE(ragged.has_value()) << ragged.error().describe();
  EXPECT_FALSE(ragged->archive.empty());
  o.mutation.block_size = 11;
  auto r = optimise(problem, sboa, o);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().field, "mutation.block_size");
}

TEST(Optimiser, StrategyOptionsAreValidatedBeforeTheRun) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 4);
  SboaOptions so;
  so.strategy_switch = 2.0;
  SboaStrategy sboa(so);
  auto r = optimise(problem, sboa, quick());
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().field, "strategy_switch");
  SswoOptions wo;
  wo.crossover_rate = -1.0;
  SswoStrategy sswo(wo);
  EXPECT_EQ(optimise(problem, sswo, quick()).error().field, "crossover_rate");
}

TEST(Optimiser, SswoNeedsThreeIndividuals) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt1, 4);
  SswoStrategy sswo;
  OptimiserOptions o = quick();
  o.population_size = 2;
  auto r = optimise(problem, sswo, o);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().field, "population_size");
}

TEST(Optimiser, EveryOptionVariantRunsAndStaysInTheBounds) {
  const testing::IntervalZdtProblem problem(testing::ZdtKind::zdt2, 6);
  std::vector<OptimiserOptions> variants(6, quick(30));
  variants[0].dominance = DominanceRule::strict_both;
  variants[1].dominance = DominanceRule::bounds;
  variants[2].crowding = CrowdingRule::bounds;
  variants[3].leader = LeaderRule::per_phase;
  variants[4].frame = DecisionFrame::native;
  variants[5].update = UpdateMode::asynchronous;
  SboaOptions literal;
  literal.stages = SboaStageBoundaries::code;
  literal.stage2_factor = SboaStage2Factor::exp_4tau;
  literal.camouflage_array = SboaRandomArray::normal;
  literal.escape_array = SboaRandomArray::normal;
  literal.escape_draw = SboaEscapeDraw::per_bird;
  for (const OptimiserOptions& o : variants) {
    for (const SboaOptions& so : {SboaOptions{}, literal}) {
      SboaStrategy sboa(so);
      auto r = optimise(problem, sboa, o);
      ASSERT_TRUE(r.has_value());
      for (const ArchiveEntry& e : r->archive) {
        for (double x : e.decision) {
          EXPECT_GE(x, 0.0);
          EXPECT_LE(x, 1.0);
        }
      }
    }
  }
}

}  // namespace
}  // namespace auvplan::optimise
