// Spider Wasp Optimizer moves (docs/design/algorithms.md#sec-3-4, checked against the authors' SWO.m): hunting
// and nesting, or mating, chosen once per iteration; out-of-bounds coordinates are re-drawn.
#include "auvplan/optimise/sswo_strategy.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "auvplan/optimise/levy_flight.hpp"

namespace auvplan::optimise {

Expected<void> SswoOptions::validate() const {
  if (!(trade_off >= 0.0 && trade_off <= 1.0)) {
    return fail(ErrorCode::invalid_argument, "expected a probability in [0, 1]", "SswoOptions", "trade_off");
  }
  if (!(crossover_rate >= 0.0 && crossover_rate <= 1.0)) {
    return fail(ErrorCode::invalid_argument, "expected a probability in [0, 1]", "SswoOptions", "crossover_rate");
  }
  if (!std::isfinite(levy_scale)) {
    return fail(ErrorCode::invalid_argument, "expected a finite scale", "SswoOptions", "levy_scale");
  }
  return {};
}

SswoStrategy::SswoStrategy(SswoOptions options) : options_(options) {}

std::string SswoStrategy::describe_options() const {
  std::ostringstream o;
  o << "sswo.trade_off=" << options_.trade_off << "\nsswo.crossover_rate=" << options_.crossover_rate
    << "\nsswo.levy_scale=" << options_.levy_scale
    << "\nsswo.use_problem_encoding=" << (options_.use_problem_encoding ? "true" : "false")
    << "\nsswo.bound_repair=" << (options_.bound_repair == BoundRepair::redraw ? "redraw" : "clamp")
    << "\nsswo.population_reduction=false\n";
  return o.str();
}

BoundRepair SswoStrategy::bound_repair(std::size_t phase) const noexcept {
  static_cast<void>(phase);
  return options_.bound_repair;
}

void SswoStrategy::start(const RunInfo& info) { permutation_.assign(info.population_size, 0); }

void SswoStrategy::begin_phase(const PhaseContext& context, RandomStream& rng) {
  hunting_ = rng.uniform01() < options_.trade_off;
  // JK = randperm(N) (Fisher-Yates).
  permutation_.resize(context.population_size());
  std::iota(permutation_.begin(), permutation_.end(), std::size_t{0});
  for (std::size_t m = permutation_.size(); m > 1; --m) {
    const auto swap_with = static_cast<std::size_t>(rng.uniform_index(m));
    std::swap(permutation_[m - 1], permutation_[swap_with]);
  }
}

void SswoStrategy::propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  if (hunting_) {
    hunt(context, i, rng, y);
  } else {
    mate(context, i, rng, y);
  }
}

void SswoStrategy::hunt(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  const double tau = context.tau();
  const double a = 2.0 - 2.0 * tau;
  const double a2 = -1.0 - tau;
  const double k = 1.0 - tau;
  const double r1 = rng.uniform01();
  const double r2 = rng.uniform01();
  const double r3 = rng.uniform01();
  const double p = rng.uniform01();
  const double c = a * (2.0 * r1 - 1.0);
  const double l = (a2 - 1.0) * rng.uniform01() + 1.0;
  const double levy = options_.levy_scale * levy_step(rng);
  const double rn1 = rng.normal();
  const auto x = context.position(i);
  const auto jk1 = context.position(permutation_[0]);
  const auto jk2 = context.position(permutation_[1]);
  const auto jk3 = context.position(permutation_[2]);
  const auto jki = context.position(permutation_[i]);
  const auto lower = context.lower();
  const auto upper = context.upper();
  const double n = static_cast<double>(context.population_size());
  const bool searching_or_following = static_cast<double>(i + 1) < k * n;  // SWO.m: i < k*N, 1-based i
  const std::size_t d = context.dimension();
  if (searching_or_following) {
    if (p < 1.0 - tau) {  // searching (exploration)
      if (r1 < r2) {
        const double m1 = std::fabs(rn1) * r1;
        for (std::size_t j = 0; j < d; ++j) y[j] = x[j] + m1 * (jk1[j] - jk2[j]);
      } else {
        const double b = 1.0 / (1.0 + std::exp(l));
        const double m2 = b * std::cos(2.0 * std::numbers::pi * l);
        for (std::size_t j = 0; j < d; ++j) y[j] = jki[j] + m2 * (lower[j] + rng.uniform01() * (upper[j] - lower[j]));
      }
    } else {  // following and escaping
      if (r1 < r2) {
        for (std::size_t j = 0; j < d; ++j) y[j] = x[j] + c * std::fabs(2.0 * rng.uniform01() * jk3[j] - x[j]);
      } else {
        for (std::size_t j = 0; j < d; ++j) y[j] = x[j] * rng.uniform(-k, k);  // vc ~ U(-k, k)^D
      }
    }
  } else {  // nesting
    if (r1 < r2) {
      const auto best = context.leader(i);
      const double turn = std::cos(2.0 * std::numbers::pi * l);
      for (std::size_t j = 0; j < d; ++j) y[j] = best[j] + turn * (best[j] - x[j]);
    } else {
      for (std::size_t j = 0; j < d; ++j) {
        const double coin = rng.uniform01() > rng.uniform01() ? 1.0 : 0.0;
        y[j] = jk1[j] + r3 * std::fabs(levy) * (jk1[j] - x[j]) + (1.0 - r3) * coin * (jk3[j] - jk2[j]);
      }
    }
  }
}

void SswoStrategy::mate(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const {
  const double tau = context.tau();
  const double a2 = -1.0 - tau;
  const double l = (a2 - 1.0) * rng.uniform01() + 1.0;
  const std::size_t j1 = permutation_[0];
  const std::size_t j2 = permutation_[1];
  const std::size_t j3 = permutation_[2];
  const auto x = context.position(i);
  const auto x1 = context.position(j1);
  const auto x2 = context.position(j2);
  const auto x3 = context.position(j3);
  const bool first_fitter = context.fitter(j1, i);
  const bool second_fitter = context.fitter(j2, j3);
  const double rn1 = std::fabs(rng.normal());
  const double rn2 = std::fabs(rng.normal());
  const double el = std::exp(l);
  for (std::size_t j = 0; j < context.dimension(); ++j) {
    const double v1 = first_fitter ? x1[j] - x[j] : x[j] - x1[j];
    const double v2 = second_fitter ? x2[j] - x3[j] : x3[j] - x2[j];
    const double male = x[j] + el * rn1 * v1 + (1.0 - el) * rn2 * v2;
    y[j] = rng.uniform01() < options_.crossover_rate ? male : x[j];  // uniform crossover with rate Cr
  }
}

}  // namespace auvplan::optimise
