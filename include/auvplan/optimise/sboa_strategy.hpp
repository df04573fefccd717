// SBOA (Fu et al. 2024) in the interval framework: IMOSBOA (docs/design/algorithms.md#sec-1 and 2.11) and, with
// the problem's uncertainty switched off, MOSBOA (3.5).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/strategy.hpp"

namespace auvplan::optimise {

enum class SboaStageBoundaries : std::uint8_t {
  seed = 0,  // stage 1 if t <= T/3, stage 2 if T/3 < t <= 2T/3, else 3 (docs/design/algorithms.md#z7, the seed's 1-200/201-400/401-600)
  code = 1,  // the authors' code: stage 1 if t < T/3, stage 2 if T/3 < t < 2T/3, else 3
};
enum class SboaStage2Factor : std::uint8_t {
  exp_tau_pow4 = 0,  // exp((t/T)^4) as in the original code (docs/design/algorithms.md#z6)
  exp_4tau = 1,      // the other reading of the flattened "exp(t/T) 4": exp(4 t/T)
};
enum class SboaRandomArray : std::uint8_t {
  uniform = 0,  // U(0,1)^D as in the authors' code (docs/design/algorithms.md#z8)
  normal = 1,   // N(0,1)^D as the seed's text reads
};
enum class SboaEscapeDraw : std::uint8_t {
  per_iteration = 0,  // r and X_rand drawn once per iteration (authors' code, docs/design/algorithms.md#z8)
  per_bird = 1,       // drawn for every bird (one reading of the seed)
};

struct SboaOptions {
  SboaStageBoundaries stages = SboaStageBoundaries::seed;
  SboaStage2Factor stage2_factor = SboaStage2Factor::exp_tau_pow4;
  SboaRandomArray camouflage_array = SboaRandomArray::uniform;  // C1 "RB" of Eq. 17
  SboaRandomArray escape_array = SboaRandomArray::uniform;      // C2 "R2" of Eq. 17
  SboaEscapeDraw escape_draw = SboaEscapeDraw::per_iteration;
  double strategy_switch = 0.5;  // r < 0.5: camouflage (C1), else fly (C2)
  [[nodiscard]] Expected<void> validate() const;
};

class SboaStrategy final : public Strategy {
 public:
  // name: "sboa" (IMOSBOA) or "mosboa" (the same moves; the problem must be configured with zero
  // uncertainty: phi = theta = 0 and hazard radius 0, docs/design/algorithms.md#sec-3-5, docs/design/algorithms.md#z26).
  explicit SboaStrategy(SboaOptions options = {}, std::string_view name = "sboa");

  [[nodiscard]] std::string_view name() const noexcept override { return name_; }
  [[nodiscard]] std::string describe_options() const override;
  [[nodiscard]] Expected<void> validate() const override { return options_.validate(); }
  [[nodiscard]] bool uses_population_ranking() const noexcept override { return false; }
  [[nodiscard]] std::size_t phases_per_iteration() const noexcept override { return 2; }
  [[nodiscard]] const SboaOptions& options() const noexcept { return options_; }
  void begin_phase(const PhaseContext& context, RandomStream& rng) override;
  void propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const override;

 private:
  void explore(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const;
  void escape(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const;
  SboaOptions options_;
  std::string name_;
  double phase_r_ = 0.0;          // r of Eq. 17, per iteration
  std::size_t phase_random_ = 0;  // index of X_rand, per iteration
};

}  // namespace auvplan::optimise
