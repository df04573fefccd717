// Hypervolume of the worst-case front: the upper bounds of the objective intervals of the
// feasible members, measured against a reference point (docs/design/algorithms.md#sec-2-11, docs/design/algorithms.md#z11).
#pragma once

#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/optimise/interval_fitness.hpp"

namespace auvplan::optimise {

// Exact hypervolume (Lebesgue measure of the region dominated by the points and bounded by the
// reference) of minimised points, each of reference.size() coordinates. Points that do not
// strictly dominate the reference in every coordinate contribute nothing. Slicing algorithm
// (HSO), fine for the archive sizes used here (tens of points, <= 4 objectives).
double hypervolume(std::span<const std::vector<double>> points, std::span<const double> reference);

// Hypervolume of the upper bounds of the feasible members of `fitness`.
double worst_case_hypervolume(std::span<const IntervalFitness* const> fitness, std::span<const double> reference);

}  // namespace auvplan::optimise
