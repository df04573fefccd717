// Mantegna's Levy-stable step (docs/design/algorithms.md#sec-1-4).
#include "auvplan/optimise/levy_flight.hpp"

#include <cmath>
#include <numbers>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::optimise {

double mantegna_sigma_u(double beta) noexcept {
  const FpEnvironmentGuard guard;
  const double numerator = std::tgamma(1.0 + beta) * std::sin(std::numbers::pi * beta / 2.0);
  const double denominator = std::tgamma((1.0 + beta) / 2.0) * beta * std::pow(2.0, (beta - 1.0) / 2.0);
  return std::pow(numerator / denominator, 1.0 / beta);
}

double levy_step(RandomStream& rng) noexcept {
  const double u = rng.normal() * mantegna_sigma_u_beta_1_5;
  double v = rng.normal();
  while (v == 0.0) v = rng.normal();  // |v|^(-1/beta) would be infinite
  // |v|^(1/1.5) = |v|^(2/3) = cbrt(v^2): cbrt is exact-ish and cheaper than pow.
  return u / std::cbrt(v * v);
}

void levy_steps(RandomStream& rng, std::span<double> out) noexcept {
  const FpEnvironmentGuard guard;
  for (double& x : out) x = levy_step(rng);
}

}  // namespace auvplan::optimise
