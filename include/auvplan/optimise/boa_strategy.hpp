// Bobcat Optimization Algorithm (Benmamoun et al. 2024) in the interval framework: IMOBOA
// (docs/design/algorithms.md#sec-3-3). A reconstruction: the paper's text was not reachable (docs/design/algorithms.md#z30).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/strategy.hpp"

namespace auvplan::optimise {

enum class BoaPhase1Coefficient : std::uint8_t {
  one_minus_two_r = 0,  // Y = X + (1 - 2r) (SP - I X): the public implementation labelled with the paper's equations
  r = 1,                // Y = X + r (SP - I X): Dehghani's related algorithms
};

struct BoaOptions {
  BoaPhase1Coefficient phase1_coefficient = BoaPhase1Coefficient::one_minus_two_r;
  [[nodiscard]] Expected<void> validate() const;
};

class BoaStrategy final : public Strategy {
 public:
  explicit BoaStrategy(BoaOptions options = {});
  [[nodiscard]] std::string_view name() const noexcept override { return "boa"; }
  [[nodiscard]] std::string describe_options() const override;
  [[nodiscard]] Expected<void> validate() const override { return options_.validate(); }
  [[nodiscard]] std::size_t phases_per_iteration() const noexcept override { return 2; }
  void propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const override;

 private:
  BoaOptions options_;
};

}  // namespace auvplan::optimise
