// The one place that turns per-objective possibility preferences into a dominance relation
// (docs/design/algorithms.md#sec-2-2): pareto_possibility = preferred in some objective and in none the other way;
// strict_both = strictly preferred in every objective (the seed's literal Eq. 15). Shared by the
// public relation (interval_order.cpp) and the keyed fast path of the ranking (dominance_keys.hpp).
#pragma once

#include <cstddef>

#include "auvplan/optimise/interval_order.hpp"

namespace auvplan::optimise::detail {

// preference_of(k) gives the PossibilityPreference of objective k; k_count > 0.
template <class PreferenceOf>
DominanceRelation tally_dominance(std::size_t k_count, DominanceRule rule, PreferenceOf&& preference_of) noexcept {
  std::size_t first = 0;
  std::size_t second = 0;
  for (std::size_t k = 0; k < k_count; ++k) {
    const PossibilityPreference p = preference_of(k);
    if (p == PossibilityPreference::first) ++first;
    if (p == PossibilityPreference::second) ++second;
    if (first > 0 && second > 0) return DominanceRelation::neither;
  }
  if (rule == DominanceRule::pareto_possibility) {
    if (first > 0 && second == 0) return DominanceRelation::first_dominates;
    if (second > 0 && first == 0) return DominanceRelation::second_dominates;
    return DominanceRelation::neither;
  }
  if (first == k_count) return DominanceRelation::first_dominates;
  if (second == k_count) return DominanceRelation::second_dominates;
  return DominanceRelation::neither;
}

}  // namespace auvplan::optimise::detail
