// EvaluatorOptions from a Scenario: the depth limits, seabed clearance, vehicle limits and route
// sampling a scenario file states (docs/scenarios.md), everything else at its default.
#pragma once

#include "auvplan/config.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"

namespace auvplan {

// min_depth_m = depth_min_m, max_operating_depth_m = depth_max_m, clearance_margin_m =
// seabed_clearance_m, max_pitch_deg / min_turning_radius_m from vehicle, route free points and
// samples from route.
EvaluatorOptions evaluator_options_for(const Scenario& scenario);

}  // namespace auvplan
