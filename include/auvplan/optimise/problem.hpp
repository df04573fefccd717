// Problem: what the optimiser framework needs from a problem (the AUV path evaluator, a test
// function such as ZDT1, ...). The framework never depends on a concrete problem.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/interval_fitness.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::optimise {

// Per-thread scratch memory of a problem. The optimiser asks the problem for one workspace per
// evaluation thread before the run and hands each thread its own, so that evaluate() needs no
// heap allocation and no locking. Problems derive their own workspace type from this.
class EvaluationWorkspace {
 public:
  EvaluationWorkspace() = default;
  EvaluationWorkspace(const EvaluationWorkspace&) = delete;
  EvaluationWorkspace& operator=(const EvaluationWorkspace&) = delete;
  virtual ~EvaluationWorkspace() = default;
};

// An optional transform between the coordinates a strategy moves in ("encoded", e.g. the spherical
// leg encoding of IMOSSWO, docs/design/algorithms.md#sec-3-4) and the problem's decision vector. The path layer
// supplies one; generic problems have none. decode() must be thread-safe (const, no shared state).
class DecisionEncoding {
 public:
  virtual ~DecisionEncoding() = default;
  [[nodiscard]] virtual std::size_t encoded_dimension() const noexcept = 0;
  [[nodiscard]] virtual std::span<const double> encoded_lower_bounds() const noexcept = 0;
  [[nodiscard]] virtual std::span<const double> encoded_upper_bounds() const noexcept = 0;
  // encoded (encoded_dimension) -> decision (Problem::dimension), e.g. legs -> control points.
  virtual void decode(std::span<const double> encoded, std::span<double> decision) const noexcept = 0;
  // decision -> encoded; used only for problem-provided initial points.
  virtual void encode(std::span<const double> decision, std::span<double> encoded) const noexcept = 0;
};

class Problem {
 public:
  virtual ~Problem() = default;

  // Number of decision variables D and of objectives k (1 <= k <= IntervalFitness::max_objectives).
  [[nodiscard]] virtual std::size_t dimension() const noexcept = 0;
  [[nodiscard]] virtual std::size_t objective_count() const noexcept = 0;
  // Box bounds of the decision vector, each of size dimension(), finite, lower < upper.
  [[nodiscard]] virtual std::span<const double> lower_bounds() const noexcept = 0;
  [[nodiscard]] virtual std::span<const double> upper_bounds() const noexcept = 0;

  // One workspace per evaluation thread. The default is an empty workspace.
  [[nodiscard]] virtual std::unique_ptr<EvaluationWorkspace> make_workspace() const {
    return std::make_unique<EvaluationWorkspace>();
  }

  // Evaluate one decision vector. Called concurrently from several threads, each with its own
  // workspace: must not modify shared state. An error stops the run and is returned by optimise().
  [[nodiscard]] virtual Expected<IntervalFitness> evaluate(std::span<const double> decision,
                                                           EvaluationWorkspace& workspace) const = 0;

  // Smoothness score for the final choice (docs/design/algorithms.md#sec-2-10; lower = smoother). The default
  // returns fitness.smoothness (NaN when the problem reports none).
  [[nodiscard]] virtual double smoothness(std::span<const double> decision, const IntervalFitness& fitness) const {
    static_cast<void>(decision);
    return fitness.smoothness;
  }

  // Optional encoding for strategies that move in other coordinates (IMOSSWO); nullptr = none.
  [[nodiscard]] virtual const DecisionEncoding* encoding() const noexcept { return nullptr; }

  // Optional initial point of individual `index` (e.g. the line-seeded start of decision docs/design/algorithms.md#z13).
  // Return false to let the optimiser draw it uniformly in the bounds.
  virtual bool initial_decision(std::size_t index, RandomStream& rng, std::span<double> decision) const {
    static_cast<void>(index);
    static_cast<void>(rng);
    static_cast<void>(decision);
    return false;
  }

  // Optional reference point of the worst-case hypervolume (one value per objective); empty = none.
  [[nodiscard]] virtual std::vector<double> hypervolume_reference() const { return {}; }
};

}  // namespace auvplan::optimise
