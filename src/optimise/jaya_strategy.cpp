// JAYA move (docs/design/algorithms.md#sec-3-2; Rao 2016): towards the best, away from the worst.
#include "auvplan/optimise/jaya_strategy.hpp"

#include <cmath>

namespace auvplan::optimise {

void JayaStrategy::begin_phase(const PhaseContext& context, RandomStream& rng) {
  static_cast<void>(rng);
  worst_ = context.worst_index();
}

void JayaStrategy::propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  const auto x = context.position(i);
  const auto best = context.leader(i);
  const auto worst = context.position(worst_);
  for (std::size_t j = 0; j < context.dimension(); ++j) {
    const double r1 = rng.uniform01();
    const double r2 = rng.uniform01();
    // Y = X + r1 (best - |X|) - r2 (worst - |X|); r1, r2 per candidate and coordinate.
    y[j] = x[j] + r1 * (best[j] - std::fabs(x[j])) - r2 * (worst[j] - std::fabs(x[j]));
  }
}

}  // namespace auvplan::optimise
