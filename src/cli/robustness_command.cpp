// `auvplan robustness RESULT.json [--samples N] [--seed S] [--truncate] [--out DIR]`.
// Re-plans nothing: the routes' control points are read from the result, the scenario is rebuilt
// from its source (as planned: MOSBOA without uncertainty), each route is re-evaluated for its
// planned intervals and flown through the same N random realisations (stream 0; docs/reproduction.md).
#include "cli/robustness_command.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/io/text_file.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "cli/commands.hpp"
#include "cli/json_fields.hpp"
#include "cli/number_option.hpp"
#include "cli/output_directory.hpp"
#include "cli/route_file.hpp"
#include "cli/scenario_inputs.hpp"
#include "cli/figures.hpp"
#include "cli/seed_option.hpp"

namespace auvplan::cli {

void add_robustness_options(CLI::App& command, RobustnessArguments& args) {
  command.add_option("result", args.result, "result.json written by auvplan plan")->required()->check(reject_empty_input);
  command.add_option("--samples", args.samples, "Realisations per route (default 1000, at most 10^8)")
      ->check(CLI::Range(std::size_t{1}, robustness::MonteCarloOptions::kMaxSamples));
  command.add_option("--seed", args.seed, "Seed of the realisations (default 1)")->check(seed_validator());
  command.add_flag("--truncate", args.truncate, "Truncate the draws to the box / ball (|z| <= 3)");
  command.add_flag("--global", args.global_field, "One current perturbation for the whole field");
  // The domains of MonteCarloOptions::validate, checked while parsing so that a message names the
  // option rather than the library's field.
  const double unbounded = std::numeric_limits<double>::infinity();
  command.add_option("--phi", args.phi_mps, "Tested speed half-width, m/s, >= 0 (default: the scenario's)")
      ->check(plain_range(0.0, unbounded, "m/s"));
  command.add_option("--theta", args.theta_deg, "Tested direction half-width, 0 .. 180 degrees (default: the scenario's)")
      ->check(plain_range(0.0, 180.0, "degrees"));
  command.add_option("--radius", args.hazard_radius_m, "Tested hazard radius, m, >= 0 (default: the scenario's)")
      ->check(plain_range(0.0, unbounded, "m"));
  command.add_option("--threads", args.threads, "Worker threads (results do not depend on it; 0 = all cores)")
      ->check(CLI::Range(std::size_t{0}, robustness::MonteCarloOptions::kMaxThreads));
  command.add_option("--out", args.out, "Output directory for robustness.json (default: the folder of RESULT)")
      ->check(reject_empty_path);
  command.add_flag("--plots", args.plots, "Also write monte_carlo.png: histograms per route (needs python3 with matplotlib)");
}

namespace {

using Json = nlohmann::ordered_json;

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

struct ReadRoute {
  std::string id;
  bool chosen = false;
  std::vector<GeoPoint> free_geo;
  std::optional<double> departure_s;  // the route's departure in result.json (s since 1970 UTC)
};

Expected<std::vector<GeoPoint>> read_points(const nlohmann::json& array, const std::string& source,
                                            const std::string& field) {
  if (!array.is_array() || array.size() < 7) {
    return fail(ErrorCode::file_format, "expected a control polygon (S x3, free points, E x3)", source, field);
  }
  std::vector<GeoPoint> points;
  for (std::size_t k = 0; k < array.size(); ++k) {
    const auto& p = array[k];
    for (const char* key : {"lon_deg", "lat_deg", "depth_m"}) {
      if (!p.is_object() || !p.contains(key) || !p[key].is_number() || !std::isfinite(p[key].get<double>())) {
        return fail(ErrorCode::file_format, std::string("expected a finite number \"") + key + "\"", source,
                    field + "[" + std::to_string(k) + "]");
      }
    }
    points.push_back({p["lon_deg"].get<double>(), p["lat_deg"].get<double>(), p["depth_m"].get<double>()});
  }
  return std::vector<GeoPoint>(points.begin() + 3, points.end() - 3);
}

Expected<void> run_robustness_job(const RobustnessArguments& args, const std::filesystem::path& dir) {
  const auto text = read_text_file(args.result, "result file");
  if (!text) return Unexpected(text.error());
  const nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("format") || doc["format"] != "auvplan-result") {
    return fail(ErrorCode::file_format, "expected a result.json written by auvplan plan", args.result, "format");
  }
  // Every field read below is checked for its type (cli/json_fields.hpp): a mistyped one is an
  // input error naming it, not an exception.
  const std::string& file = args.result;
  const auto prov = object_field(doc, "provenance", file, "provenance");
  if (!prov) return Unexpected(prov.error());
  const auto strategy_field = string_field(*prov, "strategy", "sboa", file, "provenance.strategy");
  if (!strategy_field) return Unexpected(strategy_field.error());
  const std::string strategy = *strategy_field;
  const auto prov_scenario = object_field(*prov, "scenario", file, "provenance.scenario");
  if (!prov_scenario) return Unexpected(prov_scenario.error());
  const auto source_field = string_field(*prov_scenario, "source", "", file, "provenance.scenario.source");
  if (!source_field) return Unexpected(source_field.error());
  const std::string source = *source_field;
  if (source.empty()) return fail(ErrorCode::file_format, "expected the scenario's source", args.result, "provenance.scenario.source");
  if (!doc.contains("routes") || !doc["routes"].is_array() || doc["routes"].empty()) {
    return fail(ErrorCode::file_format, "expected a non-empty array", args.result, "routes");
  }
  std::vector<ReadRoute> routes;
  for (std::size_t k = 0; k < doc["routes"].size(); ++k) {
    const auto& r = doc["routes"][k];
    const std::string field = "routes[" + std::to_string(k) + "].control_points";
    if (!r.is_object()) return fail(ErrorCode::file_format, "expected an object", args.result, "routes[" + std::to_string(k) + "]");
    auto pts = read_points(r.value("control_points", nlohmann::json()), args.result, field);
    if (!pts) return Unexpected(pts.error());
    const std::string at = "routes[" + std::to_string(k) + "]";
    std::optional<double> departure;
    const auto departure_object = object_field(r, "departure", file, at + ".departure");
    if (!departure_object) return Unexpected(departure_object.error());
    if (departure_object->contains("time_s")) {
      const auto time = number_field(*departure_object, "time_s", 0.0, -DBL_MAX, file, at + ".departure.time_s");
      if (!time) return Unexpected(time.error());
      departure = *time;
    }
    const auto id = string_field(r, "id", "route-" + std::to_string(k + 1), file, at + ".id");
    if (!id) return Unexpected(id.error());
    const auto chosen = bool_field(r, "chosen", false, file, at + ".chosen");
    if (!chosen) return Unexpected(chosen.error());
    routes.push_back({*id, *chosen, std::move(*pts), departure});
  }

