// Spider Wasp Optimizer (Abdel-Basset et al. 2023) in the interval framework: IMOSSWO
// (docs/design/algorithms.md#sec-3-4). SWO's rules follow the authors' SWO.m; the spherical encoding of the
// seed's SSWO is our reconstruction (docs/design/algorithms.md#z30) and is supplied by the problem as a DecisionEncoding.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/strategy.hpp"

namespace auvplan::optimise {

struct SswoOptions {
  double trade_off = 0.3;        // TR: hunting/nesting if U < TR, else mating
  double crossover_rate = 0.2;   // Cr of the mating crossover
  double levy_scale = 0.05;      // L = 0.05 Levy(1) of the nesting move
  // Move in the problem's DecisionEncoding (the path layer's spherical leg encoding) when it has
  // one; generic problems have none, so SWO runs on their own (Cartesian) coordinates.
  bool use_problem_encoding = true;
  // SWO.m re-draws an out-of-bounds coordinate uniformly in [lb, ub] (default); clamping is the
  // option for problems whose optimum lies on the bounds (a re-draw throws such points far away).
  BoundRepair bound_repair = BoundRepair::redraw;
  [[nodiscard]] Expected<void> validate() const;
};

class SswoStrategy final : public Strategy {
 public:
  explicit SswoStrategy(SswoOptions options = {});
  [[nodiscard]] std::string_view name() const noexcept override { return "sswo"; }
  [[nodiscard]] std::string describe_options() const override;
  [[nodiscard]] Expected<void> validate() const override { return options_.validate(); }
  [[nodiscard]] std::size_t phases_per_iteration() const noexcept override { return 1; }
  [[nodiscard]] BoundRepair bound_repair(std::size_t phase) const noexcept override;
  [[nodiscard]] std::size_t minimum_population() const noexcept override { return 3; }
  [[nodiscard]] bool prefers_problem_encoding() const noexcept override { return options_.use_problem_encoding; }
  void start(const RunInfo& info) override;
  void begin_phase(const PhaseContext& context, RandomStream& rng) override;
  void propose(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const override;

 private:
  void hunt(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const;
  void mate(const PhaseContext& context, std::size_t i, RandomStream& rng, std::span<double> y) const;
  SswoOptions options_;
  bool hunting_ = true;                // this iteration: hunting and nesting, or mating
  std::vector<std::size_t> permutation_;  // JK of SWO.m, per iteration
};

}  // namespace auvplan::optimise
