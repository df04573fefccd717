// `auvplan plan`: plan on a scenario, certify every archived route over its continuous curve, choose
// the route handed out among the proven ones (docs/cli.md, "Choosing the route"), print the summary
// table, and write one consistent set of files (run_files.hpp): result.json, routes.geojson,
// route.gpx and waypoints.csv (route.uncertified.gpx / waypoints.uncertified.csv when no route is
// proven), certificate.json and, with --plots, the figures.
#include "cli/plan_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/certification/certificate_findings.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/output/route_export.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/output/sha256.hpp"
#include "auvplan/planning/navigation_route.hpp"
#include "auvplan/planning/result_json.hpp"
#include "auvplan/planning/route_choice.hpp"
#include "cli/commands.hpp"
#include "cli/number_option.hpp"
#include "cli/output_directory.hpp"
#include "cli/run_files.hpp"
#include "cli/scenario_inputs.hpp"
#include "cli/figures.hpp"
#include "cli/seed_option.hpp"
#include "cli/summary_table.hpp"
#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/certification/route_certificate.hpp"

namespace auvplan::cli {

void add_plan_options(CLI::App& command, PlanArguments& args) {
  command.add_option("scenario", args.scenario, "Scenario JSON file or built-in name (default: paper-map1)")
      ->check(reject_empty_input);
  command.add_option("--algorithm", args.algorithm, "sboa | woa | jaya | boa | sswo | mosboa (default: sboa)")
      ->check(CLI::IsMember({"sboa", "woa", "jaya", "boa", "sswo", "mosboa"}));
  // seed_validator: CLI11 2.1 would otherwise wrap "-1" round to 2^64 - 1 and saturate 2^64 silently.
  command.add_option("--seed", args.seed, "Random seed, 0 .. 2^64-1; equal seeds give equal results (default: 1)")
      ->check(seed_validator());
  command.add_option("--population", args.population, "Population size N, 4 .. 100000 (default: 30)")
      ->check(CLI::Range(4, 100000));
  command.add_option("--iterations", args.iterations, "Iterations T, 1 .. 10^7 (default: 600)")
      ->check(CLI::Range(1, 10000000));
  command.add_option("--threads", args.threads,
                     "Evaluation and certification threads, 1 .. 256; any number gives the same result (default: 1)")
      ->check(CLI::Range(1, 256));
  command.add_option("--out", args.out, "Output directory, created if needed (default: auvplan-out)")
      ->check(reject_empty_path);
  command.add_flag("--plots", args.plots, "Also write PNG figures (needs python3 with matplotlib)");
  command.add_option("--choose", args.choose,
                     "Which proven route is handed out: smoothest (the paper's rule), fastest (least worst-case "
                     "time), safest (least worst-case danger), knee (of the interval front) (default: smoothest)")
      ->check(CLI::IsMember({"smoothest", "fastest", "safest", "knee"}));
  CLI::Option* no_certify = command.add_flag(
      "--no-certify", args.no_certify,
      "Make no certificate over the continuous curve: the route handed out is marked uncertified");
  CLI::Option* allow_unproven = command.add_flag(
      "--allow-unproven", args.allow_unproven,
      "When no archived route is proven, hand out the rule's choice among the feasible routes with exit 0 "
      "(marked uncertified) instead of exit 4");
  command
      .add_flag("--require-proven", args.require_proven,
                "Exit 4 unless the route handed out is proven: the default, accepted for scripts that pass it")
      ->excludes(no_certify)
      ->excludes(allow_unproven);
  command.add_flag("--allow-time-extrapolation", args.allow_time_extrapolation,
                   "Plan even when the departure, its window or an arrival lies outside the times of the current "
                   "data (a warning, recorded in result.json and certificate.json)");
  command.add_option("--spacing", args.spacing_m,
                     "Spacing of the route points along the curve in route.gpx and waypoints.csv, m (default: 1000)")
      ->check(plain_range(1.0, 1e7, "m"));
  command.add_flag("--quiet", args.quiet, "No progress bar and no table");
  command.add_flag("--verbose", args.verbose, "Also print the effective options");
  command.add_option("--between-samples", args.between_samples,
                     "What the vehicle limits and seabed margin are checked on: curve (also the continuous B-spline "
                     "between the samples, the model the certificate proves) or sampled (the samples and the legs "
                     "between them, the paper's model) (default: the scenario's route.between_samples, else curve)")
      ->check(CLI::IsMember({"sampled", "curve"}));
  add_time_options(command, args.time, true);
}

namespace {

class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO) == 1) {}
  bool update(const optimise::ProgressReport& report) {
    if (!enabled_) return true;
    const auto now = std::chrono::steady_clock::now();
    if (report.record.iteration != report.max_iterations && now - last_ < std::chrono::milliseconds(100)) return true;
    last_ = now;
    const double fraction = report.max_iterations > 0 ? static_cast<double>(report.record.iteration) /
                                                            static_cast<double>(report.max_iterations)
                                                      : 0.0;
    const double elapsed = std::chrono::duration<double>(now - started_).count();
    const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r[%.*s%*s] it %zu/%zu  evals %zu  archive %zu  ETA %.1f s ", filled,
                 "##############################", width - filled, "", report.record.iteration, report.max_iterations,
                 report.record.evaluations, report.record.archive_size, eta);
    if (report.record.iteration == report.max_iterations) std::fprintf(stderr, "\n");
    return true;
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace

namespace {

// "impassable_leg (99), seabed_clearance (3)": the violation kinds of the archive's routes, most
// frequent first, for the message that no feasible route was found.
std::string leading_violations(const PlanResult& plan) {
  std::vector<std::pair<std::size_t, std::string>> counts;
  for (const PlannedRoute& r : plan.routes) {
    const std::size_t recorded = std::min(r.evaluation.violations.size(), r.evaluation.violation_count);
    for (std::size_t v = 0; v < recorded; ++v) {
      const std::string name(constraint_name(r.evaluation.violations[v].kind));
      auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.second == name; });
      if (it == counts.end()) {
        counts.emplace_back(1, name);
      } else {
        ++it->first;
      }
    }
  }
  std::stable_sort(counts.begin(), counts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  for (std::size_t k = 0; k < counts.size() && k < 4; ++k) {
    out += (k ? ", " : "") + counts[k].second + " (" + std::to_string(counts[k].first) + ")";
  }
  return out.empty() ? std::string("no recorded violation") : out;
}

std::string interval_text(const Interval& x, double scale, const char* format) {
  char lo[32], hi[32];
  if (std::isfinite(x.lo())) std::snprintf(lo, sizeof lo, format, x.lo() / scale); else std::snprintf(lo, sizeof lo, "-inf");
  if (std::isfinite(x.hi())) std::snprintf(hi, sizeof hi, format, x.hi() / scale); else std::snprintf(hi, sizeof hi, "+inf");
  return std::string("[") + lo + ", " + hi + "]";
}

// What route.gpx / waypoints.csv say of the route they carry.
NavigationLabels labels_for(const PlanResult& plan, const std::string& scenario_name) {
  const PlannedRoute& r = plan.routes[plan.chosen_index];
  NavigationLabels labels;
  labels.id = "route-" + std::to_string(plan.chosen_index + 1);
  labels.certified = plan.choice.certified;
  labels.verdict = r.certificate ? std::string(verdict_name(r.certificate->overall)) : std::string("not certified");
  labels.name = scenario_name + " " + labels.id + (labels.certified ? "" : " (uncertified)");
  if (labels.certified) {
    labels.description = "certificate over the continuous curve: proven; time " +
                         interval_text(r.certificate->time_s, 1.0, "%.0f") + " s, danger " +
                         interval_text(r.certificate->danger, 1.0, "%.4f") + "; rule " +
                         std::string(route_choice_name(plan.choice.rule));
  } else {
    std::string first = plan.choice.reason.substr(0, plan.choice.reason.find('\n'));
    const std::size_t text = first.find_first_not_of(' ');
    first = text == std::string::npos ? std::string() : first.substr(text);
    labels.description = "UNCERTIFIED, not to be navigated as it is: no archived route is proven (" +
                         (first.empty() ? labels.verdict : first) + ")";
  }
  return labels;
}

}  // namespace

