// One sweep job: plan, then Monte Carlo of the chosen route at every test level.
#include "auvplan/sweep/sweep_job_runner.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::sweep {

namespace {

using Json = nlohmann::json;

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }
Json interval_json(const Interval& x) { return Json::array({number_or_null(x.lo()), number_or_null(x.hi())}); }

Error in_job(Error error, const SweepSpec& spec, const SweepJob& job) {
  // Keep the original source and field; say which job met it.
  std::string prefix = "job ";
  prefix.append(std::to_string(job.index)).append(" (").append(spec.scenarios[job.scenario].reference).append(", ");
  prefix.append(spec.strategies[job.strategy]).append(", seed ").append(std::to_string(spec.seeds[job.seed])).append("): ");
  error.message = prefix + error.message;
  return error;
}

}  // namespace

Expected<const SweepJobRunner::Built*> SweepJobRunner::built_for(const SweepJob& job, bool uncertainty_off) {
  const Key key{job.scenario, job.planning ? *job.planning + 1 : 0, uncertainty_off};
  if (auto found = cache_.find(key); found != cache_.end()) return &found->second;
  Scenario scenario = planned_scenario(*spec_, job);
  if (uncertainty_off) scenario = without_uncertainty(std::move(scenario));
  auto environment = build_environment(scenario);
  if (!environment) return Unexpected(environment.error());
  Built built;
  built.environment = std::make_shared<const Environment>(std::move(*environment));
  auto evaluator = Evaluator::create(built.environment, evaluator_options_for(scenario));
  if (!evaluator) return Unexpected(evaluator.error());
  built.evaluator = std::make_shared<const Evaluator>(std::move(*evaluator));
  return &cache_.emplace(key, std::move(built)).first->second;
}

Expected<std::string> SweepJobRunner::run(std::size_t job_index) {
  const FpEnvironmentGuard guard;
  const SweepSpec& spec = *spec_;
  if (job_index >= spec.job_count()) {
    return Unexpected(make_error(ErrorCode::invalid_argument,
                                 "job index " + std::to_string(job_index) + " is outside the sweep's " +
                                     std::to_string(spec.job_count()) + " jobs",
                                 "SweepJobRunner::run", "job_index"));
  }
  const SweepJob job = job_at(spec, job_index);
  const std::string& strategy = spec.strategies[job.strategy];
  const bool deterministic_baseline = strategy == "mosboa";
  const Scenario scenario = planned_scenario(spec, job);

  // The plan: MOSBOA plans on the scenario without uncertainty (docs/design/algorithms.md#sec-3-5), every other
  // strategy on the interval scenario.
  auto planning_env = built_for(job, deterministic_baseline);
  if (!planning_env) return Unexpected(in_job(planning_env.error(), spec, job));
  PlanRequest request;
  request.strategy = strategy;
  request.optimiser.seed = spec.seeds[job.seed];
  request.optimiser.population_size = spec.population;
  request.optimiser.budget.max_iterations = spec.iterations;
  request.optimiser.threads = threads_;
  request.optimiser.record_history = false;
  auto plan = plan_routes_in(deterministic_baseline ? without_uncertainty(scenario) : scenario,
                             (*planning_env)->environment, request);
  if (!plan) return Unexpected(in_job(plan.error(), spec, job));

  std::size_t chosen = 0;
  std::size_t feasible_routes = 0;
  for (std::size_t k = 0; k < plan->routes.size(); ++k) {
    if (plan->routes[k].chosen) chosen = k;
    if (plan->routes[k].evaluation.feasible()) ++feasible_routes;
  }
  Json doc;
  doc["job"] = Json::parse(job_description_json(spec, job));
  doc["key"] = job_key(spec, job);
  Json plan_json;
  plan_json["iterations"] = plan->optimiser.iterations;
  plan_json["evaluations"] = plan->optimiser.evaluations;
  plan_json["archive_size"] = plan->routes.size();
  plan_json["feasible_routes"] = feasible_routes;
  Json front = Json::array();
  for (const PlannedRoute& r : plan->routes) {
    front.push_back({number_or_null(r.evaluation.time_s.hi()), number_or_null(r.evaluation.danger.hi())});
  }
  plan_json["worst_case_front"] = front;
  if (plan->routes.empty()) {
    plan_json["chosen"] = nullptr;
  } else {
    const PlannedRoute& r = plan->routes[chosen];
    plan_json["chosen"] = {{"archive_index", chosen},
                           {"feasible", r.evaluation.feasible()},
                           {"time_s", interval_json(r.evaluation.time_s)},
                           {"danger", interval_json(r.evaluation.danger)},
                           {"length_m", number_or_null(r.evaluation.length_m.lo())},
                           {"smoothness", number_or_null(r.evaluation.smoothness)},
                           {"decision", r.decision}};
  }
  doc["plan"] = plan_json;

  // Robustness: every strategy's route is flown through the same realisations (common random
  // numbers: seed = the job's seed, stream = the level's index) of the interval scenario's field,
  // so MOSBOA's route is tested against the uncertainty it ignored, as in the paper's Table 7.
  Json robustness = Json::array();
  if (spec.samples > 0 && !plan->routes.empty()) {
    auto testing_env = built_for(job, false);
    if (!testing_env) return Unexpected(in_job(testing_env.error(), spec, job));
    const PlannedRoute& r = plan->routes[chosen];
    const std::vector<Vec3> free_points(r.control_points.begin() + 3, r.control_points.end() - 3);
    const std::vector<TestLevel> levels = test_levels(spec, job);
    for (std::size_t level = 0; level < levels.size(); ++level) {
      robustness::MonteCarloOptions mc;
      mc.samples = spec.samples;
      mc.seed = spec.seeds[job.seed];
      mc.theta_deg = levels[level].theta_deg;
      mc.phi_mps = levels[level].phi_mps;
      mc.hazard_radius_m = levels[level].hazard_radius_m;
      mc.truncate = spec.truncate;
      mc.field = spec.global_field ? robustness::FieldDraw::global : robustness::FieldDraw::per_cell;
      mc.threads = threads_;
      mc.keep_samples = false;
      auto a = robustness::assess_route(*(*testing_env)->evaluator, free_points, r.evaluation.time_s,
                                        r.evaluation.danger, mc, level);
      if (!a) return Unexpected(in_job(a.error(), spec, job));
      robustness.push_back({{"theta_deg", levels[level].theta_deg},
                            {"phi_mps", levels[level].phi_mps},
                            {"hazard_radius_m", levels[level].hazard_radius_m ? Json(*levels[level].hazard_radius_m)
                                                                             : Json(nullptr)},
                            {"samples", a->samples},
                            {"infeasible", a->infeasible},
                            {"infeasible_frequency", a->infeasible_frequency()},
                            {"impassable", a->impassable},
                            {"danger_one", a->danger_one},
                            {"time_mean_s", number_or_null(a->time_mean_s)},
                            {"time_variance_s2", number_or_null(a->time_variance_s2)},
                            {"time_max_s", number_or_null(a->time_max_s)},
                            {"danger_mean", number_or_null(a->danger_mean)},
                            {"danger_variance", number_or_null(a->danger_variance)},
                            {"inside_planned_share", a->inside_share()}});
    }
  }
  doc["robustness"] = robustness;
  return doc.dump();
}

}  // namespace auvplan::sweep
