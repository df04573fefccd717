#include "auvplan/planning/path_problem.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {

struct PathWorkspace final : optimise::EvaluationWorkspace {
  explicit PathWorkspace(EvaluatorWorkspace ws) : evaluator(std::move(ws)) {}
  EvaluatorWorkspace evaluator;
};

double clamp_to(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

// The local box the decision bounds allow a free point in (the region inset by
// Evaluator::kDecisionInsetM and narrowed to the depth limits): the spherical encoding clamps its
// points into it, as the other strategies are clamped to the bounds.
RegionBox decision_box(const Evaluator& evaluator) {
  const RegionBox& r = evaluator.environment().region;
  const std::vector<double> lb = evaluator.decision_lower_bounds();
  const std::vector<double> ub = evaluator.decision_upper_bounds();
  RegionBox box = r;
  if (lb.size() >= 3 && ub.size() >= 3) {
    box.min_x_m = r.min_x_m + lb[0];
    box.max_x_m = r.min_x_m + ub[0];
    box.min_y_m = r.min_y_m + lb[1];
    box.max_y_m = r.min_y_m + ub[1];
    box.min_z_m = r.min_z_m + lb[2];
    box.max_z_m = r.min_z_m + ub[2];
  }
  return box;
}

}  // namespace

SphericalLegEncoding::SphericalLegEncoding(const Vec3& start, const Vec3& end, const RegionBox& region,
                                           std::size_t free_points, double departure_window_s,
                                           std::optional<RegionBox> clamp_box)
    : start_(start),
      region_(region),
      clamp_(clamp_box.value_or(region)),
      free_points_(free_points),
      departure_(departure_window_s > 0.0) {
  const FpEnvironmentGuard guard;
  const Vec3 chord = end - start;
  const double distance = std::max(norm(chord), 1.0);
  const double depth_range = std::max(region.max_z_m - region.min_z_m, 1.0);
  // docs/design/algorithms.md#sec-3-4: el_max = atan(depth range / (|E - S| / 5)).
  const double el_max = std::atan(depth_range / (distance / 5.0));
  const double az0 = std::atan2(chord.y, chord.x);
  for (std::size_t k = 0; k < free_points; ++k) {
    lower_.insert(lower_.end(), {0.0, -el_max, az0 - std::numbers::pi / 2});
    upper_.insert(upper_.end(), {distance, el_max, az0 + std::numbers::pi / 2});
  }
  if (departure_) {
    lower_.push_back(0.0);
    upper_.push_back(departure_window_s);
  }
}

