// `auvplan evaluate ROUTE.json [SCENARIO]`: the proven intervals and constraints of a given route.
// ROUTE.json is either a result.json of `auvplan plan` (its chosen route, or --route ID) or a route
// file {"control_points": [{"lon_deg", "lat_deg", "depth_m"}, ...]} with the full control polygon
// (S, S, S, F1..Fn, E, E, E) or {"free_points": [...]} with F1..Fn only (docs/cli.md).
#include "cli/evaluate_command.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/environment/utc_time.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/planning/planner.hpp"
#include "cli/commands.hpp"
#include "cli/route_file.hpp"

namespace auvplan::cli {

void add_evaluate_options(CLI::App& command, EvaluateArguments& args) {
  command.add_option("route", args.route, "Route JSON, or a result.json written by auvplan plan")->required();
  command.add_option("scenario", args.scenario,
                     "Scenario file or built-in name (default: a result.json's own scenario, else paper-map1)");
  command.add_option("--route", args.route_id, "With a result.json: the route id (default: the chosen one)");
  add_time_options(command, args.time, false);
}

namespace {

// The scenario a result.json was planned on ("builtin:<name>" -> "<name>"), or "" if `path` is
// not a result.json or does not say. Evaluating a result's route on another scenario than its own
// would report a meaningless route, so that scenario is the default.
std::string scenario_of_result(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || doc.value("format", "") != "auvplan-result") return {};
  const nlohmann::json* scenario = nullptr;
  if (doc.contains("provenance") && doc["provenance"].is_object() && doc["provenance"].contains("scenario")) {
    scenario = &doc["provenance"]["scenario"];
  }
  if (scenario == nullptr || !scenario->is_object()) return {};
  const std::string source = scenario->value("source", "");
  const std::string builtin_prefix = "builtin:";
  if (source.rfind(builtin_prefix, 0) == 0) return source.substr(builtin_prefix.size());
  return source;
}

// The current time mode a result.json was planned with (scenario.currents.time_mode), or "".
std::string time_mode_of_result(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("scenario") || !doc["scenario"].is_object())
    return {};
  const nlohmann::json& sc = doc["scenario"];
  if (!sc.contains("currents") || !sc["currents"].is_object()) return {};
  const std::string mode = sc["currents"].value("time_mode", "");
  return mode == "steady" ? std::string() : mode;
}

// The departure (s since 1970 UTC) recorded with a route of a result.json (route `id`, or the
// chosen one), if any.
std::optional<double> departure_of_result(const std::string& path, const std::string& id) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("routes") || !doc["routes"].is_array())
    return std::nullopt;
  for (const nlohmann::json& r : doc["routes"]) {
    if (!r.is_object()) continue;
    const bool match = id.empty() ? r.value("chosen", false) : r.value("id", "") == id;
    if (match && r.contains("departure") && r["departure"].is_object() && r["departure"].contains("time_s") &&
        r["departure"]["time_s"].is_number()) {
      return r["departure"]["time_s"].get<double>();
    }
  }
  return std::nullopt;
}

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
  std::string scenario_name = args.scenario.empty() ? scenario_of_result(args.route) : args.scenario;
  if (scenario_name.empty()) scenario_name = kDefaultScenarioName;
  auto scenario = load_scenario(scenario_name);
  if (!scenario) return report(scenario.error());
  scenario->route.free_control_points = free_geo->size();
  // A result.json is evaluated on the current model it was planned with, unless the flag says.
  TimeArguments time = args.time;
  if (time.current_time_mode.empty() && scenario->currents.kind == CurrentSourceKind::files) {
    time.current_time_mode = time_mode_of_result(args.route);
  }
  if (auto applied = apply_time_options(time, *scenario); !applied) return report(applied.error());
  // A result.json's route departs when it was planned to, unless --depart says otherwise.
  const std::optional<double> planned_departure =
      args.time.depart.empty() ? departure_of_result(args.route, args.route_id) : std::nullopt;
  if (planned_departure) scenario->departure = {*planned_departure, std::nullopt};
  auto environment = build_environment(*scenario);
  if (!environment) return report(environment.error());
  auto shared = std::make_shared<const Environment>(std::move(*environment));
  auto evaluator = Evaluator::create(shared, evaluator_options_for(*scenario));
  if (!evaluator) return report(evaluator.error());
  auto frame = LocalFrame::create(shared->frame.origin_lon_deg, shared->frame.origin_lat_deg);
  if (!frame) return report(frame.error());
  std::vector<Vec3> free_local;
  for (const GeoPoint& g : *free_geo) free_local.push_back(frame->to_local(g));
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
