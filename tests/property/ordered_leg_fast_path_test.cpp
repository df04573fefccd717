// The evaluator bounds a leg whose cell crossings can all be ordered (a field fixed in time, no end
// point on an interior edge) cell by cell, without the general walk's queue (docs/evaluator.md
// section 10, "Ordered-leg walk"). Property: over random routes on the synthetic map (its jet faster than
// the vehicle: impassable pieces; cells under the fill-mask seabed: invalid ones), the same map
// with a clearance margin and tight limits, its time-varying twin (the boxes hulled over the
// snapshots a leg can meet, the walk repeated as the span widens) and the built-in Map 1, an
// evaluator with the fast path
// gives bit for bit what one without it gives, for a report and for a search: every field of the
// result and every leg's record.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <memory>
#include <string>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "support/evaluator_enclosure.hpp"
#include "support/synthetic_environment.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expect_same_interval(const Interval& a, const Interval& b, const char* what) {
  EXPECT_EQ(bits(a.lo()), bits(b.lo())) << what << ".lo " << a.lo() << " vs " << b.lo();
  EXPECT_EQ(bits(a.hi()), bits(b.hi())) << what << ".hi " << a.hi() << " vs " << b.hi();
}

struct FastPathCounts {
  std::uint64_t legs_with_crossings = 0;  // legs split into two or more pieces
  std::uint64_t impassable_or_invalid = 0;  // routes with an impassable or invalid-cell record
};

FastPathCounts expect_fast_path_bit_identical(const std::shared_ptr<const Environment>& env, EvaluatorOptions options,
                                              const char* name, std::uint64_t cases) {
  FastPathCounts counts;
  options.ordered_leg_fast_path = true;
  auto fast = Evaluator::create(env, options);
  options.ordered_leg_fast_path = false;
  auto general = Evaluator::create(env, options);
  EXPECT_TRUE(fast && general);
  if (!fast || !general) return counts;
  auto ws_fast = fast->make_workspace();
  auto ws_general = general->make_workspace();
  const std::uint64_t seed = testing::test_seed(name);
  RandomStream rs(seed);
  for (std::uint64_t n = 0; n < cases; ++n) {
    SCOPED_TRACE(std::string(name) + " seed " + std::to_string(seed) + " case " + std::to_string(n));
    const std::vector<double> d = testing::random_decision(*fast, rs);
    for (const EvaluationPurpose purpose : {EvaluationPurpose::report, EvaluationPurpose::search}) {
      const EvaluationResult& a = fast->evaluate(d, ws_fast, purpose);
      const EvaluationResult& b = general->evaluate(d, ws_general, purpose);
      expect_same_interval(a.time_s, b.time_s, "time_s");
      expect_same_interval(a.danger, b.danger, "danger");
      expect_same_interval(a.length_m, b.length_m, "length_m");
      expect_same_interval(a.min_clearance_m, b.min_clearance_m, "min_clearance_m");
      EXPECT_EQ(a.feasibility, b.feasibility);
      EXPECT_EQ(a.objectives_computed, b.objectives_computed);
      EXPECT_EQ(bits(a.constraint_violation), bits(b.constraint_violation));
      EXPECT_EQ(bits(a.smoothness), bits(b.smoothness));
      EXPECT_EQ(a.violation_count, b.violation_count);
      EXPECT_EQ(a.violations.size(), b.violations.size());
      if (a.violations.size() != b.violations.size()) return counts;
      bool blocked = false;
      for (std::size_t v = 0; v < a.violations.size(); ++v) {
        EXPECT_EQ(a.violations[v].kind, b.violations[v].kind);
        EXPECT_EQ(a.violations[v].leg, b.violations[v].leg);
        EXPECT_EQ(bits(a.violations[v].amount), bits(b.violations[v].amount));
        blocked = blocked || a.violations[v].kind == ConstraintKind::impassable_leg ||
                  a.violations[v].kind == ConstraintKind::invalid_current_cell;
      }
      const auto legs_a = ws_fast.legs();
      const auto legs_b = ws_general.legs();
      EXPECT_EQ(legs_a.size(), legs_b.size());
      if (legs_a.size() != legs_b.size()) return counts;
      for (std::size_t leg = 0; leg < legs_a.size(); ++leg) {
        SCOPED_TRACE("leg " + std::to_string(leg));
        expect_same_interval(legs_a[leg].arrival_s, legs_b[leg].arrival_s, "arrival_s");
        expect_same_interval(legs_a[leg].time_s, legs_b[leg].time_s, "time_s");
        expect_same_interval(legs_a[leg].clearance_m, legs_b[leg].clearance_m, "clearance_m");
        EXPECT_EQ(legs_a[leg].pieces, legs_b[leg].pieces);
        if (purpose == EvaluationPurpose::report) counts.legs_with_crossings += legs_a[leg].pieces >= 2 ? 1 : 0;
      }
      if (purpose == EvaluationPurpose::report) counts.impassable_or_invalid += blocked ? 1 : 0;
      if (::testing::Test::HasFailure()) return counts;  // one case is enough to read
    }
  }
  return counts;
}

TEST(OrderedLegFastPath, IsBitIdenticalToTheGeneralWalkOnTheSyntheticMap) {
  const auto counts = expect_fast_path_bit_identical(testing::make_synthetic_environment(), {},
                                                     "OrderedLegFastPath.Synthetic", testing::scaled_cases(1500));
  // Both kinds of leg and the impassable / invalid branches were met.
  EXPECT_GT(counts.legs_with_crossings, 0u);
  EXPECT_GT(counts.impassable_or_invalid, 0u);
}

TEST(OrderedLegFastPath, IsBitIdenticalToTheGeneralWalkWithAClearanceMarginAndTightLimits) {
  EvaluatorOptions options;
  options.clearance_margin_m = 150.0;
  options.max_pitch_deg = 10.0;
  options.min_turning_radius_m = 2000.0;
  const auto counts = expect_fast_path_bit_identical(testing::make_synthetic_environment(), options,
                                                     "OrderedLegFastPath.Margin", testing::scaled_cases(800));
  EXPECT_GT(counts.legs_with_crossings, 0u);
}

TEST(OrderedLegFastPath, IsBitIdenticalToTheGeneralWalkWithCurrentsVaryingInTime) {
  const auto counts = expect_fast_path_bit_identical(testing::make_time_varying_environment(), {},
                                                     "OrderedLegFastPath.TimeVarying", testing::scaled_cases(800));
  EXPECT_GT(counts.legs_with_crossings, 0u);
}

TEST(OrderedLegFastPath, IsBitIdenticalToTheGeneralWalkOnTheBuiltinMap1) {
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_TRUE(env) << env.error().describe();
  const auto counts = expect_fast_path_bit_identical(std::make_shared<const Environment>(std::move(*env)),
                                                     evaluator_options_for(*sc), "OrderedLegFastPath.Map1",
                                                     testing::scaled_cases(1500));
  EXPECT_GT(counts.legs_with_crossings, 0u);
}

}  // namespace
}  // namespace auvplan