int run_plan(const PlanArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  const std::string scenario_name = args.scenario.empty() ? std::string(kDefaultScenarioName) : args.scenario;
  auto scenario = load_scenario(scenario_name);
  if (!scenario) return report(scenario.error());
  if (auto applied = apply_time_options(args.time, *scenario); !applied) return report(applied.error());
  if (!args.between_samples.empty()) scenario->route.check_curve_between_samples = args.between_samples == "curve";
  auto choice = parse_route_choice(args.choose, "--choose");
  if (!choice) return report(choice.error());
  // An unusable --out is reported before the (possibly long) planning, not after it; a folder this
  // run creates is removed again if the run fails before writing into it.
  const std::filesystem::path out(args.out);
  std::error_code exists_ec;
  const bool created_out = !std::filesystem::exists(out, exists_ec);
  if (auto usable = prepare_output_directory(out); !usable) return report(usable.error());
  const auto fail_run = [&](const Error& error) {
    remove_if_created_and_empty(out, created_out);
    return report(error);
  };

  PlanRequest request;
  request.strategy = args.algorithm;
  request.optimiser.seed = args.seed;
  request.optimiser.population_size = args.population;
  request.optimiser.budget.max_iterations = args.iterations;
  request.optimiser.threads = args.threads;
  request.certify = !args.no_certify;
  request.choice = *choice;
  request.allow_time_extrapolation = args.allow_time_extrapolation;
  if (args.verbose) {
    std::fprintf(stderr, "scenario: %s (%s)\nalgorithm: %s\noutput directory: %s\nfigures: %s\nchoice: %s\n",
                 scenario->name.c_str(), scenario->source.c_str(), args.algorithm.c_str(), out.string().c_str(),
                 args.plots ? "yes" : "no", args.choose.c_str());
    std::fprintf(stderr, "effective optimiser options:\n%s\n", request.optimiser.describe().c_str());
  }

  ProgressBar bar(!args.quiet);
  auto plan = plan_routes(*scenario, request, [&bar](const optimise::ProgressReport& r) { return bar.update(r); });
  if (!plan) {
    Error error = plan.error();
    // The departure came from the command line: name the option the user typed.
    if (error.code == ErrorCode::time_outside_data && error.field == "departure" && !args.time.depart.empty()) {
      error.field = args.time.depart_latest.empty() ? "--depart" : "--depart/--depart-latest";
    }
    return fail_run(error);
  }
  if (plan->routes.empty()) {
    return fail_run(make_error(ErrorCode::internal, "the optimiser returned an empty archive", "plan"));
  }

  // Provenance: hashes of the scenario file (or of the built-in's name) and of every data file.
  ResultProvenance provenance;
  provenance.command = args.command_line;
  auto hashes = scenario_input_hashes(scenario_name, *scenario);
  if (!hashes) return fail_run(hashes.error());
  provenance.scenario_sha256 = hashes->scenario_sha256;
  provenance.data_files = hashes->data_files;
  provenance.allow_unproven = args.allow_unproven;
  provenance.allow_time_extrapolation = args.allow_time_extrapolation;
  auto routes = exported_routes(*plan);
  if (!routes) return fail_run(routes.error());
  const std::string geojson = to_geojson(*routes);
  provenance.run_id = run_identifier(geojson, provenance);

  // The route handed out (or the best candidate, marked uncertified), for navigation.
  const PlannedRoute& chosen = plan->routes[plan->chosen_index];
  const bool flyable = plan->choice.certified;
  NavigationOptions navigation;
  navigation.spacing_m = args.spacing_m;
  auto nav = navigation_route(*plan->environment, chosen.control_points,
                              chosen.certificate ? &*chosen.certificate : nullptr, chosen.departure_s,
                              labels_for(*plan, scenario->name), navigation);
  if (!nav) {
    Error error = nav.error();
    if (error.field == "spacing_m") error.field = "--spacing";
    return fail_run(error);
  }
  RunFiles files;
  files.emplace_back(out / "routes.geojson", geojson);
  files.emplace_back(out / (flyable ? "route.gpx" : "route.uncertified.gpx"), to_gpx(*nav));
  files.emplace_back(out / (flyable ? "waypoints.csv" : "waypoints.uncertified.csv"), to_navigation_csv(*nav));
  const CertifyOptions certify_options = certify_options_for(plan->evaluator->options(), request.hull_radius_m);
  if (chosen.certificate) {
    auto entry = route_entry_json(*plan, plan->chosen_index);
    if (!entry) return fail_run(entry.error());
    CertificateInputs inputs;
    inputs.route_path = (out / "result.json").string();
    inputs.route_sha256 = sha256_hex(*entry);
    inputs.route_id = nav->id;
    inputs.run_id = provenance.run_id;
    inputs.scenario = scenario->source;
    inputs.scenario_sha256 = provenance.scenario_sha256;
    inputs.time_extrapolation = plan->time_extrapolation.warnings;
    files.emplace_back(out / "certificate.json", certificate_json(*chosen.certificate, certify_options, inputs));
  }
  for (const auto& [path, content] : files) provenance.files.emplace_back(path.filename().string(), sha256_hex(content));
  if (args.plots) provenance.figures = plan_figure_names();
  auto json = plan_result_json(*plan, provenance);
  if (!json) return fail_run(json.error());
  files.insert(files.begin(), {out / "result.json", *json});
  if (auto written = replace_all_or_none(files); !written) return fail_run(written.error());
  // Every file of an earlier run that this one does not write goes (the figures are written anew
  // below, from this result.json).
  std::vector<std::string> kept;
  for (const auto& [path, content] : files) kept.push_back(path.filename().string());
  if (auto removed = remove_stale(out, plan_output_names(), kept); !removed) return report(removed.error());

  if (!args.quiet) {
    std::printf("%s", summary_table(*plan).c_str());
    if (chosen.certificate) {
      std::printf("certificate of %s over its continuous curve: %s (%zu boxes, depth %u)\n", nav->id.c_str(),
                  std::string(verdict_name(chosen.certificate->overall)).c_str(), chosen.certificate->boxes,
                  chosen.certificate->max_depth_reached);
    }
    std::printf("\nwrote:");
    for (const auto& [path, content] : files) std::printf(" %s", path.string().c_str());
    std::printf("\n");
  }
  for (const std::string& warning : plan->time_extrapolation.warnings) {
    std::fprintf(stderr, "auvplan: warning: --allow-time-extrapolation: %s\n", warning.c_str());
  }
  if (args.plots) {
    if (const int status = run_plotting_tool({(out / "result.json").string(), "--out", out.string()}); status != kExitOk) {
      return status;
    }
    if (!args.quiet) {
      std::printf("figures:");
      for (const std::string& f : plan_figure_names()) std::printf(" %s", (out / f).string().c_str());
      std::printf("\n");
    }
  }
  bool any_feasible = false;
  for (const PlannedRoute& r : plan->routes) any_feasible = any_feasible || r.evaluation.feasible();
  if (!any_feasible) {
    std::fprintf(stderr, "auvplan: no feasible route was found; the archived routes violate %s (see %s)\n",
                 leading_violations(*plan).c_str(), (out / "result.json").string().c_str());
    return kExitInfeasible;
  }
  if (!flyable) {
    const char* why = args.no_certify ? "--no-certify: the route was not certified"
                                      : "no archived route is proven over its continuous curve";
    std::fprintf(stderr, "auvplan: %s; %s route-%zu by the %s rule, marked uncertified in %s and %s:\n%s", why,
                 args.allow_unproven || args.no_certify ? "handing out" : "the best candidate is",
                 plan->chosen_index + 1, std::string(route_choice_name(plan->choice.rule)).c_str(),
                 (out / "route.uncertified.gpx").string().c_str(), (out / "result.json").string().c_str(),
                 plan->choice.reason.c_str());
    if (args.no_certify || args.allow_unproven) return kExitOk;
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace auvplan::cli
