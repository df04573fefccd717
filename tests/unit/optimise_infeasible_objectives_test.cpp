// The optimisers never read the objectives of an infeasible individual (docs/optimiser.md,
// "Infeasible individuals"): replacing them with junk leaves every run bit-identical, for every
// strategy and both update modes. The problem's CV is quantised (steps of 0.1), so that fronts of
// infeasible members with equal CV, where crowding, width tie-breaks, the identical-evaluation test
// and the archive's duplicate test would otherwise read objectives, are frequent. This is what lets
// a problem (the path problem's search, docs/evaluator.md §5) skip computing them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "support/optimiser_test_problems.hpp"

namespace auvplan::optimise {
namespace {

// Interval ZDT1 with the constraint x1 >= 0.5 measured in steps: CV = ceil(10 (0.5 - x1)) / 10.
// `junk`: the objectives of infeasible points (or, for the control, of feasible ones) replaced by
// a deterministic hash of x.
enum class Junk { none, infeasible, feasible };
class SteppedConstraintProblem final : public Problem {
 public:
  explicit SteppedConstraintProblem(Junk junk) : inner_(testing::ZdtKind::zdt1, 12, 0.02, 0.03, 0.0), junk_(junk) {}
  [[nodiscard]] std::size_t dimension() const noexcept override { return inner_.dimension(); }
  [[nodiscard]] std::size_t objective_count() const noexcept override { return 2; }
  [[nodiscard]] std::span<const double> lower_bounds() const noexcept override { return inner_.lower_bounds(); }
  [[nodiscard]] std::span<const double> upper_bounds() const noexcept override { return inner_.upper_bounds(); }
  [[nodiscard]] std::vector<double> hypervolume_reference() const override { return inner_.hypervolume_reference(); }
  [[nodiscard]] Expected<IntervalFitness> evaluate(std::span<const double> x, EvaluationWorkspace& ws) const override {
    auto out = inner_.evaluate(x, ws);
    if (!out) return out;
    if (x[0] < 0.5) {
      out->feasible = false;
      out->constraint_violation = std::ceil(10.0 * (0.5 - x[0])) / 10.0;
    }
    const bool replace = (junk_ == Junk::infeasible && !out->feasible) || (junk_ == Junk::feasible && out->feasible);
    if (replace) {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (double v : x) h = (h ^ static_cast<std::uint64_t>(v * 1e15)) * 0x100000001b3ULL;
      const double a = static_cast<double>(h % 1000003) / 1000.0;
      const double w = static_cast<double>((h >> 20) % 997) / 100.0;
      out->set_objectives({Interval(a, a + w), Interval(w, w + a)});
    }
    return out;
  }

 private:
  testing::IntervalZdtProblem inner_;
  Junk junk_;
};

std::uint64_t run_hash(const Problem& problem, const std::string& name, UpdateMode update) {
  const std::uint64_t hash = testing::archive_hash_of_run(problem, name, {20261213, 24, 40, 1, update});
  EXPECT_NE(hash, 0u) << name;
  return hash;
}

class InfeasibleObjectivesEveryStrategy : public ::testing::TestWithParam<const char*> {};

TEST_P(InfeasibleObjectivesEveryStrategy, AreNeverRead) {
  const SteppedConstraintProblem honest(Junk::none);
  const SteppedConstraintProblem junk(Junk::infeasible);
  const SteppedConstraintProblem control(Junk::feasible);
  for (const UpdateMode update : {UpdateMode::synchronous, UpdateMode::asynchronous}) {
    const std::uint64_t reference = run_hash(honest, GetParam(), update);
    EXPECT_EQ(run_hash(junk, GetParam(), update), reference) << GetParam();
    // The control: the hash does see the objectives of feasible members.
    EXPECT_NE(run_hash(control, GetParam(), update), reference) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(Strategies, InfeasibleObjectivesEveryStrategy,
                         ::testing::Values("sboa", "woa", "jaya", "boa", "sswo"));

}  // namespace
}  // namespace auvplan::optimise
