// Precomputed comparison keys for the O(N^2) dominance loops (first front, archive filter): the
// sums lo + hi of every objective, computed once per member instead of once per pair. The
// decisions are exactly those of constrained_dominance_relation (same fast filter, same exact
// fall-back), only cheaper.
#pragma once

#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>

#include "auvplan/optimise/interval_order.hpp"
#include "dominance_tally.hpp"

namespace auvplan::optimise::detail {

struct DominanceKey {
  const IntervalFitness* fitness = nullptr;
  std::array<double, IntervalFitness::max_objectives> sum{};
  std::array<double, IntervalFitness::max_objectives> magnitude{};
  std::array<bool, IntervalFitness::max_objectives> point{};
};

inline DominanceKey make_dominance_key(const IntervalFitness& f) noexcept {
  DominanceKey key;
  key.fitness = &f;
  for (std::size_t k = 0; k < f.objective_count; ++k) {
    key.sum[k] = f.objectives[k].lo() + f.objectives[k].hi();
    key.magnitude[k] = std::fabs(key.sum[k]);
    key.point[k] = f.objectives[k].lo() == f.objectives[k].hi();
  }
  return key;
}

// Same as possibility_preference(x_k, y_k), with the sums taken from the keys.
inline PossibilityPreference keyed_preference(const DominanceKey& x, const DominanceKey& y, std::size_t k) noexcept {
  const double difference = x.sum[k] - y.sum[k];
  if (!(x.point[k] && y.point[k]) && std::fabs(difference) > 0x1p-50 * (x.magnitude[k] + y.magnitude[k]) &&
      std::fabs(difference) <= DBL_MAX) {
    return difference < 0.0 ? PossibilityPreference::first : PossibilityPreference::second;
  }
  return possibility_preference(x.fitness->objectives[k], y.fitness->objectives[k]);
}

// Same as constrained_dominance_relation(*x.fitness, *y.fitness, rule).
inline DominanceRelation keyed_relation(const DominanceKey& x, const DominanceKey& y, DominanceRule rule) noexcept {
  const IntervalFitness& fx = *x.fitness;
  const IntervalFitness& fy = *y.fitness;
  if (rule == DominanceRule::bounds || fx.feasible != fy.feasible || !fx.feasible) {
    return constrained_dominance_relation(fx, fy, rule);
  }
  const std::size_t k_count = fx.objective_count < fy.objective_count ? fx.objective_count : fy.objective_count;
  if (k_count == 0) return DominanceRelation::neither;
  return tally_dominance(k_count, rule, [&](std::size_t k) { return keyed_preference(x, y, k); });
}

}  // namespace auvplan::optimise::detail
