// SBOA moves (docs/design/algorithms.md 1.2-1.5; seed Eq. 16 exploration, Eq. 17 escape) in the interval
// framework (2.11): X_best is the archive leader (2.6), acceptance is 2.7.
#include "auvplan/optimise/sboa_strategy.hpp"

#include <cmath>
#include <sstream>

#include "auvplan/optimise/levy_flight.hpp"

namespace auvplan::optimise {

Expected<void> SboaOptions::validate() const {
  if (!(strategy_switch >= 0.0 && strategy_switch <= 1.0)) {
    return fail(ErrorCode::invalid_argument, "expected a probability in [0, 1]", "SboaOptions", "strategy_switch");
  }
  return {};
}

SboaStrategy::SboaStrategy(SboaOptions options, std::string_view name) : options_(options), name_(name) {}

std::string SboaStrategy::describe_options() const {
  std::ostringstream o;
  o << "sboa.stages=" << (options_.stages == SboaStageBoundaries::seed ? "seed" : "code")
    << "\nsboa.stage2_factor=" << (options_.stage2_factor == SboaStage2Factor::exp_tau_pow4 ? "exp_tau_pow4" : "exp_4tau")
    << "\nsboa.camouflage_array=" << (options_.camouflage_array == SboaRandomArray::uniform ? "uniform" : "normal")
    << "\nsboa.escape_array=" << (options_.escape_array == SboaRandomArray::uniform ? "uniform" : "normal")
    << "\nsboa.escape_draw=" << (options_.escape_draw == SboaEscapeDraw::per_iteration ? "per_iteration" : "per_bird")
    << "\nsboa.strategy_switch=" << options_.strategy_switch << "\n";
  return o.str();
}

void SboaStrategy::begin_phase(const PhaseContext& context, RandomStream& rng) {
  if (context.phase() == 1) {
    // Escape phase: r and X_rand once per iteration, as in the authors' code (docs/design/algorithms.md#z8).
    phase_r_ = rng.uniform01();
    phase_random_ = static_cast<std::size_t>(rng.uniform_index(context.population_size()));
  }
}

void SboaStrategy::propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  if (context.phase() == 0) {
    explore(context, i, rng, y);
  } else {
    escape(context, i, rng, y);
  }
}

// Seed Eq. 16 / docs/design/algorithms.md#sec-1-2: three stages by t/T.
void SboaStrategy::explore(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  const std::size_t d = context.dimension();
  const auto x = context.position(i);
  int stage = 3;
  if (options_.stages == SboaStageBoundaries::seed) {
    if (context.progress_at_most(1, 3)) {
      stage = 1;
    } else if (context.progress_at_most(2, 3)) {
      stage = 2;
    }
  } else {
    // Code: t < T/3 -> 1; T/3 < t < 2T/3 -> 2; else (including t = T/3 and 2T/3) -> 3.
    if (context.progress_below(1, 3)) {
      stage = 1;
    } else if (!context.progress_at_most(1, 3) && context.progress_below(2, 3)) {
      stage = 2;
    }
  }
  const double tau = context.tau();
  if (stage == 1) {
    // Y = X_i + (X_a - X_b) * R1, a, b uniform with replacement.
    const auto a = context.position(static_cast<std::size_t>(rng.uniform_index(context.population_size())));
    const auto b = context.position(static_cast<std::size_t>(rng.uniform_index(context.population_size())));
    for (std::size_t j = 0; j < d; ++j) y[j] = x[j] + (a[j] - b[j]) * rng.uniform01();
  } else if (stage == 2) {
    // Y = L + exp((t/T)^4) (RB - 0.5) * (L - X_i), RB ~ N(0,1): Brownian motion about the leader.
    const auto leader = context.leader(i);
    const double factor = options_.stage2_factor == SboaStage2Factor::exp_tau_pow4 ? std::exp(tau * tau * tau * tau)
                                                                                  : std::exp(4.0 * tau);
    for (std::size_t j = 0; j < d; ++j) y[j] = leader[j] + factor * (rng.normal() - 0.5) * (leader[j] - x[j]);
  } else {
    // Y = L + CF X_i * (0.5 Levy), CF = (1 - t/T)^(2 t/T).
    const auto leader = context.leader(i);
    const double cf = std::pow(1.0 - tau, 2.0 * tau);
    for (std::size_t j = 0; j < d; ++j) y[j] = leader[j] + cf * x[j] * (0.5 * levy_step(rng));
  }
}

// Seed Eq. 17 / docs/design/algorithms.md#sec-1-3: camouflage (C1) or run (C2).
void SboaStrategy::escape(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  const std::size_t d = context.dimension();
  const auto x = context.position(i);
  double r = phase_r_;
  std::size_t random_index = phase_random_;
  if (options_.escape_draw == SboaEscapeDraw::per_bird) {
    r = rng.uniform01();
    random_index = static_cast<std::size_t>(rng.uniform_index(context.population_size()));
  }
  const double tau = context.tau();
  if (r < options_.strategy_switch) {
    // C1: Y = L + (1 - t/T)^2 (2 RB - 1) * X_i.
    const auto leader = context.leader(i);
    const double shrink = (1.0 - tau) * (1.0 - tau);
    for (std::size_t j = 0; j < d; ++j) {
      const double rb = options_.camouflage_array == SboaRandomArray::uniform ? rng.uniform01() : rng.normal();
      y[j] = leader[j] + shrink * (2.0 * rb - 1.0) * x[j];
    }
  } else {
    // C2: Y = X_i + R2 * (X_rand - K X_i), K in {1, 2} per bird.
    const auto xr = context.position(random_index);
    const double k = 1.0 + static_cast<double>(rng.uniform_index(2));
    for (std::size_t j = 0; j < d; ++j) {
      const double r2 = options_.escape_array == SboaRandomArray::uniform ? rng.uniform01() : rng.normal();
      y[j] = x[j] + r2 * (xr[j] - k * x[j]);
    }
  }
}

}  // namespace auvplan::optimise
