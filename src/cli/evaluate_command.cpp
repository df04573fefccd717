// `auvplan evaluate ROUTE.json [SCENARIO]`: the proven intervals and constraints of a given route.
// ROUTE.json is either a result.json of `auvplan plan` (its chosen route, or --route ID) or a route
// file {"control_points": [{"lon_deg", "lat_deg", "depth_m"}, ...]} with the full control polygon
// (S, S, S, F1..Fn, E, E, E) or {"free_points": [...]} with F1..Fn only (docs/cli.md).
#include "cli/evaluate_command.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/environment/utc_time.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/io/text_file.hpp"
#include "auvplan/planning/planner.hpp"
#include "cli/commands.hpp"
#include "cli/json_fields.hpp"
#include "cli/output_directory.hpp"
#include "cli/route_file.hpp"
#include "cli/scenario_inputs.hpp"

namespace auvplan::cli {

void add_evaluate_options(CLI::App& command, EvaluateArguments& args) {
  command.add_option("route", args.route, "Route JSON, or a result.json written by auvplan plan")
      ->required()
      ->check(reject_empty_input);
  command.add_option("scenario", args.scenario,
                     "Scenario file or built-in name (default: a result.json's own scenario, else paper-map1)")
      ->check(reject_empty_input);
  command.add_option("--route", args.route_id, "With a result.json: the route id (default: the chosen one)");
  command.add_option("--between-samples", args.between_samples,
                     "sampled | curve: what the limits and the seabed margin are checked on (default: as a result.json "
                     "was planned, else the scenario's)")
      ->check(CLI::IsMember({"sampled", "curve"}));
  add_time_options(command, args.time, false);
}

namespace {

std::string interval_text(const Interval& x, double scale) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "[%.6f, %s]", x.lo() / scale,
                std::isinf(x.hi()) ? "+inf" : std::to_string(x.hi() / scale).c_str());
  return buffer;
}

}  // namespace

int run_evaluate(const EvaluateArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  auto free_geo = read_route_free_points(args.route, args.route_id);
  if (!free_geo) return report(free_geo.error());
  const nlohmann::json result = result_document(args.route);
  const auto planned_on = planned_scenario_of(result, args.route);
  if (!planned_on) return report(planned_on.error());
  const std::string& planned_scenario = *planned_on;
  std::string scenario_name = args.scenario;
  if (scenario_name.empty()) scenario_name = planned_scenario.empty() ? std::string(kDefaultScenarioName) : planned_scenario;
  // The result's own scenario is found again and must be the one it was planned with.
  auto scenario = load_route_scenario(scenario_name, args.scenario.empty() && !planned_scenario.empty(), args.route);
  if (!scenario) return report(scenario.error());
  scenario->route.free_control_points = free_geo->size();
  // A result's route is checked as it was planned (options.evaluator.between_samples) unless told.
  std::string between = args.between_samples;
  if (between.empty()) {
    auto planned_between = planned_between_samples_of(result, args.route);
    if (!planned_between) return report(planned_between.error());
    between = *planned_between;
  }
  if (!between.empty()) scenario->route.check_curve_between_samples = between == "curve";
  // A result.json is evaluated on the current model it was planned with, unless the flag says.
  TimeArguments time = args.time;
  if (time.current_time_mode.empty() && scenario->currents.kind == CurrentSourceKind::files) {
    auto planned_mode = planned_time_mode_of(result, args.route);
    if (!planned_mode) return report(planned_mode.error());
    time.current_time_mode = *planned_mode;
  }
  if (auto applied = apply_time_options(time, *scenario); !applied) return report(applied.error());
  // A result.json's route departs when it was planned to, unless --depart says otherwise.
  if (args.time.depart.empty()) {
    auto planned_departure = planned_departure_of(result, args.route, args.route_id);
    if (!planned_departure) return report(planned_departure.error());
    if (*planned_departure) scenario->departure = {**planned_departure, std::nullopt};
  }
  auto environment = build_environment(*scenario);
  if (!environment) return report(environment.error());
  auto shared = std::make_shared<const Environment>(std::move(*environment));
  auto evaluator = Evaluator::create(shared, evaluator_options_for(*scenario));
  if (!evaluator) return report(evaluator.error());
  auto frame = LocalFrame::create(shared->frame.origin_lon_deg, shared->frame.origin_lat_deg);
  if (!frame) return report(frame.error());
  auto in_frame = route_in_frame(*free_geo, *frame, args.route, scenario_name, planned_scenario);
  if (!in_frame) return report(in_frame.error());
  const std::vector<Vec3>& free_local = *in_frame;
  EvaluatorWorkspace ws = evaluator->make_workspace();
  const double departure = evaluator->departure_earliest_s();
  const EvaluationResult& r = evaluator->evaluate_free_points(free_local, departure, ws);
  std::printf("route %s on %s\n", args.route.c_str(), scenario->name.c_str());
  const char* mode =
      scenario->currents.kind == CurrentSourceKind::builtin       ? "built-in (steady)"
      : scenario->currents.time_mode == CurrentTimeMode::varying  ? "varying (follows the arrival time)"
      : scenario->currents.time_mode == CurrentTimeMode::envelope ? "envelope over all snapshots"
                                                                  : "one snapshot (index)";
  std::printf("  currents over time        %s, %zu snapshot(s)\n", mode,
              evaluator->currents().snapshot_count());
  std::printf("  departure                 %s\n", format_utc_time(departure).c_str());
  std::printf("  navigation time (10^3 s)  %s\n", interval_text(r.time_s, 1e3).c_str());
  if (std::isfinite(r.time_s.hi())) {
    std::printf("  arrival                   [%s, %s]\n", format_utc_time(departure + r.time_s.lo()).c_str(),
                format_utc_time(departure + r.time_s.hi()).c_str());
  }
  std::printf("  danger                    %s\n", interval_text(r.danger, 1.0).c_str());
  std::printf("  length (km)               %s\n", interval_text(r.length_m, 1e3).c_str());
  std::printf("  seabed clearance (m)      %s\n", interval_text(r.min_clearance_m, 1.0).c_str());
  std::printf("  smoothness P1 %.4f  P2 %.4f  S %.4f\n", r.p1_rad, r.p2_rad, r.smoothness);
  std::printf("  %s", r.feasible() ? "feasible\n" : "INFEASIBLE:\n");
  const std::size_t recorded = std::min(r.violations.size(), r.violation_count);
  for (std::size_t v = 0; v < recorded; ++v) {
    std::printf("    %s at leg %zu by %g\n", std::string(constraint_name(r.violations[v].kind)).c_str(),
                r.violations[v].leg, r.violations[v].amount);
  }
  return r.feasible() ? kExitOk : kExitInfeasible;
}

}  // namespace auvplan::cli