void SphericalLegEncoding::decode(std::span<const double> encoded, std::span<double> decision) const noexcept {
  const FpEnvironmentGuard guard;
  Vec3 point = start_;
  for (std::size_t k = 0; k < free_points_; ++k) {
    const double rho = encoded[3 * k];
    const double el = encoded[3 * k + 1];
    const double az = encoded[3 * k + 2];
    point = point + rho * Vec3{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    point = {clamp_to(point.x, clamp_.min_x_m, clamp_.max_x_m), clamp_to(point.y, clamp_.min_y_m, clamp_.max_y_m),
             clamp_to(point.z, clamp_.min_z_m, clamp_.max_z_m)};
    // Decision frame: coordinate = local - region minimum (route/bspline_route.hpp DecisionFrame).
    decision[3 * k] = point.x - region_.min_x_m;
    decision[3 * k + 1] = point.y - region_.min_y_m;
    decision[3 * k + 2] = point.z - region_.min_z_m;
  }
  if (departure_) decision[3 * free_points_] = encoded[3 * free_points_];
}

void SphericalLegEncoding::encode(std::span<const double> decision, std::span<double> encoded) const noexcept {
  const FpEnvironmentGuard guard;
  Vec3 previous = start_;
  for (std::size_t k = 0; k < free_points_; ++k) {
    const Vec3 point{decision[3 * k] + region_.min_x_m, decision[3 * k + 1] + region_.min_y_m,
                     decision[3 * k + 2] + region_.min_z_m};
    const Vec3 leg = point - previous;
    const double rho = norm(leg);
    const double horizontal = std::hypot(leg.x, leg.y);
    encoded[3 * k] = clamp_to(rho, lower_[3 * k], upper_[3 * k]);
    encoded[3 * k + 1] = clamp_to(std::atan2(leg.z, horizontal), lower_[3 * k + 1], upper_[3 * k + 1]);
    double az = std::atan2(leg.y, leg.x);
    const double mid = 0.5 * (lower_[3 * k + 2] + upper_[3 * k + 2]);
    while (az < mid - std::numbers::pi) az += 2 * std::numbers::pi;
    while (az > mid + std::numbers::pi) az -= 2 * std::numbers::pi;
    encoded[3 * k + 2] = clamp_to(az, lower_[3 * k + 2], upper_[3 * k + 2]);
    previous = point;
  }
  if (departure_) {
    const std::size_t d = 3 * free_points_;
    encoded[d] = clamp_to(decision[d], lower_[d], upper_[d]);
  }
}

PathProblem::PathProblem(std::shared_ptr<const Evaluator> evaluator)
    : evaluator_(std::move(evaluator)),
      lower_(evaluator_->decision_lower_bounds()),
      upper_(evaluator_->decision_upper_bounds()),
      encoding_(evaluator_->environment().start, evaluator_->environment().end, evaluator_->environment().region,
                evaluator_->route().free_point_count(),
                evaluator_->departure_latest_s() - evaluator_->departure_earliest_s(), decision_box(*evaluator_)) {}

std::unique_ptr<optimise::EvaluationWorkspace> PathProblem::make_workspace() const {
  return std::make_unique<PathWorkspace>(evaluator_->make_workspace());
}

Expected<optimise::IntervalFitness> PathProblem::evaluate(std::span<const double> decision,
                                                          optimise::EvaluationWorkspace& workspace) const {
  auto& ws = static_cast<PathWorkspace&>(workspace);
  // The search needs no smoothness (docs/design/algorithms.md#sec-2-10: it only picks among the final archive), so
  // it is skipped here and computed by smoothness() for the archive members; the rest of the
  // result is bit-identical to a full evaluation (docs/evaluator.md, "Smoothness").
  const EvaluationResult& r = evaluator_->evaluate(decision, ws.evaluator, EvaluationPurpose::search);
  optimise::IntervalFitness fitness;
  const bool infinite_time = !(r.time_s.hi() <= kTimeCap_s);
  const double time_lo = std::min(r.time_s.lo(), kTimeCap_s);
  const Interval time = infinite_time ? Interval(time_lo, kTimeCap_s) : r.time_s;
  fitness.set_objectives({time, r.danger});
  fitness.constraint_violation = r.constraint_violation;
  fitness.feasible = r.feasible();
  fitness.smoothness = r.smoothness;
  fitness.report[static_cast<std::size_t>(PathReport::length_lo_m)] = r.length_m.lo();
  fitness.report[static_cast<std::size_t>(PathReport::length_hi_m)] = r.length_m.hi();
  fitness.report[static_cast<std::size_t>(PathReport::p1_rad)] = r.p1_rad;
  fitness.report[static_cast<std::size_t>(PathReport::p2_rad)] = r.p2_rad;
  fitness.report[static_cast<std::size_t>(PathReport::clearance_lo_m)] = r.min_clearance_m.lo();
  fitness.report[static_cast<std::size_t>(PathReport::clearance_hi_m)] = r.min_clearance_m.hi();
  fitness.report[static_cast<std::size_t>(PathReport::time_hi_is_infinite)] = infinite_time ? 1.0 : 0.0;
  std::uint32_t reasons = 0;
  const std::size_t recorded = std::min(r.violations.size(), r.violation_count);
  for (std::size_t v = 0; v < recorded; ++v) reasons |= 1u << static_cast<unsigned>(r.violations[v].kind);
  fitness.reason_flags = reasons;
  return fitness;
}

double PathProblem::smoothness(std::span<const double> decision, const optimise::IntervalFitness& fitness) const {
  static_cast<void>(fitness);
  // Called for the few archive members at the end of a run: a fresh workspace keeps this const
  // and thread-safe; the value is the one a full evaluate() reports.
  EvaluatorWorkspace ws = evaluator_->make_workspace();
  return evaluator_->evaluate(decision, ws).smoothness;
}

std::vector<double> PathProblem::hypervolume_reference() const {
  const FpEnvironmentGuard guard;
  const Environment& env = evaluator_->environment();
  const double straight_m = norm(env.end - env.start);
  return {3.0 * straight_m / env.auv_speed_mps, 1.0};
}

}  // namespace auvplan
