// OptimiserOptions: the framework's settings, plain structs with documented defaults
// (docs/optimiser.md lists every decision with its Z-number of docs/design/algorithms.md#sec-9).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/interval_order.hpp"

namespace auvplan::optimise {

enum class CrowdingRule : std::uint8_t {
  midpoint = 0,  // NSGA-II crowding on interval midpoints, width tie-break (docs/design/algorithms.md#z3, docs/design/algorithms.md#sec-2-4)
  bounds = 1,    // NSGA-II crowding on the 2k coordinates (lo_k, hi_k) of every objective
};

enum class LeaderRule : std::uint8_t {
  per_individual = 0,  // a fresh binary crowding tournament on the archive for every bird (2.6)
  per_phase = 1,       // one leader per phase (closer to the single-objective code)
};

enum class UpdateMode : std::uint8_t {
  // All candidates of a phase are generated from the population as it stood at the start of the
  // phase, evaluated in parallel, then accepted in index order (default; see docs/optimiser.md
  // "determinism" for why this replaces SBOA's in-place update, docs/design/algorithms.md#sec-1-1).
  synchronous = 0,
  // The original in-place update: bird i sees birds < i already moved in this phase. Evaluations
  // are one at a time, so extra threads give no speed-up; results are still deterministic.
  asynchronous = 1,
};

enum class DecisionFrame : std::uint8_t {
  // Strategies move in coordinates z = x - lb, whose lower bound is 0 in every axis (docs/design/algorithms.md#z32, 2.12);
  // SBOA's multiplicative moves then do not depend on where the problem put its origin.
  lower_bound_origin = 0,
  // Strategies move in the problem's own coordinates (for test functions whose optimum is at the
  // origin, such as the sphere of docs/design/algorithms.md#sec-10-5).
  native = 1,
};

enum class BudgetKind : std::uint8_t { iterations = 0, evaluations = 1 };

struct Budget {
  BudgetKind kind = BudgetKind::iterations;
  std::size_t max_iterations = 600;   // T (seed: 600)
  std::size_t max_evaluations = 0;    // used when kind == evaluations (initial population included)
};

struct MutationOptions {
  bool enabled = true;            // single-point Gaussian mutation (seed Eq. 18, docs/design/algorithms.md#z10, 2.9)
  double probability = 0.2;       // p_mut per disadvantaged member (CV > 0 or rank > 1)
  double sigma_fraction = 0.1;    // sigma_k = sigma_fraction * (ub_k - lb_k), mu = 0
  std::size_t block_size = 1;     // coordinates moved together (3 = one control point of a path);
                                  // a last, shorter block takes the rest of the dimension
  // Also count as disadvantaged a member whose position repeats an earlier member's (our
  // extension of docs/design/algorithms.md#z10: a population of clones is entirely in the first front and would otherwise
  // never be mutated again; seen with WOA on ZDT2, see docs/optimiser.md).
  bool mutate_clones = true;
};

// Optional early stop on the worst-case hypervolume (the seed's "< 0.01 % in 50 generations",
// docs/design/algorithms.md#z11): stop when HV(t) <= HV(t - window) * (1 + min_relative_improvement). Off by default (docs/design/algorithms.md#z11:
// always run T iterations).
struct EarlyStopOptions {
  bool enabled = false;
  std::size_t window_iterations = 50;
  double min_relative_improvement = 1e-4;
};

struct OptimiserOptions {
  std::uint64_t seed = 1;
  std::size_t population_size = 30;     // N (seed: 30 for every algorithm)
  Budget budget{};
  std::size_t threads = 1;              // evaluation threads (results identical for any number)
  std::size_t archive_capacity = 7;     // A_max (docs/design/algorithms.md#z4: every table of the seed lists 7 paths)
  DominanceRule dominance = DominanceRule::pareto_possibility;  // docs/design/algorithms.md#z2
  CrowdingRule crowding = CrowdingRule::midpoint;               // docs/design/algorithms.md#z3
  LeaderRule leader = LeaderRule::per_individual;               // docs/design/algorithms.md#z5
  UpdateMode update = UpdateMode::synchronous;
  DecisionFrame frame = DecisionFrame::lower_bound_origin;      // docs/design/algorithms.md#z32
  MutationOptions mutation{};
  EarlyStopOptions early_stop{};
  // Reference point of the worst-case hypervolume (one value per objective, compared with the
  // upper bounds of the archive). Empty: the problem's hypervolume_reference(); if that is empty
  // too, the hypervolume is reported as NaN.
  std::vector<double> hypervolume_reference{};
  // Archive duplicates: same decision vector, or every objective bound equal within this relative
  // tolerance (docs/design/algorithms.md#sec-2-5).
  double duplicate_tolerance = 1e-12;
  bool record_history = true;           // one ConvergenceRecord per iteration

  // Checks every field against its documented domain; the first violation is returned, naming
  // the field ("budget.max_iterations") and what was expected.
  [[nodiscard]] Expected<void> validate() const;
  // "key=value" lines of every effective setting (for the result's provenance).
  [[nodiscard]] std::string describe() const;
};

}  // namespace auvplan::optimise
