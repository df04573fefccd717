// JAYA (Rao 2016) in the interval framework: IMOJAYA (docs/design/algorithms.md#sec-3-2).
#pragma once

#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/optimise/strategy.hpp"

namespace auvplan::optimise {

class JayaStrategy final : public Strategy {
 public:
  [[nodiscard]] std::string_view name() const noexcept override { return "jaya"; }
  [[nodiscard]] std::size_t phases_per_iteration() const noexcept override { return 1; }
  void begin_phase(const PhaseContext& context, RandomStream& rng) override;
  void propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const override;

 private:
  std::size_t worst_ = 0;  // "worst" of the phase: last front, smallest crowding
};

}  // namespace auvplan::optimise