  // The scenario as planned (the result's uncertainty; MOSBOA: without uncertainty).
  auto loaded = load_planned_scenario(source, args.result);
  if (!loaded) return Unexpected(loaded.error());
  // The same scenario and data as planned: a scenario file edited since would test the routes in
  // another scenario without a word.
  const auto hashes = scenario_input_hashes(source, *loaded);
  if (!hashes) return Unexpected(hashes.error());
  if (auto unchanged = check_inputs_unchanged(doc, args.result, *hashes); !unchanged) return Unexpected(unchanged.error());
  Scenario tested = *loaded;
  // The limits as planned (plan --between-samples may have overridden the scenario's).
  const auto between = planned_between_samples_of(doc, file);
  if (!between) return Unexpected(between.error());
  if (!between->empty()) tested.route.check_curve_between_samples = *between == "curve";
  const auto planned_scenario = object_field(doc, "scenario", file, "scenario");
  if (!planned_scenario) return Unexpected(planned_scenario.error());
  const auto u = object_field(*planned_scenario, "uncertainty", file, "scenario.uncertainty");
  if (!u) return Unexpected(u.error());
  const auto enabled = bool_field(*u, "enabled", true, file, "scenario.uncertainty.enabled");
  if (!enabled) return Unexpected(enabled.error());
  if (*enabled) {
    // The same limits as a scenario's uncertainty section (docs/scenarios.md).
    const auto phi = number_field(*u, "phi_mps", tested.uncertainty.phi_mps, 0.0, file, "scenario.uncertainty.phi_mps");
    if (!phi) return Unexpected(phi.error());
    const auto theta = number_field(*u, "theta_deg", tested.uncertainty.theta_deg, 0.0, file, "scenario.uncertainty.theta_deg");
    if (!theta) return Unexpected(theta.error());
    if (*theta > 180.0) {
      return fail(ErrorCode::file_format, "expected a number in [0, 180]", file, "scenario.uncertainty.theta_deg");
    }
    const auto radius = number_field(*u, "hazard_radius_m", tested.uncertainty.hazard_radius_m, 0.0, file,
                                     "scenario.uncertainty.hazard_radius_m");
    if (!radius) return Unexpected(radius.error());
    tested.uncertainty.phi_mps = *phi;
    tested.uncertainty.theta_deg = *theta;
    tested.uncertainty.hazard_radius_m = *radius;
  }
  // The current model over time as planned (docs/evaluator.md#time-varying-currents; absent in older results: the scenario's).
  if (tested.currents.kind == CurrentSourceKind::files) {
    const auto currents = object_field(*planned_scenario, "currents", file, "scenario.currents");
    if (!currents) return Unexpected(currents.error());
    const auto mode = string_field(*currents, "time_mode", "", file, "scenario.currents.time_mode");
    if (!mode) return Unexpected(mode.error());
    if (*mode == "varying") tested.currents.time_mode = CurrentTimeMode::varying;
    if (*mode == "envelope") tested.currents.time_mode = CurrentTimeMode::envelope;
    if (*mode == "index") tested.currents.time_mode = CurrentTimeMode::index;
  }
  Scenario planned = strategy == "mosboa" ? without_uncertainty(tested) : tested;
  planned.route.free_control_points = routes.front().free_geo.size();
  auto environment = build_environment(planned);
  if (!environment) return Unexpected(environment.error());
  auto shared = std::make_shared<const Environment>(std::move(*environment));
  auto evaluator = Evaluator::create(shared, evaluator_options_for(planned));
  if (!evaluator) return Unexpected(evaluator.error());
  auto frame = LocalFrame::create(shared->frame.origin_lon_deg, shared->frame.origin_lat_deg);
  if (!frame) return Unexpected(frame.error());

