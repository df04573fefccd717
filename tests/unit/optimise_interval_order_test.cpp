// Possibility degree (docs/design/algorithms.md#sec-10-1) and interval dominance (10.2).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "auvplan/optimise/interval_order.hpp"
#include "optimise/dominance_keys.hpp"
#include "support/hostile_fp.hpp"
#include "support/test_seed.hpp"

namespace auvplan::optimise {
namespace {

Interval random_interval(RandomStream& rng) {
  const double mid = rng.uniform(-10.0, 10.0);
  const double radius = rng.uniform01() < 0.1 ? 0.0 : rng.uniform(0.0, 5.0);
  return {mid - radius, mid + radius};
}

// Intervals on a dyadic grid: every bound and every sum is exact, so midpoint ties are common and
// the oracle (compare lo + hi) is exact.
Interval grid_interval(RandomStream& rng) {
  const double mid = static_cast<double>(rng.uniform_index(9)) * 0.5;
  const double radius = static_cast<double>(rng.uniform_index(5)) * 0.25;
  return {mid - radius, mid + radius};
}

IntervalFitness fitness_of(std::initializer_list<Interval> objectives) {
  IntervalFitness f;
  f.set_objectives(objectives);
  return f;
}

bool midpoint_pareto(const IntervalFitness& x, const IntervalFitness& y) {
  bool strict = false;
  for (std::size_t k = 0; k < x.objective_count; ++k) {
    const double mx = x.objectives[k].lo() + x.objectives[k].hi();
    const double my = y.objectives[k].lo() + y.objectives[k].hi();
    if (mx > my) return false;
    if (mx < my) strict = true;
  }
  return strict;
}

TEST(PossibilityDegree, KnownValueAndClampToZeroAndOne) {
  // [1,3] vs [2,6]: (6 - 1) / (2 + 4) = 5/6 (docs/design/algorithms.md#sec-2-1 formula).
  EXPECT_DOUBLE_EQ(possibility_less_equal({1.0, 3.0}, {2.0, 6.0}), 5.0 / 6.0);
  EXPECT_EQ(possibility_less_equal({0.0, 1.0}, {2.0, 3.0}), 1.0);  // disjoint, A below B
  EXPECT_EQ(possibility_less_equal({2.0, 3.0}, {0.0, 1.0}), 0.0);
  EXPECT_DOUBLE_EQ(possibility_greater_equal({1.0, 3.0}, {2.0, 6.0}), 1.0 / 6.0);
}

TEST(PossibilityDegree, ComplementarityAndSelfComparisonHoldOnRandomIntervals) {
  RandomStream rng(testing::test_seed("ComplementarityAndSelfComparisonHoldOnRandomIntervals"));
  const std::uint64_t cases = testing::scaled_cases(200000);
  for (std::uint64_t c = 0; c < cases; ++c) {
    const Interval a = random_interval(rng);
    const Interval b = random_interval(rng);
    const double p = possibility_less_equal(a, b);
    const double q = possibility_less_equal(b, a);
    ASSERT_GE(p, 0.0);
    ASSERT_LE(p, 1.0);
    ASSERT_NEAR(p + q, 1.0, 1e-12) << "[" << a.lo() << "," << a.hi() << "] [" << b.lo() << "," << b.hi() << "]";
    ASSERT_EQ(possibility_less_equal(a, a), 0.5);
  }
}

TEST(PossibilityDegree, MidpointEquivalenceOnRandomIntervals) {
  RandomStream rng(testing::test_seed("MidpointEquivalenceOnRandomIntervals"));
  const std::uint64_t cases = testing::scaled_cases(200000);
  for (std::uint64_t c = 0; c < cases; ++c) {
    const bool on_grid = (c % 2) == 0;
    const Interval a = on_grid ? grid_interval(rng) : random_interval(rng);
    const Interval b = on_grid ? grid_interval(rng) : random_interval(rng);
    const PossibilityPreference pref = possibility_preference(a, b);
    const double p = possibility_less_equal(a, b);
    if (a.is_point() && b.is_point()) continue;  // the degenerate rule, tested below
    const double sa = a.lo() + a.hi();
    const double sb = b.lo() + b.hi();
    if (on_grid) {  // exact sums: the preference must be exactly the midpoint order
      ASSERT_EQ(pref == PossibilityPreference::first, sa < sb);
      ASSERT_EQ(pref == PossibilityPreference::tie, sa == sb);
      if (sa == sb) {
        ASSERT_EQ(p, 0.5);
      }
    }
    // The rounded degree agrees with the exact side of 0.5 whenever it is clearly off 0.5.
    if (p > 0.5 + 1e-9) {
      ASSERT_EQ(pref, PossibilityPreference::first);
    }
    if (p < 0.5 - 1e-9) {
      ASSERT_EQ(pref, PossibilityPreference::second);
    }
  }
}

TEST(PossibilityDegree, DegeneratePointsUseTheToleranceRule) {
  EXPECT_EQ(possibility_less_equal(Interval(1.0), Interval(2.0)), 1.0);
  EXPECT_EQ(possibility_less_equal(Interval(2.0), Interval(1.0)), 0.0);
  EXPECT_EQ(possibility_less_equal(Interval(0.0), Interval(0.0)), 0.5);  // danger [0,0] vs [0,0]
  EXPECT_EQ(possibility_less_equal(Interval(1.0), Interval(1.0 + 1e-14)), 0.5);  // within 1e-12 relative
  EXPECT_EQ(possibility_preference(Interval(1.0), Interval(1.0 + 1e-14)), PossibilityPreference::tie);
  EXPECT_EQ(possibility_preference(Interval(1.0), Interval(1.0 + 1e-9)), PossibilityPreference::first);
  // A point against a proper interval is not degenerate: [1,1] vs [0,2] is an exact tie.
  EXPECT_EQ(possibility_less_equal(Interval(1.0), Interval(0.0, 2.0)), 0.5);
}

TEST(ExactSign, DecidesSumsThatRoundingGetsWrong) {
  EXPECT_EQ(exact_sign_of_sum(1e16, 1.0, -1e16, 0.0), 1);
  EXPECT_EQ(exact_sign_of_sum(1.0, 1e-30, -1.0, 0.0), 1);
  EXPECT_EQ(exact_sign_of_sum(0.125, 0.375, -0.25, -0.25), 0);
  // 0.1 + 0.3 < 0.2 + 0.2 exactly in binary64 (0.4000000000000000028 < 0.4000000000000000222).
  EXPECT_EQ(exact_sign_of_sum(0.1, 0.3, -0.2, -0.2), -1);
  EXPECT_EQ(exact_sign_of_sum(HUGE_VAL, 0.0, 0.0, 0.0), 1);
}

// The expansion is error-free only in round-to-nearest (TwoSum), so exact_sign_of_sum holds a guard:
// in every directed mode, with or without FTZ/DAZ, it still decides cancellations whose exact
// sign is known by construction: big + small - big - (small moved by k ulps) has the sign of -k.
TEST(ExactSign, IsExactWhateverTheCallersFpEnvironment) {
  RandomStream rng(testing::test_seed("ExactSign.CallerFpEnvironment"));
  const std::uint64_t cases = testing::scaled_cases(2000);
  for (std::uint64_t c = 0; c < cases; ++c) {
    const double big = std::ldexp(rng.uniform(1.0, 2.0), static_cast<int>(rng.uniform_index(80)));
    const double small = std::ldexp(rng.uniform(1.0, 2.0), -static_cast<int>(rng.uniform_index(80)));
    const int k = static_cast<int>(rng.uniform_index(5)) - 2;  // -2 .. 2 ulps
    double moved = small;
    for (int step = 0; step < (k < 0 ? -k : k); ++step) moved = std::nextafter(moved, k < 0 ? 0.0 : 4.0);
    const int expected = k > 0 ? -1 : (k < 0 ? 1 : 0);
    const bool sign_flip = rng.uniform01() < 0.5;
    const double s = sign_flip ? -1.0 : 1.0;
    for (const testing::HostileFpEnvironment& e : testing::kHostileFpEnvironments) {
      const int got = testing::in_fp_environment(e, [&] { return exact_sign_of_sum(s * big, s * small, -s * big, -s * moved); });
      ASSERT_EQ(got, sign_flip ? -expected : expected) << e.name << " big " << big << " small " << small << " k " << k;
      const int hand = testing::in_fp_environment(e, [] { return exact_sign_of_sum(0.1, 0.3, -0.2, -0.2); });
      ASSERT_EQ(hand, -1) << e.name;
    }
  }
}

TEST(Dominance, DefaultEqualsMidpointParetoDominanceOnRandomIntervals) {
  RandomStream rng(testing::test_seed("DefaultEqualsMidpointParetoDominanceOnRandomIntervals"));
  const std::uint64_t cases = testing::scaled_cases(200000);
  std::uint64_t dominated = 0;
  for (std::uint64_t c = 0; c < cases; ++c) {
    const bool three = (c % 3) == 0;
    IntervalFitness x = three ? fitness_of({grid_interval(rng), grid_interval(rng), grid_interval(rng)})
                              : fitness_of({grid_interval(rng), grid_interval(rng)});
    IntervalFitness y = three ? fitness_of({grid_interval(rng), grid_interval(rng), grid_interval(rng)})
                              : fitness_of({grid_interval(rng), grid_interval(rng)});
    if (c % 2 == 1) {  // generic doubles
      x = fitness_of({random_interval(rng), random_interval(rng)});
      y = fitness_of({random_interval(rng), random_interval(rng)});
    }
    bool points_only = true;
    for (std::size_t k = 0; k < x.objective_count; ++k) {
      points_only = points_only && x.objectives[k].is_point() && y.objectives[k].is_point();
    }
    if (points_only) continue;
    const bool expected = midpoint_pareto(x, y);
    ASSERT_EQ(dominates(x, y, DominanceRule::pareto_possibility), expected);
    dominated += expected ? 1 : 0;
  }
  EXPECT_GT(dominated, cases / 10);  // the comparison was not vacuous
}

TEST(Dominance, EveryRuleIsTransitiveAndIrreflexive) {
  RandomStream rng(testing::test_seed("EveryRuleIsTransitiveAndIrreflexive"));
  const std::uint64_t cases = testing::scaled_cases(100000);
  for (DominanceRule rule : {DominanceRule::pareto_possibility, DominanceRule::strict_both, DominanceRule::bounds}) {
    std::uint64_t chains = 0;
    for (std::uint64_t c = 0; c < cases; ++c) {
      const IntervalFitness x = fitness_of({grid_interval(rng), grid_interval(rng)});
      const IntervalFitness y = fitness_of({grid_interval(rng), grid_interval(rng)});
      const IntervalFitness z = fitness_of({grid_interval(rng), grid_interval(rng)});
      ASSERT_FALSE(dominates(x, x, rule));
      ASSERT_FALSE(dominates(x, y, rule) && dominates(y, x, rule));
      if (dominates(x, y, rule) && dominates(y, z, rule)) {
        ++chains;
        ASSERT_TRUE(dominates(x, z, rule));
      }
    }
    EXPECT_GT(chains, 100U);
  }
}

TEST(Dominance, StrictBothNeverLetsAnEqualObjectiveDominate) {
  RandomStream rng(testing::test_seed("StrictBothNeverLetsAnEqualObjectiveDominate"));
  const std::uint64_t cases = testing::scaled_cases(100000);
  for (std::uint64_t c = 0; c < cases; ++c) {
    const IntervalFitness x = fitness_of({grid_interval(rng), grid_interval(rng)});
    const IntervalFitness y = fitness_of({grid_interval(rng), grid_interval(rng)});
    const bool some_equal = possibility_preference(x.objectives[0], y.objectives[0]) == PossibilityPreference::tie ||
                            possibility_preference(x.objectives[1], y.objectives[1]) == PossibilityPreference::tie;
    if (some_equal) {
      ASSERT_FALSE(dominates(x, y, DominanceRule::strict_both));
    }
    // strict_both is a sub-relation of the default.
    if (dominates(x, y, DominanceRule::strict_both)) {
      ASSERT_TRUE(dominates(x, y, DominanceRule::pareto_possibility));
    }
  }
  // The seed's case: equal danger [0, 0], very different times: no dominance under strict_both.
  const IntervalFitness fast = fitness_of({Interval(300.0, 400.0), Interval(0.0)});
  const IntervalFitness slow = fitness_of({Interval(500.0, 600.0), Interval(0.0)});
  EXPECT_FALSE(dominates(fast, slow, DominanceRule::strict_both));
  EXPECT_TRUE(dominates(fast, slow, DominanceRule::pareto_possibility));
}

TEST(Dominance, BoundsRuleNeedsBothBoundsNoWorse) {
  const IntervalFitness a = fitness_of({Interval(1.0, 3.0), Interval(1.0, 2.0)});
  const IntervalFitness wide = fitness_of({Interval(0.5, 3.5), Interval(1.0, 2.0)});  // same midpoints, wider
  const IntervalFitness worse = fitness_of({Interval(1.0, 3.5), Interval(1.0, 2.0)});
  EXPECT_FALSE(dominates(a, wide, DominanceRule::bounds));
  EXPECT_FALSE(dominates(wide, a, DominanceRule::bounds));
  EXPECT_TRUE(dominates(a, worse, DominanceRule::bounds));
  EXPECT_FALSE(dominates(a, wide, DominanceRule::pareto_possibility));  // equal midpoints
}

TEST(ConstrainedDominance, OnePassAndKeyedRelationsAgreeWithDominates) {
  RandomStream rng(testing::test_seed("OnePassAndKeyedRelationsAgreeWithDominates"));
  const std::uint64_t cases = testing::scaled_cases(100000);
  for (std::uint64_t c = 0; c < cases; ++c) {
    const bool grid = (c % 2) == 0;
    IntervalFitness x = fitness_of({grid ? grid_interval(rng) : random_interval(rng), grid ? grid_interval(rng) : random_interval(rng)});
    IntervalFitness y = fitness_of({grid ? grid_interval(rng) : random_interval(rng), grid ? grid_interval(rng) : random_interval(rng)});
    if (rng.uniform01() < 0.2) {
      x.feasible = false;
      x.constraint_violation = static_cast<double>(rng.uniform_index(3));
    }
    if (rng.uniform01() < 0.2) {
      y.feasible = false;
      y.constraint_violation = static_cast<double>(rng.uniform_index(3));
    }
    for (DominanceRule rule : {DominanceRule::pareto_possibility, DominanceRule::strict_both, DominanceRule::bounds}) {
      const bool xy = constrained_dominates(x, y, rule);
      const bool yx = constrained_dominates(y, x, rule);
      const DominanceRelation expected = xy ? DominanceRelation::first_dominates
                                            : (yx ? DominanceRelation::second_dominates : DominanceRelation::neither);
      ASSERT_EQ(constrained_dominance_relation(x, y, rule), expected);
      const auto kx = detail::make_dominance_key(x);
      const auto ky = detail::make_dominance_key(y);
      ASSERT_EQ(detail::keyed_relation(kx, ky, rule), expected);
    }
  }
}

TEST(ConstrainedDominance, FeasibleBeatsInfeasibleAndSmallerViolationWins) {
  IntervalFitness good = fitness_of({Interval(5.0), Interval(5.0)});
  IntervalFitness bad1 = fitness_of({Interval(0.0), Interval(0.0)});
  IntervalFitness bad2 = bad1;
  bad1.feasible = false;
  bad1.constraint_violation = 1.0;
  bad2.feasible = false;
  bad2.constraint_violation = 2.0;
  for (DominanceRule rule : {DominanceRule::pareto_possibility, DominanceRule::strict_both, DominanceRule::bounds}) {
    EXPECT_TRUE(constrained_dominates(good, bad1, rule));
    EXPECT_FALSE(constrained_dominates(bad1, good, rule));
    EXPECT_TRUE(constrained_dominates(bad1, bad2, rule));
    EXPECT_FALSE(constrained_dominates(bad2, bad1, rule));
    EXPECT_FALSE(constrained_dominates(bad1, bad1, rule));
  }
}

}  // namespace
}  // namespace auvplan::optimise
