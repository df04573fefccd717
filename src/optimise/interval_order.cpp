// Possibility degree, exact midpoint order and interval dominance (docs/design/algorithms.md 2.1-2.2).
#include "auvplan/optimise/interval_order.hpp"

#include "dominance_tally.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::optimise {
namespace {

// Knuth's TwoSum: s + e == a + b exactly (round-to-nearest, no overflow).
inline void two_sum(double a, double b, double& s, double& e) noexcept {
  s = a + b;
  const double b_virtual = s - a;
  const double a_virtual = s - b_virtual;
  e = (a - a_virtual) + (b - b_virtual);
}

// Degenerate rule of docs/design/algorithms.md#z1 for two points: -1 if a < b (beyond the tolerance), +1 if a > b, else 0.
inline int degenerate_order(double a, double b) noexcept {
  const double tolerance = degenerate_tolerance * std::max(std::fabs(a), std::fabs(b));
  if (a < b - tolerance) return -1;
  if (a > b + tolerance) return 1;
  return 0;
}

}  // namespace

int exact_sign_of_sum(double a, double b, double c, double d) noexcept {
  const FpEnvironmentGuard guard;
  const double terms[4] = {a, b, c, d};
  constexpr double safe = 0x1p1020;  // four terms below 2^1020 cannot overflow a partial sum
  bool representable = true;
  for (double x : terms) representable = representable && std::isfinite(x) && std::fabs(x) < safe;
  if (!representable) {
    const double sum = (a + b) + (c + d);
    return sum > 0.0 ? 1 : (sum < 0.0 ? -1 : 0);
  }
  // Shewchuk's Grow-Expansion: h stays a non-overlapping expansion in increasing magnitude whose
  // exact sum is the sum of the terms seen; its sign is that of its largest non-zero component.
  double h[4] = {0.0, 0.0, 0.0, 0.0};
  int n = 0;
  for (double x : terms) {
    double q = x;
    for (int j = 0; j < n; ++j) {
      double s = 0.0;
      double e = 0.0;
      two_sum(q, h[j], s, e);
      h[j] = e;
      q = s;
    }
    h[n++] = q;
  }
  for (int j = n - 1; j >= 0; --j) {
    if (h[j] > 0.0) return 1;
    if (h[j] < 0.0) return -1;
  }
  return 0;
}

double possibility_less_equal(const Interval& a, const Interval& b) noexcept {
  const FpEnvironmentGuard guard;
  const double width_sum = (a.hi() - a.lo()) + (b.hi() - b.lo());
  if (!(width_sum > 0.0)) {
    const int order = degenerate_order(a.lo(), b.lo());
    return order < 0 ? 1.0 : (order > 0 ? 0.0 : 0.5);
  }
  const double p = (b.hi() - a.lo()) / width_sum;
  return std::clamp(p, 0.0, 1.0);
}

namespace detail {
PossibilityPreference possibility_preference_exact(const Interval& a, const Interval& b) noexcept {
  const bool both_points = a.lo() == a.hi() && b.lo() == b.hi();
  // P(A <= B) > 0.5  <=>  (a- + a+) - (b- + b+) < 0 (docs/design/algorithms.md#sec-2-1, property 3), decided by
  // the error-free expansion; two points use the degenerate rule of docs/design/algorithms.md#z1.
  const int order = both_points ? degenerate_order(a.lo(), b.lo()) : exact_sign_of_sum(a.lo(), a.hi(), -b.lo(), -b.hi());
  return order < 0 ? PossibilityPreference::first
                   : (order > 0 ? PossibilityPreference::second : PossibilityPreference::tie);
}
}  // namespace detail

DominanceRelation constrained_dominance_relation(const IntervalFitness& x, const IntervalFitness& y,
                                                 DominanceRule rule) noexcept {
  if (x.feasible != y.feasible) return x.feasible ? DominanceRelation::first_dominates : DominanceRelation::second_dominates;
  if (!x.feasible) {
    if (x.constraint_violation < y.constraint_violation) return DominanceRelation::first_dominates;
    if (y.constraint_violation < x.constraint_violation) return DominanceRelation::second_dominates;
    return DominanceRelation::neither;
  }
  const std::size_t k_count = std::min(x.objective_count, y.objective_count);
  if (k_count == 0) return DominanceRelation::neither;
  if (rule == DominanceRule::bounds) {
    if (dominates(x, y, rule)) return DominanceRelation::first_dominates;
    if (dominates(y, x, rule)) return DominanceRelation::second_dominates;
    return DominanceRelation::neither;
  }
  return detail::tally_dominance(
      k_count, rule, [&](std::size_t k) { return possibility_preference(x.objectives[k], y.objectives[k]); });
}

bool dominates(const IntervalFitness& x, const IntervalFitness& y, DominanceRule rule) noexcept {
  const std::size_t k_count = std::min(x.objective_count, y.objective_count);
  if (k_count == 0) return false;
  switch (rule) {
    case DominanceRule::pareto_possibility: {
      bool strictly_better_somewhere = false;
      for (std::size_t k = 0; k < k_count; ++k) {
        const PossibilityPreference p = possibility_preference(x.objectives[k], y.objectives[k]);
        if (p == PossibilityPreference::second) return false;
        if (p == PossibilityPreference::first) strictly_better_somewhere = true;
      }
      return strictly_better_somewhere;
    }
    case DominanceRule::strict_both: {
      for (std::size_t k = 0; k < k_count; ++k) {
        if (possibility_preference(x.objectives[k], y.objectives[k]) != PossibilityPreference::first) return false;
      }
      return true;
    }
    case DominanceRule::bounds: {
      bool strict = false;
      for (std::size_t k = 0; k < k_count; ++k) {
        const Interval& a = x.objectives[k];
        const Interval& b = y.objectives[k];
        if (a.lo() > b.lo() || a.hi() > b.hi()) return false;
        if (a.lo() < b.lo() || a.hi() < b.hi()) strict = true;
      }
      return strict;
    }
  }
  return false;
}

bool constrained_dominates(const IntervalFitness& x, const IntervalFitness& y, DominanceRule rule) noexcept {
  if (x.feasible != y.feasible) return x.feasible;
  if (!x.feasible) return x.constraint_violation < y.constraint_violation;
  return dominates(x, y, rule);
}

}  // namespace auvplan::optimise
