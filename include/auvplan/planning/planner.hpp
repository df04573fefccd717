// plan_routes(): the whole job of `auvplan plan` as a library call: scenario -> environment ->
// evaluator -> optimiser -> archive of routes with their proven intervals -> every archived route
// certified over its continuous curve -> the route handed out (docs/cli.md, "Choosing the route").
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/config.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/planning/route_choice.hpp"

namespace auvplan {

struct PlanRequest {
  // "sboa" (IMOSBOA, the default), "woa", "jaya", "boa", "sswo", or "mosboa" (SBOA on the scenario
  // with its uncertainty switched off, docs/design/algorithms.md#sec-3-5).
  std::string strategy = "sboa";
  optimise::OptimiserOptions optimiser{};
  // Every archived route is certified over its continuous B-spline (on optimiser.threads threads;
  // the certificates do not depend on the thread count). false: no certificate is made, so no route
  // counts as proven and the choice is the rule's among the feasible routes, marked uncertified.
  bool certify = true;
  double hull_radius_m = 0.0;  // CertifyOptions::hull_radius_m of the certificates
  // The rule that picks the route handed out among the proven routes. When none is proven, the
  // rule's choice among the feasible routes is marked as a candidate (RouteChoiceOutcome).
  RouteChoice choice = RouteChoice::smoothest;
  // A departure, departure window or arrival outside the times of the current data is an error
  // (ErrorCode::time_outside_data) unless this is set; then it is recorded in PlanResult.
  bool allow_time_extrapolation = false;
};

struct PlannedRoute {
  std::vector<double> decision;         // D-frame decision vector (+ departure offset, if chosen)
  double departure_s = 0.0;             // departure, seconds since 1970-01-01T00:00:00Z
  std::vector<Vec3> control_points;     // local frame (S, S, S, F1..Fn, E, E, E)
  std::vector<Vec3> samples;            // the sampled polyline, local frame
  std::vector<double> knots;            // the clamped knot vector of the curve (BSplineRoute::knots)
  EvaluationResult evaluation;          // re-evaluated with the full record of reasons
  // Over the continuous curve (PlanRequest::certify); its time_s and danger are the enclosures of
  // the curve, next to the sampled model's in `evaluation`.
  std::optional<RouteCertificate> certificate;
  // The latest arrival (departure + the curve's T+, else the sampled T+) is after the last time of
  // the current data (time-resolved current modes only): its numbers rest on extrapolated currents.
  bool arrival_after_data = false;
  bool chosen = false;                  // the route handed out (see PlanResult::choice)
};

// How the route handed out was chosen.
struct RouteChoiceOutcome {
  RouteChoice rule = RouteChoice::smoothest;
  // true: the chosen route's certificate is Proven (and its times within the data); it is flyable.
  // false: no archived route is; `chosen` marks the best candidate, which must not be flown
  // as it is, and `reason` says why (one line per property that is not proven).
  bool certified = false;
  std::string reason;
};

// A departure or arrival outside the times of the current data, planned anyway
// (PlanRequest::allow_time_extrapolation): what was outside, in words.
struct TimeExtrapolation {
  std::vector<std::string> warnings;
  [[nodiscard]] bool any() const noexcept { return !warnings.empty(); }
};

struct PlanResult {
  Scenario scenario;                               // as planned (MOSBOA: without uncertainty)
  std::shared_ptr<const Environment> environment;
  std::shared_ptr<const Evaluator> evaluator;
  optimise::OptimiserResult optimiser;
  std::vector<PlannedRoute> routes;                // archive order; one is chosen
  std::size_t chosen_index = 0;                    // routes[chosen_index].chosen (routes not empty)
  RouteChoiceOutcome choice;
  TimeExtrapolation time_extrapolation;
  std::string strategy;
  double wall_time_s = 0.0;                        // timing: not part of the deterministic content
};

// The departure (or window) of `scenario` against the times of the environment's current data:
// time_outside_data naming `--depart` / `departure` / `currents.time` and the data's span, or
// nothing. Without a time span (built-in or steady currents) every departure is accepted.
Expected<void> check_departure_coverage(const Scenario& scenario, const Environment& environment);

// Builds the environment of `scenario` (reading its data files) and plans. Errors name the input.
Expected<PlanResult> plan_routes(const Scenario& scenario, const PlanRequest& request,
                                 const optimise::ProgressCallback& progress = {});

// Plans on an environment that is already built (tests, sweeps).
Expected<PlanResult> plan_routes_in(const Scenario& scenario, std::shared_ptr<const Environment> environment,
                                    const PlanRequest& request, const optimise::ProgressCallback& progress = {});

}  // namespace auvplan
