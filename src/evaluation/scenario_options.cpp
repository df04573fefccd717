#include "auvplan/evaluation/scenario_options.hpp"

namespace auvplan {

EvaluatorOptions evaluator_options_for(const Scenario& scenario) {
  EvaluatorOptions o;
  o.min_depth_m = scenario.depth_min_m;
  o.max_operating_depth_m = scenario.depth_max_m;
  o.clearance_margin_m = scenario.seabed_clearance_m;
  o.max_pitch_deg = scenario.vehicle.max_pitch_deg;
  o.min_turning_radius_m = scenario.vehicle.min_turning_radius_m;
  o.route.free_points = scenario.route.free_control_points;
  o.route.samples = scenario.route.samples;
  o.between_samples = scenario.route.check_curve_between_samples ? BetweenSamples::curve : BetweenSamples::sampled;
  o.departure_earliest_s = scenario.departure.earliest_s;
  o.departure_latest_s = scenario.departure.latest_s;
  return o;
}

}  // namespace auvplan
