// Levy flight by Mantegna's algorithm (docs/design/algorithms.md#sec-1-4; Mantegna, Phys. Rev. E 49, 4677, 1994).
#pragma once

#include <span>

#include "auvplan/config.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::optimise {

// sigma_u for beta = 1.5: [Gamma(1+b) sin(pi b/2) / (Gamma((1+b)/2) b 2^((b-1)/2))]^(1/b).
inline constexpr double mantegna_sigma_u_beta_1_5 = 0.6965745025576967;

// sigma_u for any beta in (0, 2], from the formula above (std::tgamma).
double mantegna_sigma_u(double beta) noexcept;

// One Levy(1.5) step u / |v|^(1/beta), u ~ N(0, sigma_u^2), v ~ N(0, 1) (v = 0 is redrawn).
double levy_step(RandomStream& rng) noexcept;
// D independent steps.
void levy_steps(RandomStream& rng, std::span<double> out) noexcept;

}  // namespace auvplan::optimise
