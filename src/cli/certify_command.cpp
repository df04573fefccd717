// `auvplan certify ROUTE.json [SCENARIO] [--hull-radius M] [--out DIR]`: certifies the route's
// whole continuous B-spline (docs/certification.md) and writes DIR/certificate.json atomically
// (DIR defaults to the current directory, not to the folder of ROUTE.json: a plan's folder holds the
// plan's own certificate.json, which certifying another route there would replace).
// Exit code 0 when every property is Proven, 4 (kExitInfeasible) when one is Refuted or Unknown.
#include "cli/certify_command.hpp"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "auvplan/certification/certificate_findings.hpp"
#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/output/atomic_file.hpp"
#include "auvplan/output/sha256.hpp"
#include "cli/commands.hpp"
#include "cli/number_option.hpp"
#include "cli/output_directory.hpp"
#include "cli/route_file.hpp"
#include "cli/scenario_inputs.hpp"

namespace auvplan::cli {

void add_certify_options(CLI::App& command, CertifyArguments& args) {
  command.add_option("route", args.route, "Route JSON, or a result.json written by auvplan plan")
      ->required()
      ->check(reject_empty_input);
  command.add_option("scenario", args.scenario, "Scenario file or built-in name (default: a result.json's own scenario, else paper-map1)")
      ->check(reject_empty_input);
  command.add_option("--route", args.route_id, "With a result.json: the route id (default: the chosen one)");
  // Within the input domain (|x| <= 1e7 m); not CLI::NonNegativeNumber, whose message printed
  // DBL_MAX in full, nor CLI::Range, which prints its bounds with six decimals.
  command.add_option("--hull-radius", args.hull_radius_m, "Hull radius (m) for the Euclidean seabed clearance, 0 .. 1e7")
      ->check(plain_range(0.0, 1e7, "m"));
  command.add_option("--out", args.out_dir, "Directory for certificate.json (default: .)")
      ->check(reject_empty_path);
  command.add_option("--max-depth", args.max_depth, "Maximum subdivision depth per span (<= 20)")
      ->check(CLI::Range(0u, 20u));
  // A range with a readable upper end: CLI::PositiveNumber printed DBL_MAX in full and a range up to
  // SIZE_MAX printed "[1 - 18446744073709551615]". 2^30 boxes are far more than any curve needs.
  command.add_option("--max-boxes", args.max_boxes, "Budget of sub-span boxes over the whole route, 1 .. 2^30 (default: 65536)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 30, "1 .. 2^30"));
}

int run_certify(const CertifyArguments& args) {
  if (auto ready = kernel_ready(); !ready) return report(ready.error());
  auto free_geo = read_route_free_points(args.route, args.route_id);
  if (!free_geo) return report(free_geo.error());
  // A result.json is certified on the scenario it was planned on unless another is named (it was
  // certified on paper-map1 whatever it recorded: a route of another map failed with a message
  // about a B-spline's control points, or, when near enough, got a certificate on the wrong map).
  const auto planned_on = planned_scenario_of(result_document(args.route), args.route);
  if (!planned_on) return report(planned_on.error());
  const std::string& planned_scenario = *planned_on;
  std::string scenario_name = args.scenario;
  if (scenario_name.empty()) scenario_name = planned_scenario.empty() ? std::string(kDefaultScenarioName) : planned_scenario;
  // The result's own scenario is found again and must be the one it was planned with.
  auto scenario = load_route_scenario(scenario_name, args.scenario.empty() && !planned_scenario.empty(), args.route);
  if (!scenario) return report(scenario.error());
  scenario->route.free_control_points = free_geo->size();
  auto environment = build_environment(*scenario);
  if (!environment) return report(environment.error());
  auto shared = std::make_shared<const Environment>(std::move(*environment));
  CertifyOptions options = certify_options_for(evaluator_options_for(*scenario), args.hull_radius_m);
  options.max_subdivision_depth = args.max_depth;
  options.min_subdivision_depth = std::min(options.min_subdivision_depth, args.max_depth);
  options.max_boxes = args.max_boxes;
  auto certifier = Certifier::create(shared, options);
  if (!certifier) return report(certifier.error());
  auto frame = LocalFrame::create(shared->frame.origin_lon_deg, shared->frame.origin_lat_deg);
  if (!frame) return report(frame.error());
  auto in_frame = route_in_frame(*free_geo, *frame, args.route, scenario_name, planned_scenario);
  if (!in_frame) return report(in_frame.error());
  const std::vector<Vec3>& free_local = *in_frame;
  // Every input is read and valid: an unusable --out is reported now, before the certification,
  // not after it (and a bad input creates no directory).
  const std::filesystem::path out_dir(args.out_dir);
  if (auto usable = prepare_output_directory(out_dir); !usable) return report(usable.error());
  auto cert = certifier->certify_free_points(free_local);
  if (!cert) return report(cert.error());

  CertificateInputs inputs;
  inputs.route_path = args.route;
  auto route_hash = sha256_file_hex(args.route);
  if (!route_hash) return report(route_hash.error());
  inputs.route_sha256 = *route_hash;
  inputs.scenario = scenario_name;
  auto scenario_hash = std::filesystem::exists(scenario_name) ? sha256_file_hex(scenario_name)
                                                              : Expected<std::string>(sha256_hex(scenario_name));
  if (!scenario_hash) return report(scenario_hash.error());
  inputs.scenario_sha256 = *scenario_hash;

  const std::filesystem::path out = out_dir / "certificate.json";
  if (auto ok = write_file_atomically(out, certificate_json(*cert, options, inputs)); !ok) return report(ok.error());

  std::printf("certificate of %s on %s: %s\n", args.route.c_str(), scenario->name.c_str(),
              std::string(verdict_name(cert->overall)).c_str());
  for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
    const auto kind = static_cast<CertifiedProperty>(p);
    const PropertyCertificate& pc = cert->properties[p];
    std::printf("  %-18s %-8s margin [%.6g, %.6g] %s\n", std::string(certified_property_name(kind)).c_str(),
                std::string(verdict_name(pc.verdict)).c_str(), pc.margin_m.lo(), pc.margin_m.hi(),
                std::string(certified_property_unit(kind)).c_str());
  }
  std::printf("%s", certificate_findings(*cert).c_str());
  std::printf("  time (s) [%.6g, %.6g]  danger [%.6g, %.6g]  boxes %zu  depth %u\n", cert->time_s.lo(),
              cert->time_s.hi(), cert->danger.lo(), cert->danger.hi(), cert->boxes, cert->max_depth_reached);
  std::printf("  wrote %s\n", out.string().c_str());
  return cert->overall == Verdict::Proven ? kExitOk : kExitInfeasible;
}

}  // namespace auvplan::cli