  // Every input is read and valid: an unusable output directory is reported now, before the Monte
  // Carlo run, not after it (and a bad input creates no directory).
  if (auto usable = prepare_output_directory(dir); !usable) return usable;

  robustness::MonteCarloOptions mc;
  mc.samples = args.samples;
  mc.seed = args.seed;
  mc.truncate = args.truncate;
  mc.field = args.global_field ? robustness::FieldDraw::global : robustness::FieldDraw::per_cell;
  mc.phi_mps = args.phi_mps.value_or(tested.uncertainty.phi_mps);
  mc.theta_deg = args.theta_deg.value_or(tested.uncertainty.theta_deg);
  mc.hazard_radius_m = args.hazard_radius_m.value_or(tested.uncertainty.hazard_radius_m);
  mc.threads = args.threads;
  auto sampler = robustness::RealisationSampler::create(*evaluator, mc);
  if (!sampler) return Unexpected(sampler.error());

  Json out;
  out["format"] = "auvplan-robustness";
  out["format_version"] = 1;
  out["result"] = args.result;
  out["strategy"] = strategy;
  out["scenario"] = source;
  out["options"] = {{"samples", mc.samples},
                    {"seed", mc.seed},
                    {"phi_mps", mc.phi_mps},
                    {"theta_deg", mc.theta_deg},
                    {"hazard_radius_m", *mc.hazard_radius_m},
                    {"sigma", "half-width / 3"},
                    {"truncate", mc.truncate},
                    {"field", args.global_field ? "global" : "per_cell"}};
  Json route_array = Json::array();
  EvaluatorWorkspace ws = evaluator->make_workspace();
  std::printf("%-9s %6s %10s %10s %10s %7s %7s %9s %11s %8s\n", "route", "chosen", "T min ks", "T max ks",
              "T var", "H min", "H max", "H var", "infeasible", "inside");
  for (std::size_t k = 0; k < routes.size(); ++k) {
    std::vector<Vec3> free_local;
    for (const GeoPoint& g : routes[k].free_geo) free_local.push_back(frame->to_local(g));
    // Each route departs when it was planned to (time-varying currents, docs/evaluator.md#time-varying-currents).
    const double departure = routes[k].departure_s.value_or(evaluator->departure_earliest_s());
    const EvaluationResult planned_eval = evaluator->evaluate_free_points(free_local, departure, ws);
    robustness::MonteCarloOptions route_mc = mc;
    route_mc.departure_s = departure;
    auto r = robustness::assess_route(*evaluator, *sampler, free_local, planned_eval.time_s,
                                      planned_eval.danger, route_mc, 0);
    if (!r) return Unexpected(r.error());
    Json times = Json::array(), dangers = Json::array();
    for (double t : r->time_samples_s) times.push_back(number_or_null(t));
    for (double h : r->danger_samples) dangers.push_back(h);
    route_array.push_back({{"id", routes[k].id},
                           {"chosen", routes[k].chosen},
                           {"planned_time_s", {number_or_null(planned_eval.time_s.lo()), number_or_null(planned_eval.time_s.hi())}},
                           {"planned_danger", {planned_eval.danger.lo(), planned_eval.danger.hi()}},
                           {"passable", r->passable},
                           {"infeasible", r->infeasible},
                           {"impassable", r->impassable},
                           {"danger_one", r->danger_one},
                           {"infeasible_frequency", r->infeasible_frequency()},
                           {"time_min_s", number_or_null(r->time_min_s)},
                           {"time_max_s", number_or_null(r->time_max_s)},
                           {"time_mean_s", number_or_null(r->time_mean_s)},
                           {"time_variance_s2", number_or_null(r->time_variance_s2)},
                           {"danger_min", r->danger_min},
                           {"danger_max", r->danger_max},
                           {"danger_mean", r->danger_mean},
                           {"danger_variance", r->danger_variance},
                           {"inside_planned_share", r->inside_share()},
                           {"time_samples_s", times},
                           {"danger_samples", dangers}});
    std::printf("%-9s %6s %10.4f %10.4f %10.4f %7.4f %7.4f %9.5f %5zu (%zu/%zu) %7.1f%%\n", routes[k].id.c_str(),
                routes[k].chosen ? "yes" : "", r->time_min_s / 1e3, r->time_max_s / 1e3, r->time_variance_s2 / 1e6,
                r->danger_min, r->danger_max, r->danger_variance, r->infeasible, r->impassable, r->danger_one,
                100.0 * r->inside_share());
  }
  out["routes"] = route_array;
  const std::filesystem::path path = dir / "robustness.json";
  if (auto written = write_file_atomically(path, out.dump(2) + "\n"); !written) return written;
  std::printf("wrote %s\n", path.string().c_str());
  return {};
}

}  // namespace

int run_robustness(const RobustnessArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  // robustness.json goes beside the result it assesses unless --out says otherwise.
  const std::filesystem::path dir = args.out.empty() ? directory_of_input(args.result) : std::filesystem::path(args.out);
  if (auto done = run_robustness_job(args, dir); !done) return report(done.error());
  if (args.plots) {
    // The histograms of realised time and danger per route, with the planned intervals marked.
    if (const int status = run_plotting_tool({args.result, "--out", dir.string(), "--monte-carlo",
                                              (dir / "robustness.json").string(), "--histograms-only"});
        status != kExitOk) {
      return status;
    }
    std::printf("figure: %s\n", (dir / "monte_carlo.png").string().c_str());
  }
  return kExitOk;
}

}  // namespace auvplan::cli
