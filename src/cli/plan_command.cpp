// `auvplan plan`: plan on a scenario, print the summary table, write result.json, routes.geojson,
// route.gpx, waypoints.csv (atomically) and, with --plots, the figures.
#include "cli/plan_command.hpp"

#include <unistd.h>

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
#include "auvplan/planning/result_json.hpp"
#include "cli/commands.hpp"
#include "cli/output_directory.hpp"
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
  command.add_option("--algorithm", args.algorithm, "sboa | woa | jaya | boa | sswo | mosboa")
      ->check(CLI::IsMember({"sboa", "woa", "jaya", "boa", "sswo", "mosboa"}));
  // seed_validator: CLI11 2.1 would otherwise wrap "-1" round to 2^64 - 1 and saturate 2^64 silently.
  command.add_option("--seed", args.seed, "Random seed (results are identical for equal seeds)")
      ->check(seed_validator());
  command.add_option("--population", args.population, "Population size N")->check(CLI::Range(4, 100000));
  command.add_option("--iterations", args.iterations, "Iterations T")->check(CLI::Range(1, 10000000));
  command.add_option("--threads", args.threads, "Evaluation threads (any number gives the same result)")
      ->check(CLI::Range(1, 256));
  command.add_option("--out", args.out, "Output directory (created if needed)");
  command.add_flag("--plots", args.plots, "Also write PNG figures (needs python3 with matplotlib)");
  CLI::Option* no_certify = command.add_flag("--no-certify", args.no_certify,
                                              "Do not certify the chosen route over its continuous curve (certificate.json)");
  command.add_flag("--require-proven", args.require_proven,
                   "Exit with code 4 unless the chosen route's certificate is Proven (the files are still written)")
      ->excludes(no_certify);
  command.add_flag("--quiet", args.quiet, "No progress bar and no table");
  command.add_flag("--verbose", args.verbose, "Also print the effective options");
  command.add_option("--between-samples", args.between_samples,
                     "What the vehicle limits and seabed margin are checked on: sampled (the samples and the legs "
                     "between them, the paper's model) or curve (also the continuous B-spline between them, so that "
                     "the chosen curve can be proven); default: the scenario's route.between_samples, else sampled")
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

// Writes every output file, or none: each is first written completely under a hidden staging
// name (atomically), and only when all are staged are they renamed over the targets, so a
// failure (disk full, a directory in the way) leaves the earlier result files untouched.
Expected<void> replace_all_or_none(const std::vector<std::pair<std::filesystem::path, std::string>>& files) {
  std::vector<std::filesystem::path> staged;
  const auto remove_staged = [&staged] {
    std::error_code ignored;
    for (const std::filesystem::path& p : staged) std::filesystem::remove(p, ignored);
  };
  for (const auto& [path, content] : files) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      remove_staged();
      return fail(ErrorCode::io_write_failed, "a directory of that name is in the way", path.string());
    }
    std::string staging_name(".");
    staging_name.append(path.filename().string()).append(".staged-").append(std::to_string(::getpid()));
    const std::filesystem::path staging = path.parent_path() / staging_name;
    if (auto written = write_file_atomically(staging, content); !written) {
      remove_staged();
      return fail(ErrorCode::io_write_failed, written.error().message, path.string());
    }
    staged.push_back(staging);
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::error_code ec;
    std::filesystem::rename(staged[k], files[k].first, ec);
    if (ec) {
      remove_staged();
      return fail(ErrorCode::io_write_failed, "renaming the staged file failed: " + ec.message(),
                  files[k].first.string());
    }
  }
  return {};
}

}  // namespace

