// `auvplan export RESULT.json [--route ID] --format gpx|csv|geojson --out FILE [--spacing M]`:
// any archived route of a plan as a file for navigation (docs/cli.md, "export"). The route is
// certified again over its continuous curve on the scenario it was planned on, so that the route
// points carry the curve's arrival-time enclosures and the file says whether the route is proven;
// one that is not is still written, marked uncertified, with exit code 4.
#include "cli/export_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "auvplan/certification/certificate_findings.hpp"
#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/geometry/bspline_enclosure.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/output/route_export.hpp"
#include "auvplan/planning/navigation_route.hpp"
#include "cli/commands.hpp"
#include "cli/number_option.hpp"
#include "cli/output_directory.hpp"
#include "cli/route_file.hpp"
#include "cli/scenario_inputs.hpp"

namespace auvplan::cli {

void add_export_options(CLI::App& command, ExportArguments& args) {
  command.add_option("result", args.result, "A result.json written by auvplan plan")->required()->check(reject_empty_input);
  command.add_option("--route", args.route_id,
                     "The archived route's id, e.g. route-3 (default: the chosen route, else the best candidate)")
      ->check(reject_empty_input);
  command.add_option("--format", args.format, "gpx | csv | geojson")
      ->required()
      ->check(CLI::IsMember({"gpx", "csv", "geojson"}));
  command.add_option("--out", args.out, "The file to write (replaced atomically)")->required()->check(reject_empty_path);
  command.add_option("--spacing", args.spacing_m, "Spacing of the route points along the curve, m (default: 1000)")
      ->check(plain_range(1.0, 1e7, "m"));
}

int run_export(const ExportArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  const std::filesystem::path out(args.out);
  std::error_code ec;
  if (std::filesystem::is_directory(out, ec)) {
    return report(make_error(ErrorCode::invalid_argument, "expected a file path, got a directory", args.out, "--out"));
  }
  const nlohmann::json doc = result_document(args.result);
  if (doc.value("format", std::string()) != "auvplan-result") {
    return report(make_error(ErrorCode::file_format, "expected a result.json written by auvplan plan", args.result,
                             "format"));
  }
  auto free_geo = read_route_free_points(args.result, args.route_id);
  if (!free_geo) return report(free_geo.error());
  auto planned_on = planned_scenario_of(doc, args.result);
  if (!planned_on) return report(planned_on.error());
  const std::string scenario_name = planned_on->empty() ? std::string(kDefaultScenarioName) : *planned_on;
  auto scenario = load_route_scenario(scenario_name, !planned_on->empty(), args.result);
  if (!scenario) return report(scenario.error());
  scenario->route.free_control_points = free_geo->size();
  auto environment = build_environment(*scenario);
  if (!environment) return report(environment.error());
  auto shared = std::make_shared<const Environment>(std::move(*environment));
  auto frame = LocalFrame::create(shared->frame.origin_lon_deg, shared->frame.origin_lat_deg);
  if (!frame) return report(frame.error());
  auto free_local = route_in_frame(*free_geo, *frame, args.result, scenario_name, *planned_on);
  if (!free_local) return report(free_local.error());
  // The route's id as the result names it, and its departure.
  std::string id = args.route_id;
  if (id.empty()) {
    const bool none_chosen = doc.contains("chosen_route") && doc["chosen_route"].is_null();
    id = doc.value(none_chosen ? "candidate_route" : "chosen_route", std::string());
  }
  auto departure = planned_departure_of(doc, args.result, args.route_id);
  if (!departure) return report(departure.error());
  const double departure_s = departure->value_or(shared->currents.times_s.front());

  auto certifier = Certifier::create(shared, certify_options_for(evaluator_options_for(*scenario), 0.0));
  if (!certifier) return report(certifier.error());
  auto certificate = certifier->certify_free_points(*free_local);
  if (!certificate) return report(certificate.error());
  // Times outside the data (a time-resolved current model): not a flyable proof.
  bool late = false;
  if (shared->current_data_times && scenario->currents.kind == CurrentSourceKind::files &&
      scenario->currents.time_mode != CurrentTimeMode::index) {
    late = !(departure_s + certificate->time_s.hi() <= shared->current_data_times->last_s);
  }
  const bool certified = certificate->overall == Verdict::Proven && !late;

  std::vector<Vec3> control = {shared->start, shared->start, shared->start};
  control.insert(control.end(), free_local->begin(), free_local->end());
  control.insert(control.end(), {shared->end, shared->end, shared->end});
  NavigationLabels labels;
  labels.id = id;
  labels.certified = certified;
  labels.verdict = std::string(verdict_name(certificate->overall));
  labels.name = scenario->name + " " + id + (certified ? "" : " (uncertified)");
  labels.description = certified ? "certificate over the continuous curve: proven"
                                 : std::string("UNCERTIFIED, not to be navigated as it is: the certificate is ") +
                                       labels.verdict + (late ? " and the arrival is after the current data" : "");
  NavigationOptions options;
  options.spacing_m = args.spacing_m;
  auto nav = navigation_route(*shared, control, &*certificate, departure_s, labels, options);
  if (!nav) {
    Error error = nav.error();
    if (error.field == "spacing_m") error.field = "--spacing";
    return report(error);
  }
  std::string text;
  if (args.format == "gpx") {
    text = to_gpx(*nav);
  } else if (args.format == "csv") {
    text = to_navigation_csv(*nav);
  } else {
    ExportedRoute e;
    e.id = id;
    e.chosen = id == doc.value("chosen_route", std::string());
    for (const NavigationPoint& p : nav->points) e.waypoints.push_back(p.position);
    e.numbers = {{"time_lo_s", certificate->time_s.lo()}, {"time_hi_s", certificate->time_s.hi()},
                 {"danger_lo", certificate->danger.lo()}, {"danger_hi", certificate->danger.hi()},
                 {"length_m", certificate->length_m.hi()}, {"spacing_m", args.spacing_m}};
    e.texts = {{"name", nav->name},
               {"certificate", labels.verdict},
               {"status", certified ? "certified" : "uncertified"},
               {"description", nav->description}};
    text = to_geojson({e});
  }
  if (auto written = write_file_atomically(out, text); !written) return report(written.error());
  std::printf("%s: %s, %zu route points, certificate %s%s\n", args.out.c_str(), id.c_str(), nav->points.size(),
              labels.verdict.c_str(), late ? " (arrives after the current data)" : "");
  if (!certified) {
    std::fprintf(stderr, "auvplan: %s is not proven over its continuous curve; written marked uncertified:\n%s",
                 id.c_str(), certificate_findings(*certificate).c_str());
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace auvplan::cli
