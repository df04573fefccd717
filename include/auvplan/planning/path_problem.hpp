// PathProblem: the AUV route problem as the optimiser sees it (optimise::Problem): decision vector
// in the D-frame -> Evaluator -> two interval objectives (navigation time, danger), constraint
// violation and smoothness (docs/design/algorithms.md sections 2 and 4-7).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/optimise/problem.hpp"

namespace auvplan {

// Slots of IntervalFitness::report filled by PathProblem (carried into the archive).
enum class PathReport : std::size_t {
  length_lo_m = 0,
  length_hi_m = 1,
  p1_rad = 2,  // NaN: the search skips the smoothness (PathProblem::smoothness computes it on demand)
  p2_rad = 3,  // NaN, likewise
  clearance_lo_m = 4,  // the search's enclosure (EvaluationPurpose::search: proven, possibly wider)
  clearance_hi_m = 5,
  time_hi_is_infinite = 6,  // 1 when some realisation cannot pass (the objective is capped, see below)
};

// IMOSSWO's spherical leg encoding (docs/design/algorithms.md#sec-3-4, our reconstruction): one (rho, elevation,
// azimuth) triple per leg S -> F1 -> ... -> Fn, with rho in [0, |E - S|], elevation in
// [-el_max, el_max], azimuth within +-90 degrees of the azimuth of E - S. Decoded points are
// clamped to `clamp_box` (default: the region box; PathProblem passes the decision box, inside the
// region and depth limits). A departure offset (departure window > 0) is passed through unchanged
// as the last coordinate.
class SphericalLegEncoding final : public optimise::DecisionEncoding {
 public:
  SphericalLegEncoding(const Vec3& start, const Vec3& end, const RegionBox& region, std::size_t free_points,
                       double departure_window_s = 0.0, std::optional<RegionBox> clamp_box = std::nullopt);
  [[nodiscard]] std::size_t encoded_dimension() const noexcept override { return lower_.size(); }
  [[nodiscard]] std::span<const double> encoded_lower_bounds() const noexcept override { return lower_; }
  [[nodiscard]] std::span<const double> encoded_upper_bounds() const noexcept override { return upper_; }
  void decode(std::span<const double> encoded, std::span<double> decision) const noexcept override;
  void encode(std::span<const double> decision, std::span<double> encoded) const noexcept override;

 private:
  Vec3 start_;
  RegionBox region_;  // the D-frame's origin is its minimum corner
  RegionBox clamp_;
  std::size_t free_points_;
  bool departure_ = false;
  std::vector<double> lower_;
  std::vector<double> upper_;
};

class PathProblem final : public optimise::Problem {
 public:
  explicit PathProblem(std::shared_ptr<const Evaluator> evaluator);

  [[nodiscard]] std::size_t dimension() const noexcept override { return lower_.size(); }
  [[nodiscard]] std::size_t objective_count() const noexcept override { return 2; }
  [[nodiscard]] std::span<const double> lower_bounds() const noexcept override { return lower_; }
  [[nodiscard]] std::span<const double> upper_bounds() const noexcept override { return upper_; }
  [[nodiscard]] std::unique_ptr<optimise::EvaluationWorkspace> make_workspace() const override;
  // Objectives: [T-, T+] in seconds and [H-, H+]. An infinite T+ (a leg some realisation cannot
  // pass; the route is then infeasible) is capped at kTimeCap_s for ranking only, with the
  // report slot time_hi_is_infinite set; infeasible routes never enter a feasible archive.
  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> decision,
                                                             optimise::EvaluationWorkspace& workspace) const override;
  // S = w1 P1 + w2 P2 of the route, by a full evaluation: evaluate() skips it (fitness.smoothness
  // is NaN there) because only the final choice among the archive members needs it (2.10).
  [[nodiscard]] double smoothness(std::span<const double> decision, const optimise::IntervalFitness& fitness) const override;
  [[nodiscard]] const optimise::DecisionEncoding* encoding() const noexcept override { return &encoding_; }
  // Worst-case hypervolume reference: (3 x straight-line distance / V, danger 1).
  [[nodiscard]] std::vector<double> hypervolume_reference() const override;

  [[nodiscard]] const Evaluator& evaluator() const noexcept { return *evaluator_; }

  static constexpr double kTimeCap_s = 1e12;

 private:
  std::shared_ptr<const Evaluator> evaluator_;
  std::vector<double> lower_;
  std::vector<double> upper_;
  SphericalLegEncoding encoding_;
};

}  // namespace auvplan
