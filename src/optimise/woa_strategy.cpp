// WOA moves (docs/design/algorithms.md#sec-3-1, checked against the authors' WOA.m): search for prey, encircling,
// spiral bubble-net; the leader comes from the archive.
#include "auvplan/optimise/woa_strategy.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

namespace auvplan::optimise {

Expected<void> WoaOptions::validate() const {
  if (!std::isfinite(spiral_b)) {
    return fail(ErrorCode::invalid_argument, "expected a finite spiral constant", "WoaOptions", "spiral_b");
  }
  return {};
}

WoaStrategy::WoaStrategy(WoaOptions options) : options_(options) {}

std::string WoaStrategy::describe_options() const {
  std::ostringstream o;
  o << "woa.spiral_b=" << options_.spiral_b
    << "\nwoa.random_whale_per_coordinate=" << (options_.random_whale_per_coordinate ? "true" : "false")
    << "\nwoa.greedy_acceptance=" << (options_.greedy_acceptance ? "true" : "false") << "\n";
  return o.str();
}

Acceptance WoaStrategy::acceptance(std::size_t phase) const noexcept {
  static_cast<void>(phase);
  return options_.greedy_acceptance ? Acceptance::greedy : Acceptance::always;
}

void WoaStrategy::propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  const double tau = context.tau();
  const double a = 2.0 - 2.0 * tau;   // 2 -> 0
  const double a2 = -1.0 - tau;       // -1 -> -2
  const double r1 = rng.uniform01();
  const double r2 = rng.uniform01();
  const double big_a = 2.0 * a * r1 - a;
  const double big_c = 2.0 * r2;
  const double l = (a2 - 1.0) * rng.uniform01() + 1.0;  // l in [a2, 1]
  const double p = rng.uniform01();
  const auto x = context.position(i);
  const auto leader = context.leader(i);
  const std::size_t n = context.population_size();
  std::size_t whale = static_cast<std::size_t>(rng.uniform_index(n));
  const double spiral = std::exp(options_.spiral_b * l) * std::cos(2.0 * std::numbers::pi * l);
  for (std::size_t j = 0; j < context.dimension(); ++j) {
    if (p < 0.5) {
      if (std::fabs(big_a) >= 1.0) {
        if (options_.random_whale_per_coordinate && j > 0) whale = static_cast<std::size_t>(rng.uniform_index(n));
        const double rj = context.position(whale)[j];
        y[j] = rj - big_a * std::fabs(big_c * rj - x[j]);  // search for prey
      } else {
        y[j] = leader[j] - big_a * std::fabs(big_c * leader[j] - x[j]);  // encircling
      }
    } else {
      y[j] = std::fabs(leader[j] - x[j]) * spiral + leader[j];  // spiral bubble-net
    }
  }
}

}  // namespace auvplan::optimise
