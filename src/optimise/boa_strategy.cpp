// Bobcat Optimization Algorithm moves (docs/design/algorithms.md#sec-3-3; a reconstruction, docs/design/algorithms.md#z30).
#include "auvplan/optimise/boa_strategy.hpp"

#include <sstream>

namespace auvplan::optimise {

Expected<void> BoaOptions::validate() const { return {}; }

BoaStrategy::BoaStrategy(BoaOptions options) : options_(options) {}

std::string BoaStrategy::describe_options() const {
  return std::string("boa.phase1_coefficient=") +
         (options_.phase1_coefficient == BoaPhase1Coefficient::one_minus_two_r ? "one_minus_two_r" : "r") + "\n";
}

void BoaStrategy::propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  const auto x = context.position(i);
  const std::size_t d = context.dimension();
  if (context.phase() == 0) {
    // Phase 1, moving towards the prey: SP uniform among the fitter members (crowded comparison),
    // or the leader if no member is fitter.
    const std::size_t n = context.population_size();
    std::size_t fitter_count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (k != i && context.fitter(k, i)) ++fitter_count;
    }
    std::span<const double> prey;
    if (fitter_count == 0) {
      prey = context.leader(i);
    } else {
      std::size_t pick = static_cast<std::size_t>(rng.uniform_index(fitter_count));
      for (std::size_t k = 0; k < n; ++k) {
        if (k != i && context.fitter(k, i)) {
          if (pick == 0) {
            prey = context.position(k);
            break;
          }
          --pick;
        }
      }
    }
    for (std::size_t j = 0; j < d; ++j) {
      const double r = rng.uniform01();
      const double intensity = 1.0 + static_cast<double>(rng.uniform_index(2));  // I in {1, 2}
      const double coefficient = options_.phase1_coefficient == BoaPhase1Coefficient::one_minus_two_r ? 1.0 - 2.0 * r : r;
      y[j] = x[j] + coefficient * (prey[j] - intensity * x[j]);
    }
  } else {
    // Phase 2, chasing: Y = X + (1 - 2r) / (1 + t) * X.
    const double t = static_cast<double>(context.iteration());
    for (std::size_t j = 0; j < d; ++j) {
      const double r = rng.uniform01();
      y[j] = x[j] + ((1.0 - 2.0 * r) / (1.0 + t)) * x[j];
    }
  }
}

}  // namespace auvplan::optimise
