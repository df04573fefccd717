// Behaviour of Interval that does not need an exact oracle: construction, special values,
// verdict comparisons and the documented refusal to clamp.
#include <gtest/gtest.h>

#include <cfenv>
#include <cfloat>
#include <cmath>
#include <limits>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan {
namespace {

TEST(IntervalBasics, PointIntervalsAreExactAndDegenerate) {
  const Interval x(0.1);
  EXPECT_EQ(x.lo(), 0.1);
  EXPECT_EQ(x.hi(), 0.1);
  EXPECT_TRUE(x.is_point());
}

TEST(IntervalBasics, MakeRejectsNanAndReversedBounds) {
  EXPECT_EQ(Interval::make(std::nan(""), 1.0).error().code, ErrorCode::non_finite_input);
  EXPECT_EQ(Interval::make(2.0, 1.0).error().code, ErrorCode::invalid_argument);
  EXPECT_TRUE(Interval::make(-1.0, 1.0).has_value());
}

TEST(IntervalBasics, InexactOperationsHaveNonZeroWidthAndContainTheRoundedResult) {
  const FpEnvironmentGuard guard;
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_LT(third.lo(), 1.0 / 3.0);
  EXPECT_GT(third.hi(), 1.0 / 3.0);
}

TEST(IntervalBasics, SqrtOfIntervalBelowZeroIsReportedNotClamped) {
  const auto result = checked_sqrt(Interval(-1.0, 4.0));
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code, ErrorCode::math_domain);
  const auto partial = sqrt_of_nonnegative_part(Interval(-1.0, 4.0));
  EXPECT_EQ(partial.argument_nonnegative, Verdict::Unknown);
  EXPECT_LE(partial.value.hi(), 2.0 + 1e-15);
  EXPECT_GE(partial.value.hi(), 2.0);
  EXPECT_EQ(sqrt_of_nonnegative_part(Interval(-2.0, -1.0)).argument_nonnegative, Verdict::Refuted);
}

TEST(IntervalBasics, DivisionByIntervalContainingZeroIsTheWholeLine) {
  const Interval q = Interval(1.0) / Interval(-1.0, 1.0);
  EXPECT_EQ(q.lo(), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(q.hi(), std::numeric_limits<double>::infinity());
}

TEST(IntervalBasics, ZeroTimesInfinityIsTheWholeLineNotNan) {
  const Interval p = Interval(0.0) * Interval::entire();
  EXPECT_FALSE(std::isnan(p.lo()));
  EXPECT_EQ(p, Interval::entire());
}

// Fuzz finding I1 (docs/fuzzing.md): [x, inf] - [inf, inf] computed inf - inf = NaN as its upper
// bound. An operand [+inf, +inf] or [-inf, -inf] holds no real, so the bound becomes infinite.
TEST(IntervalBasics, InfinityMinusInfinityGivesAnInfiniteBoundNotNan) {
  const FpEnvironmentGuard guard;
  const double inf = std::numeric_limits<double>::infinity();
  const Interval d = Interval(-DBL_MIN, inf) - Interval(inf, inf);
  EXPECT_EQ(d, Interval(-inf, inf));
  const Interval s = Interval(inf, inf) + Interval(-inf, 1.0);
  EXPECT_EQ(s, Interval(-inf, inf));
  const Interval t = Interval(1.0, 2.0) + Interval(-inf, -inf);
  EXPECT_EQ(t.lo(), -inf);
  EXPECT_EQ(t.hi(), -DBL_MAX);  // round_up(-inf): the largest finite value above it
  // NaN operands still give NaN bounds (the flag of invalid input), not a silent whole line.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Interval n = Interval(nan, nan) + Interval(1.0);
  EXPECT_TRUE(std::isnan(n.lo()) && std::isnan(n.hi()));
}

TEST(IntervalBasics, OverflowGivesInfiniteUpperBoundAndFiniteLowerBound) {
  const FpEnvironmentGuard guard;
  const Interval big = Interval(DBL_MAX) + Interval(DBL_MAX);
  EXPECT_EQ(big.hi(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(big.lo(), DBL_MAX);  // the exact sum exceeds DBL_MAX; DBL_MAX is a valid lower bound
}

TEST(IntervalBasics, SquareOfIntervalStraddlingZeroStartsAtZero) {
  const Interval s = square(Interval(-2.0, 3.0));
  EXPECT_EQ(s.lo(), 0.0);
  EXPECT_GE(s.hi(), 9.0);
}

TEST(IntervalBasics, ComparisonsAreThreeValued) {
  EXPECT_EQ(certainly_less(Interval(0.0, 1.0), Interval(2.0, 3.0)), Verdict::Proven);
  EXPECT_EQ(certainly_less(Interval(2.0, 3.0), Interval(0.0, 1.0)), Verdict::Refuted);
  EXPECT_EQ(certainly_less(Interval(0.0, 2.5), Interval(2.0, 3.0)), Verdict::Unknown);
  EXPECT_EQ(verdict_and(Verdict::Proven, Verdict::Unknown), Verdict::Unknown);
  EXPECT_EQ(verdict_or(Verdict::Refuted, Verdict::Proven), Verdict::Proven);
  EXPECT_TRUE(possibly_true(Verdict::Unknown));
  EXPECT_FALSE(is_proven(Verdict::Unknown));
}

TEST(IntervalBasics, HullAndIntersection) {
  EXPECT_EQ(hull(Interval(0.0, 1.0), Interval(3.0, 4.0)), Interval(0.0, 4.0));
  EXPECT_FALSE(intersection(Interval(0.0, 1.0), Interval(3.0, 4.0)).has_value());
  EXPECT_EQ(*intersection(Interval(0.0, 2.0), Interval(1.0, 4.0)), Interval(1.0, 2.0));
}

TEST(FpEnvironment, SelfTestPassesOnThisMachine) {
  const FpSelfTestReport r = run_fp_self_test();
  EXPECT_TRUE(r.round_to_nearest_ties_even);
  EXPECT_TRUE(r.gradual_underflow);
  EXPECT_TRUE(r.directed_rounding_honoured);
  EXPECT_TRUE(r.correctly_rounded_sqrt);
  EXPECT_TRUE(r.outward_widening_sound);
  EXPECT_TRUE(r.guard_restores_environment);
  EXPECT_TRUE(kernel_ready().has_value());
}

TEST(FpEnvironment, GuardRestoresUpwardRoundingAfterScope) {
  std::fesetround(FE_UPWARD);
  {
    const FpEnvironmentGuard guard;
    EXPECT_TRUE(guard.changed_environment());
    EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  }
  EXPECT_EQ(std::fegetround(), FE_UPWARD);
  std::fesetround(FE_TONEAREST);
}

}  // namespace
}  // namespace auvplan
