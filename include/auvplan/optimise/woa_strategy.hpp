// WOA (Mirjalili & Lewis 2016) in the interval framework: IMOWOA (docs/design/algorithms.md#sec-3-1).
#pragma once

#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/strategy.hpp"

namespace auvplan::optimise {

struct WoaOptions {
  double spiral_b = 1.0;                 // b of the logarithmic spiral
  bool random_whale_per_coordinate = true;  // the original code draws a new random whale for every j
  bool greedy_acceptance = false;        // WOA has none: unconditional replacement (default)
  [[nodiscard]] Expected<void> validate() const;
};

class WoaStrategy final : public Strategy {
 public:
  explicit WoaStrategy(WoaOptions options = {});
  [[nodiscard]] std::string_view name() const noexcept override { return "woa"; }
  [[nodiscard]] std::string describe_options() const override;
  [[nodiscard]] Expected<void> validate() const override { return options_.validate(); }
  [[nodiscard]] bool uses_population_ranking() const noexcept override { return false; }
  [[nodiscard]] std::size_t phases_per_iteration() const noexcept override { return 1; }
  [[nodiscard]] Acceptance acceptance(std::size_t phase) const noexcept override;
  void propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const override;

 private:
  WoaOptions options_;
};

}  // namespace auvplan::optimise
