#include "auvplan/planning/planner.hpp"

#include <chrono>
#include <cmath>

#include "auvplan/certification/certificate_findings.hpp"
#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/utc_time.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "auvplan/planning/path_problem.hpp"
#include "optimise/thread_pool.hpp"

namespace auvplan {

namespace {

std::string data_span_text(const DataTimeSpan& span) {
  return format_utc_time(span.first_s) + " to " + format_utc_time(span.last_s);
}

// The current modes whose model follows the clock: an arrival after the last snapshot would be
// judged on currents the data do not give. The index mode takes one snapshot as steady by the
// scenario's own statement, so only its departure is checked.
bool time_resolved(const Scenario& scenario) noexcept {
  return scenario.currents.kind == CurrentSourceKind::files && scenario.currents.time_mode != CurrentTimeMode::index;
}

// Certifies every archived route on `threads` threads; each task writes only its own slot, so the
// certificates do not depend on the schedule.
Expected<void> certify_archive(const std::shared_ptr<const Environment>& environment, const CertifyOptions& options,
                               const std::vector<std::vector<Vec3>>& free_points, std::size_t threads,
                               std::vector<PlannedRoute>& routes) {
  auto certifier = Certifier::create(environment, options);
  if (!certifier) return Unexpected(certifier.error());
  std::vector<std::optional<Error>> errors(routes.size());
  optimise::detail::ThreadPool pool(std::max<std::size_t>(1, std::min(threads, routes.size())));
  pool.run(routes.size(), [&](std::size_t k, std::size_t) {
    auto certificate = certifier->certify_free_points(free_points[k]);
    if (certificate) {
      routes[k].certificate = std::move(*certificate);
    } else {
      errors[k] = certificate.error();
    }
  });
  for (const std::optional<Error>& e : errors) {
    if (e) return Unexpected(*e);
  }
  return {};
}

// The latest arrival of a route: departure + T+ of its curve (certified) or of its samples.
double latest_arrival_s(const PlannedRoute& route) {
  const double t_hi = route.certificate ? route.certificate->time_s.hi() : route.evaluation.time_s.hi();
  return route.departure_s + t_hi;
}

// Picks the route handed out: the rule among the proven routes; when there is none, the rule among
// the feasible routes (or the optimiser's least-violating route) as a candidate marked uncertified.
void choose(const PlanRequest& request, const optimise::OptimiserResult& run, PlanResult& result) {
  std::vector<RouteChoiceCandidate> candidates(result.routes.size());
  const auto fill = [&](auto&& eligible) {
    for (std::size_t k = 0; k < result.routes.size(); ++k) {
      const PlannedRoute& r = result.routes[k];
      RouteChoiceCandidate& c = candidates[k];
      c.smoothness = r.evaluation.smoothness;
      c.time_s = r.certificate ? r.certificate->time_s : r.evaluation.time_s;
      c.danger = r.certificate ? r.certificate->danger : r.evaluation.danger;
      c.eligible = eligible(r);
    }
  };
  const bool honour_time = !request.allow_time_extrapolation;
  fill([&](const PlannedRoute& r) {
    return r.evaluation.feasible() && r.certificate && r.certificate->overall == Verdict::Proven &&
           !(honour_time && r.arrival_after_data);
  });
  std::optional<std::size_t> pick = choose_route(request.choice, candidates);
  result.choice.rule = request.choice;
  result.choice.certified = pick.has_value();
  if (!pick) {
    fill([&](const PlannedRoute& r) { return r.evaluation.feasible() && !(honour_time && r.arrival_after_data); });
    pick = choose_route(request.choice, candidates);
    if (!pick) {
      fill([](const PlannedRoute& r) { return r.evaluation.feasible(); });
      pick = choose_route(request.choice, candidates);
    }
    if (!pick) pick = run.chosen < result.routes.size() ? run.chosen : 0;  // none feasible: least violation
    const PlannedRoute& r = result.routes[*pick];
    std::string why;
    if (!r.evaluation.feasible()) {
      why = "  the route is infeasible on the planner's model (" + std::to_string(r.evaluation.violation_count) +
            " violations)\n";
    }
    if (!r.certificate) {
      why += "  the route was not certified (certification switched off)\n";
    } else {
      why += certificate_findings(*r.certificate);
    }
    if (r.arrival_after_data && honour_time) {
      why += "  its latest arrival " + format_utc_time(latest_arrival_s(r)) +
             " is after the last time of the current data (currents.time)\n";
    }
    result.choice.reason = why;
  }
  result.chosen_index = *pick;
  for (std::size_t k = 0; k < result.routes.size(); ++k) result.routes[k].chosen = k == *pick;
}

}  // namespace

Expected<void> check_departure_coverage(const Scenario& scenario, const Environment& environment) {
  if (!environment.current_data_times) return {};
  const DataTimeSpan& span = *environment.current_data_times;
  const double earliest = scenario.departure.earliest_s.value_or(environment.currents.times_s.front());
  const double latest = scenario.departure.latest_s.value_or(earliest);
  const auto outside = [&](double t) { return !(t >= span.first_s && t <= span.last_s); };
  if (outside(earliest) || outside(latest)) {
    const std::string what = scenario.departure.latest_s
                                 ? "the departure window " + format_utc_time(earliest) + " to " + format_utc_time(latest)
                                 : "the departure " + format_utc_time(earliest);
    return fail(ErrorCode::time_outside_data,
                what + " is outside the times of the current data (" + data_span_text(span) +
                    ", currents.time): the currents there would be extrapolated; depart within the data, use data "
                    "covering the departure, or plan with --allow-time-extrapolation",
                scenario.source, "departure");
  }
  return {};
}

Expected<PlanResult> plan_routes_in(const Scenario& scenario, std::shared_ptr<const Environment> environment,
                                    const PlanRequest& request, const optimise::ProgressCallback& progress) {
  const FpEnvironmentGuard guard;
  const auto started = std::chrono::steady_clock::now();
  if (!environment) return fail(ErrorCode::invalid_argument, "an environment is required", "plan_routes_in", "environment");
  TimeExtrapolation extrapolation;
  if (auto covered = check_departure_coverage(scenario, *environment); !covered) {
    if (!request.allow_time_extrapolation) return Unexpected(covered.error());
    extrapolation.warnings.push_back(covered.error().message);
  }
  auto strategy = optimise::make_strategy(request.strategy);
  if (!strategy) return Unexpected(strategy.error());
  const EvaluatorOptions evaluator_options = evaluator_options_for(scenario);
  auto evaluator = Evaluator::create(environment, evaluator_options);
  if (!evaluator) return Unexpected(evaluator.error());
  auto shared_evaluator = std::make_shared<const Evaluator>(std::move(*evaluator));
  PathProblem problem(shared_evaluator);
  optimise::OptimiserOptions options = request.optimiser;
  // A route's free points move together under the mutation of seed Eq. 18 (docs/design/algorithms.md#sec-2-9).
  options.mutation.block_size = 3;
  auto run = optimise::optimise(problem, **strategy, options, progress);
  if (!run) return Unexpected(run.error());

  PlanResult result;
  result.scenario = scenario;
  result.environment = environment;
  result.evaluator = shared_evaluator;
  result.strategy = request.strategy;
  result.optimiser = std::move(*run);
  EvaluatorWorkspace workspace = shared_evaluator->make_workspace();
  const BSplineRoute& route = shared_evaluator->route();
  std::vector<std::vector<Vec3>> archive_free_points;
  for (std::size_t k = 0; k < result.optimiser.archive.size(); ++k) {
    const optimise::ArchiveEntry& entry = result.optimiser.archive[k];
    PlannedRoute planned;
    planned.decision = entry.decision;
    planned.departure_s = shared_evaluator->departure_s(entry.decision);
    planned.evaluation = shared_evaluator->evaluate(entry.decision, workspace);
    planned.samples.assign(workspace.points().begin(), workspace.points().end());
    std::vector<Vec3> free_points(route.free_point_count());
    shared_evaluator->frame().to_local(entry.decision, free_points);
    planned.control_points.resize(route.control_point_count());
    route.assemble_control_points(environment->start, environment->end, free_points, planned.control_points);
    planned.knots = route.knots();
    archive_free_points.push_back(std::move(free_points));
    result.routes.push_back(std::move(planned));
  }
  if (request.certify && !result.routes.empty()) {
    CertifyOptions certify_options = certify_options_for(evaluator_options, request.hull_radius_m);
    if (auto certified = certify_archive(environment, certify_options, archive_free_points, options.threads,
                                         result.routes);
        !certified) {
      return Unexpected(certified.error());
    }
  }
  // Arrivals after the data (time-resolved current modes only).
  if (environment->current_data_times && time_resolved(scenario)) {
    const DataTimeSpan& span = *environment->current_data_times;
    std::size_t late = 0;
    for (PlannedRoute& r : result.routes) {
      r.arrival_after_data = !(latest_arrival_s(r) <= span.last_s);
      late += r.arrival_after_data ? 1 : 0;
    }
    if (late > 0 && request.allow_time_extrapolation) {
      extrapolation.warnings.push_back(std::to_string(late) + " of " + std::to_string(result.routes.size()) +
                                       " archived routes arrive after the last time of the current data (" +
                                       data_span_text(span) + "): their numbers rest on the last snapshot held");
    }
    if (late == result.routes.size() && !request.allow_time_extrapolation) {
      double earliest_late = HUGE_VAL;
      for (const PlannedRoute& r : result.routes) earliest_late = std::fmin(earliest_late, latest_arrival_s(r));
      return fail(ErrorCode::time_outside_data,
                  "every archived route arrives after the last time of the current data (" + data_span_text(span) +
                      "; the earliest latest arrival is " + format_utc_time(earliest_late) +
                      "): depart earlier, use data covering the arrival, or plan with --allow-time-extrapolation",
                  scenario.source, "currents.time");
    }
  }
  result.time_extrapolation = std::move(extrapolation);
  if (!result.routes.empty()) choose(request, result.optimiser, result);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

Expected<PlanResult> plan_routes(const Scenario& scenario_in, const PlanRequest& request,
                                 const optimise::ProgressCallback& progress) {
  const Scenario scenario = request.strategy == "mosboa" ? without_uncertainty(scenario_in) : scenario_in;
  auto environment = build_environment(scenario);
  if (!environment) return Unexpected(environment.error());
  return plan_routes_in(scenario, std::make_shared<const Environment>(std::move(*environment)), request, progress);
}

}  // namespace auvplan
