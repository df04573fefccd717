// plan_routes(): the whole job of `auvplan plan` as a library call: scenario -> environment ->
// evaluator -> optimiser -> archive of routes with their proven intervals.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/optimiser.hpp"

namespace auvplan {

struct PlanRequest {
  // "sboa" (IMOSBOA, the default), "woa", "jaya", "boa", "sswo", or "mosboa" (SBOA on the scenario
  // with its uncertainty switched off, docs/design/algorithms.md#sec-3-5).
  std::string strategy = "sboa";
  optimise::OptimiserOptions optimiser{};
};

struct PlannedRoute {
  std::vector<double> decision;         // D-frame decision vector (+ departure offset, if chosen)
  double departure_s = 0.0;             // departure, seconds since 1970-01-01T00:00:00Z
  std::vector<Vec3> control_points;     // local frame (S, S, S, F1..Fn, E, E, E)
  std::vector<Vec3> samples;            // the sampled polyline, local frame
  EvaluationResult evaluation;          // re-evaluated with the full record of reasons
  bool chosen = false;
};

struct PlanResult {
  Scenario scenario;                               // as planned (MOSBOA: without uncertainty)
  std::shared_ptr<const Environment> environment;
  std::shared_ptr<const Evaluator> evaluator;
  optimise::OptimiserResult optimiser;
  std::vector<PlannedRoute> routes;                // archive order; one is chosen
  std::string strategy;
  double wall_time_s = 0.0;                        // timing: not part of the deterministic content
};

// Builds the environment of `scenario` (reading its data files) and plans. Errors name the input.
Expected<PlanResult> plan_routes(const Scenario& scenario, const PlanRequest& request,
                                 const optimise::ProgressCallback& progress = {});

// Plans on an environment that is already built (tests, sweeps).
Expected<PlanResult> plan_routes_in(const Scenario& scenario, std::shared_ptr<const Environment> environment,
                                    const PlanRequest& request, const optimise::ProgressCallback& progress = {});

}  // namespace auvplan
