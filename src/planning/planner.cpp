#include "auvplan/planning/planner.hpp"

#include <chrono>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "auvplan/planning/path_problem.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

Expected<PlanResult> plan_routes_in(const Scenario& scenario, std::shared_ptr<const Environment> environment,
                                    const PlanRequest& request, const optimise::ProgressCallback& progress) {
  const FpEnvironmentGuard guard;
  const auto started = std::chrono::steady_clock::now();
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
    planned.chosen = k == result.optimiser.chosen;
    result.routes.push_back(std::move(planned));
  }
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
