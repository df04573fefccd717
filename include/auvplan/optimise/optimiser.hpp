// optimise(): one run of a strategy on a problem inside the interval multi-objective framework
// (docs/design/algorithms.md#sec-2-11): population, parallel evaluation, acceptance, archive, mutation, budget,
// progress, final choice by smoothness.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/external_archive.hpp"
#include "auvplan/optimise/interval_fitness.hpp"
#include "auvplan/optimise/optimiser_options.hpp"
#include "auvplan/optimise/problem.hpp"
#include "auvplan/optimise/strategy.hpp"

namespace auvplan::optimise {

struct ConvergenceRecord {
  std::size_t iteration = 0;       // 0 = after the initial population
  std::size_t evaluations = 0;     // cumulative
  std::size_t archive_size = 0;
  std::size_t feasible_in_population = 0;
  double hypervolume = std::numeric_limits<double>::quiet_NaN();  // worst-case front; NaN if no reference
};

// What the progress callback receives after every iteration (and after the initial population).
struct ProgressReport {
  ConvergenceRecord record;
  std::size_t max_iterations = 0;   // 0 when the budget is in evaluations
  std::size_t max_evaluations = 0;  // 0 when the budget is in iterations
};
// Return false to stop the run (the result is still returned, with stop_reason == cancelled).
using ProgressCallback = std::function<bool(const ProgressReport&)>;

enum class StopReason : std::uint8_t { iterations = 0, evaluations = 1, early_stop = 2, cancelled = 3 };

struct ArchiveEntry {
  std::vector<double> decision;  // the problem's decision vector
  IntervalFitness fitness;       // intervals, CV, feasibility, reasons, reporting values
  double smoothness = std::numeric_limits<double>::quiet_NaN();  // Problem::smoothness
};

struct OptimiserResult {
  std::vector<ArchiveEntry> archive;     // in archive order (deterministic)
  std::size_t chosen = 0;                // index into archive: smallest smoothness (2.10)
  std::vector<ConvergenceRecord> history;
  OptimiserOptions options;              // the effective options
  std::string strategy;                  // strategy name
  std::string strategy_options;          // Strategy::describe_options()
  std::uint64_t seed = 0;
  std::size_t iterations = 0;            // completed iterations
  std::size_t evaluations = 0;
  StopReason stop_reason = StopReason::iterations;
  bool used_problem_encoding = false;
  std::vector<double> hypervolume_reference;
};

// Runs `strategy` on `problem`. Errors: invalid options (invalid_argument naming the field), a
// problem whose bounds or sizes are unusable, or the first error a problem evaluation returned.
Expected<OptimiserResult> optimise(const Problem& problem, Strategy& strategy, const OptimiserOptions& options,
                                   const ProgressCallback& progress = {});

// A 64-bit hash of the archive (decision vectors, objective bounds, CV and feasibility, bit by bit)
// and the chosen index: the golden determinism fingerprint of a run.
std::uint64_t archive_hash(const OptimiserResult& result) noexcept;

}  // namespace auvplan::optimise
