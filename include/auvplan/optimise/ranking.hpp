// Interval non-dominated sorting (docs/design/algorithms.md#sec-2-3), crowding distance for intervals (2.4, docs/design/algorithms.md#z3)
// and the crowded comparison (2.8).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/optimise/interval_fitness.hpp"
#include "auvplan/optimise/interval_order.hpp"
#include "auvplan/optimise/optimiser_options.hpp"

namespace auvplan::optimise {

// Fast non-dominated sorting (Deb et al. 2002) under Deb's constrained domination with `rule`.
// Returns the fronts F1, F2, ... as lists of indices into `fitness` (each in increasing index
// order); rank_out[i] receives the 0-based front index of i.
std::vector<std::vector<std::size_t>> non_dominated_fronts(std::span<const IntervalFitness> fitness,
                                                           DominanceRule rule, std::vector<std::size_t>& rank_out);

// Crowding distance of the members of one front (NSGA-II formula, docs/design/algorithms.md#sec-2-4):
// `crowding_out[m]` and `width_out[m]` belong to member `front[m]`. Extremes get +infinity. The
// width is the normalised total width sum_k w(f_k) / range_k (range_k = spread of the midpoints,
// or 1 when the spread is 0), the tie-break that prefers less uncertain members. Sorting ties are
// broken by width, then by index, so the result is deterministic.
void front_crowding(std::span<const IntervalFitness> fitness, std::span<const std::size_t> front, CrowdingRule rule,
                    std::span<double> crowding_out, std::span<double> width_out);

// Ranks, crowding and widths of a whole population (the state a phase starts from).
struct PopulationRanking {
  std::vector<std::size_t> rank;     // 0-based front index
  std::vector<double> crowding;      // within its own front
  std::vector<double> width;         // normalised total width within its own front
  std::vector<std::vector<std::size_t>> fronts;
};
void rank_population(std::span<const IntervalFitness> fitness, DominanceRule rule, CrowdingRule crowding_rule,
                     PopulationRanking& out);

// Only the first front (constrained non-dominated members, increasing index): the cheap part of
// a ranking, enough for the archive update and for choosing whom to mutate.
void first_front(std::span<const IntervalFitness> fitness, DominanceRule rule, std::vector<std::size_t>& front_out);

// Crowded comparison a <_c b (docs/design/algorithms.md#sec-2-8): "a is fitter than b". Order: smaller CV (an
// infeasible point counts as worse than any feasible one), smaller rank, larger crowding, smaller
// width, smaller index.
bool crowded_fitter(const PopulationRanking& ranking, std::span<const IntervalFitness> fitness, std::size_t a,
                    std::size_t b) noexcept;

}  // namespace auvplan::optimise
