// The interval order of the optimiser: possibility degree (docs/design/algorithms.md#sec-2-1, decision docs/design/algorithms.md#z1),
// interval dominance (2.2, decision docs/design/algorithms.md#z2) and Deb's constrained domination.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>

#include "auvplan/config.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/optimise/interval_fitness.hpp"

namespace auvplan::optimise {

// Relative tolerance of the degenerate possibility rule (docs/design/algorithms.md#z1): two points a, b are "equal" when
// |a - b| <= degenerate_tolerance * max(|a|, |b|).
inline constexpr double degenerate_tolerance = 1e-12;

// P(A <= B) = clamp((b+ - a-) / (w(A) + w(B)), 0, 1) (standard model; seed Eq. 14 with its label
// corrected, docs/design/algorithms.md#z1). Both points (w(A) + w(B) = 0): 1 if a < b - eps, 0 if a > b + eps, else 0.5.
double possibility_less_equal(const Interval& a, const Interval& b) noexcept;
// P(A >= B) = P(B <= A).
inline double possibility_greater_equal(const Interval& a, const Interval& b) noexcept {
  return possibility_less_equal(b, a);
}

// Which side of 0.5 P(A <= B) lies on, decided exactly. For non-degenerate pairs,
// P(A <= B) > 0.5 <=> mid(A) < mid(B) (docs/design/algorithms.md#sec-2-1 property 3); the sign of
// (a- + a+) - (b- + b+) is computed without rounding error (an error-free expansion), so ties of
// the midpoints are recognised exactly, which the rounded quotient cannot promise.
enum class PossibilityPreference : std::int8_t {
  first = -1,   // P(A <= B) > 0.5: A is more likely the smaller
  tie = 0,      // P(A <= B) = 0.5
  second = 1,   // P(A <= B) < 0.5
};
namespace detail {
// The slow path of possibility_preference (points, near-ties): out of line.
PossibilityPreference possibility_preference_exact(const Interval& a, const Interval& b) noexcept;
}  // namespace detail

// Inline fast path: each rounded sum lo + hi is within 2^-53 of its magnitude, so when the rounded
// sums differ by more than 2^-50 (|sa| + |sb|) the sign of their difference is already exact.
// Points (the degenerate rule) and near-ties take the exact path.
inline PossibilityPreference possibility_preference(const Interval& a, const Interval& b) noexcept {
  if (a.lo() == b.lo() && a.hi() == b.hi()) return PossibilityPreference::tie;  // equal intervals (clones)
  const double sa = a.lo() + a.hi();
  const double sb = b.lo() + b.hi();
  const double difference = sa - sb;
  const bool both_points = a.lo() == a.hi() && b.lo() == b.hi();
  if (!both_points && std::fabs(difference) > 0x1p-50 * (std::fabs(sa) + std::fabs(sb)) &&
      std::fabs(difference) <= DBL_MAX) {
    return difference < 0.0 ? PossibilityPreference::first : PossibilityPreference::second;
  }
  return detail::possibility_preference_exact(a, b);
}

enum class DominanceRule : std::uint8_t {
  // Default (docs/design/algorithms.md#z2): for all k P(f_k(x) <= f_k(y)) >= 0.5 and for some k > 0.5; equals Pareto
  // dominance of the midpoint vectors.
  pareto_possibility = 0,
  // The seed's literal Eq. 15: P(f_k(x) <= f_k(y)) > 0.5 for every k (strict in all objectives).
  strict_both = 1,
  // Limbourg & Aponte: x- <= y- and x+ <= y+ in every objective, strict in one bound of one.
  bounds = 2,
};

// Both directions of constrained domination in one pass over the objectives.
enum class DominanceRelation : std::int8_t { first_dominates = -1, neither = 0, second_dominates = 1 };
DominanceRelation constrained_dominance_relation(const IntervalFitness& x, const IntervalFitness& y,
                                                 DominanceRule rule) noexcept;

// x dominates y by the objective intervals alone (feasibility ignored). Both must have the same
// objective_count.
bool dominates(const IntervalFitness& x, const IntervalFitness& y, DominanceRule rule) noexcept;

// Deb's constrained domination: a feasible x beats an infeasible y; of two infeasible points the
// smaller constraint violation wins; of two feasible ones `dominates` decides.
bool constrained_dominates(const IntervalFitness& x, const IntervalFitness& y, DominanceRule rule) noexcept;

// Exact sign (-1, 0, +1) of a + b + c + d for finite doubles (Shewchuk's grow-expansion); used by
// possibility_preference. Falls back to the rounded sum when an input is not finite or the sum
// could overflow.
int exact_sign_of_sum(double a, double b, double c, double d) noexcept;

}  // namespace auvplan::optimise