int run_plan(const PlanArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  const std::string scenario_name = args.scenario.empty() ? std::string(kDefaultScenarioName) : args.scenario;
  auto scenario = load_scenario(scenario_name);
  if (!scenario) return report(scenario.error());
  if (auto applied = apply_time_options(args.time, *scenario); !applied) return report(applied.error());
  if (!args.between_samples.empty()) scenario->route.check_curve_between_samples = args.between_samples == "curve";
  // An unusable --out is reported before the (possibly long) planning, not after it.
  const std::filesystem::path out(args.out);
  if (auto usable = prepare_output_directory(out); !usable) return report(usable.error());

  PlanRequest request;
  request.strategy = args.algorithm;
  request.optimiser.seed = args.seed;
  request.optimiser.population_size = args.population;
  request.optimiser.budget.max_iterations = args.iterations;
  request.optimiser.threads = args.threads;
  if (args.verbose) {
    std::fprintf(stderr, "scenario: %s (%s)\nalgorithm: %s\noutput directory: %s\nfigures: %s\n",
                 scenario->name.c_str(), scenario->source.c_str(), args.algorithm.c_str(), out.string().c_str(),
                 args.plots ? "yes" : "no");
    std::fprintf(stderr, "effective optimiser options:\n%s\n", request.optimiser.describe().c_str());
  }

  ProgressBar bar(!args.quiet);
  auto plan = plan_routes(*scenario, request, [&bar](const optimise::ProgressReport& r) { return bar.update(r); });
  if (!plan) return report(plan.error());

  // Provenance: hashes of the scenario file (or of the built-in's name) and of every data file.
  ResultProvenance provenance;
  provenance.command = args.command_line;
  auto hashes = scenario_input_hashes(scenario_name, *scenario);
  if (!hashes) return report(hashes.error());
  provenance.scenario_sha256 = hashes->scenario_sha256;
  provenance.data_files = hashes->data_files;

  auto json = plan_result_json(*plan, provenance);
  if (!json) return report(json.error());
  auto routes = exported_routes(*plan);
  if (!routes) return report(routes.error());
  const ExportedRoute* chosen = nullptr;
  for (const ExportedRoute& r : *routes) {
    if (r.chosen) chosen = &r;
  }
  std::vector<std::pair<std::filesystem::path, std::string>> files = {{out / "result.json", *json},
                                                                      {out / "routes.geojson", to_geojson(*routes)}};
  if (chosen != nullptr) {
    files.emplace_back(out / "route.gpx", to_gpx(*chosen, scenario->name + " " + chosen->id));
    files.emplace_back(out / "waypoints.csv", to_waypoints_csv(*chosen));
  }
  // The chosen route is certified over its whole continuous B-spline (docs/certification.md), not
  // only at its sample points; the certificate is written beside result.json.
  std::string certificate_line;
  Verdict chosen_verdict = Verdict::Unknown;  // of the chosen route's certificate (Unknown: none made)
  for (const PlannedRoute& route : plan->routes) {
    if (!route.chosen || args.no_certify || route.control_points.size() < 7) continue;
    const std::vector<Vec3> free_points(route.control_points.begin() + 3, route.control_points.end() - 3);
    const CertifyOptions certify_options = certify_options_for(plan->evaluator->options(), 0.0);
    auto certifier = Certifier::create(plan->environment, certify_options);
    if (!certifier) return report(certifier.error());
    auto certificate = certifier->certify_free_points(free_points);
    if (!certificate) return report(certificate.error());
    CertificateInputs inputs;
    inputs.route_path = (out / "result.json").string();
    inputs.route_sha256 = sha256_hex(*json);
    inputs.scenario = scenario->source;
    inputs.scenario_sha256 = provenance.scenario_sha256;
    files.emplace_back(out / "certificate.json", certificate_json(*certificate, certify_options, inputs));
    char line[256];
    std::snprintf(line, sizeof line, "certificate of the chosen route over its continuous curve: %s (%zu boxes, depth %u)\n",
                  std::string(verdict_name(certificate->overall)).c_str(), certificate->boxes,
                  certificate->max_depth_reached);
    certificate_line = line;
    chosen_verdict = certificate->overall;
    certificate_line += certificate_findings(*certificate);
    if (certificate->overall != Verdict::Proven) {
      certificate_line +=
          plan->evaluator->options().between_samples == BetweenSamples::curve
              ? "  (the plan bounded the curve between the samples too: a property the certificate does not prove "
                "is one its subdivision could not decide, or one the plan does not check, such as hazard standoff; "
                "docs/certification.md)\n"
              : "  (the plan's constraints hold on its sampled route, the legs between sample points; the curve "
                "between them is what the certificate judges: docs/certification.md, \"When a plan's curve is not "
                "proven\"; plan --between-samples curve checks the curve too)\n";
    }
  }
  if (auto written = replace_all_or_none(files); !written) return report(written.error());

  if (!args.quiet) {
    std::printf("%s", summary_table(*plan).c_str());
    if (!certificate_line.empty()) std::printf("%s", certificate_line.c_str());
    std::printf("\nwrote:");
    for (const auto& [path, content] : files) std::printf(" %s", path.string().c_str());
    std::printf("\n");
  }
  if (args.plots) {
    if (const int status = run_plotting_tool({(out / "result.json").string(), "--out", out.string()}); status != kExitOk) {
      return status;
    }
    if (!args.quiet) std::printf("figures: %s/map.png %s/route_3d.png %s/pareto.png\n", args.out.c_str(),
                                 args.out.c_str(), args.out.c_str());
  }
  bool any_feasible = false;
  for (const PlannedRoute& r : plan->routes) any_feasible = any_feasible || r.evaluation.feasible();
  if (!any_feasible) {
    std::fprintf(stderr, "auvplan: no feasible route was found (see the violations in %s)\n",
                 (out / "result.json").string().c_str());
    return kExitInfeasible;
  }
  if (args.require_proven && chosen_verdict != Verdict::Proven) {
    std::fprintf(stderr, "auvplan: --require-proven: the chosen route's certificate is %s, not proven (see %s)\n",
                 std::string(verdict_name(chosen_verdict)).c_str(), (out / "certificate.json").string().c_str());
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace auvplan::cli
