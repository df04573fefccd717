#include "auvplan/planning/result_json.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "auvplan/environment/local_frame.hpp"
#include "auvplan/environment/utc_time.hpp"
#include "auvplan/output/sha256.hpp"
#include "auvplan/version.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: a non-finite bound is null with a note beside it.
Json interval_json(const Interval& x) {
  Json j;
  const std::pair<const char*, double> bounds[2] = {{"lo", x.lo()}, {"hi", x.hi()}};
  for (const auto& [name, value] : bounds) {
    if (std::isfinite(value)) {
      j[name] = value;
    } else {
      j[name] = nullptr;
      j[std::string(name) + "_note"] = std::isnan(value) ? "nan" : (value > 0 ? "+infinity" : "-infinity");
    }
  }
  return j;
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json geo_json(const GeoPoint& p) { return {{"lon_deg", p.lon_deg}, {"lat_deg", p.lat_deg}, {"depth_m", p.depth_m}}; }

// The certificate of one archived route, compactly: the overall verdict and, per property, its
// verdict, margin and unit (certificate.json holds the full record of the chosen route).
Json certificate_summary(const RouteCertificate& c) {
  Json properties = Json::object();
  for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
    const auto kind = static_cast<CertifiedProperty>(p);
    const PropertyCertificate& pc = c.properties[p];
    properties[std::string(certified_property_name(kind))] = {{"verdict", std::string(verdict_name(pc.verdict))},
                                                               {"margin", interval_json(pc.margin_m)},
                                                               {"unit", std::string(certified_property_unit(kind))}};
  }
  return {{"overall", std::string(verdict_name(c.overall))},
          {"properties", properties},
          {"min_vertical_clearance_m", interval_json(c.min_vertical_clearance_m)},
          {"boxes", c.boxes},
          {"budget_exhausted", c.budget_exhausted}};
}

std::string status_of(const PlanResult& plan, const PlannedRoute& r) {
  if (!r.certificate) return "not certified";
  if (r.certificate->overall != Verdict::Proven) return std::string(verdict_name(r.certificate->overall));
  if (r.arrival_after_data && !plan.time_extrapolation.any()) return "arrives after the current data";
  return "proven";
}

Json route_json(const PlanResult& plan, std::size_t k, const LocalFrame& frame);

// What the figures draw (tools/auvplan_plot.py): the planner's own seabed surface and current
// boxes, coarsened only where they are too large for a result file.
Json map_preview(const Environment& env, const LocalFrame& frame) {
  Json preview;
  if (env.seabed) {
    // The height field's nodes, up to 200 per side; the figure triangulates them as the planner
    // does (each cell split along the diagonal from node (i, j) to node (i+1, j+1)), so that the
    // coastline drawn is the model's. A larger field is shown every step-th node, each preview node
    // carrying the shallowest depth of the block of nodes it stands for: the figure may then show
    // land the model does not have, never hide land it has.
    const HeightField& field = *env.seabed;
    constexpr std::size_t kMaxNodesPerSide = 200;
    const std::size_t step_i = std::max<std::size_t>(1, (field.nx() + kMaxNodesPerSide - 1) / kMaxNodesPerSide);
    const std::size_t step_j = std::max<std::size_t>(1, (field.ny() + kMaxNodesPerSide - 1) / kMaxNodesPerSide);
    // The last node of each side is always kept, so the preview covers the whole field.
    auto preview_indices = [](std::size_t n, std::size_t step) {
      std::vector<std::size_t> idx;
      for (std::size_t i = 0; i < n; i += step) idx.push_back(i);
      if (!idx.empty() && idx.back() != n - 1) idx.push_back(n - 1);
      return idx;
    };
    const std::vector<std::size_t> is = preview_indices(field.nx(), step_i), js = preview_indices(field.ny(), step_j);
    Json lon = Json::array(), lat = Json::array(), depth = Json::array();
    for (std::size_t b = 0; b < js.size(); ++b) {
      const std::size_t j = js[b];
      Json lon_row = Json::array(), lat_row = Json::array(), depth_row = Json::array();
      for (std::size_t a = 0; a < is.size(); ++a) {
        const std::size_t i = is[a];
        const Vec3 node{field.origin_x_m() + static_cast<double>(i) * field.spacing_x_m(),
                        field.origin_y_m() + static_cast<double>(j) * field.spacing_y_m(), 0.0};
        const GeoPoint g = frame.to_geographic(node);
        // The block of model nodes this preview node stands for: up to the next preview node.
        const std::size_t i_end = a + 1 < is.size() ? is[a + 1] : i + 1, j_end = b + 1 < js.size() ? js[b + 1] : j + 1;
        double highest = field.node_elevation_m(i, j);
        for (std::size_t jj = j; jj < j_end; ++jj) {
          for (std::size_t ii = i; ii < i_end; ++ii) highest = std::max(highest, field.node_elevation_m(ii, jj));
        }
        lon_row.push_back(g.lon_deg);
        lat_row.push_back(g.lat_deg);
        depth_row.push_back(-highest);
      }
      lon.push_back(lon_row);
      lat.push_back(lat_row);
      depth.push_back(depth_row);
    }
    preview["seabed"] = {{"lon_deg", lon},
                         {"lat_deg", lat},
                         {"depth_m", depth},
                         {"node_step", {step_i, step_j}},
                         {"triangulation", "diagonal_i_j_to_i1_j1"}};
  }
  const CurrentGrid& grid = env.currents;
  if (grid.nx() > 0 && grid.ny() > 0 && grid.nz() > 0 && grid.nt() > 0) {
    // The level that contains the start point (or the top level).
    std::size_t level = grid.nz() - 1;
    for (std::size_t k = 0; k < grid.nz(); ++k) {
      if (env.start.z >= grid.z_edges_m[k] && env.start.z <= grid.z_edges_m[k + 1]) level = k;
    }
    const double level_depth = -0.5 * (grid.z_edges_m[level] + grid.z_edges_m[level + 1]);
    const std::size_t step_i = std::max<std::size_t>(1, (grid.nx() + 19) / 20);
    const std::size_t step_j = std::max<std::size_t>(1, (grid.ny() + 19) / 20);
    Json arrows = Json::array();
    for (std::size_t j = 0; j < grid.ny(); j += step_j) {
      for (std::size_t i = 0; i < grid.nx(); i += step_i) {
        const CurrentCell& cell = grid.cell(0, level, j, i);
        if (!cell.valid) continue;
        const Vec3 centre{0.5 * (grid.x_edges_m[i] + grid.x_edges_m[i + 1]),
                          0.5 * (grid.y_edges_m[j] + grid.y_edges_m[j + 1]), 0.0};
        const GeoPoint g = frame.to_geographic(centre);
        // The box as well as its nominal vector: over a reversing tide (envelope mode) the centre
        // of the box is a direction that never occurs, so the figure draws the box.
        arrows.push_back({{"lon_deg", g.lon_deg},
                          {"lat_deg", g.lat_deg},
                          {"east_mps", cell.east_mps},
                          {"north_mps", cell.north_mps},
                          {"speed_mps", interval_json(cell.speed_mps)},
                          {"direction_rad", interval_json(cell.direction_rad)}});
      }
    }
    preview["currents"] = {{"depth_m", level_depth}, {"arrows", arrows}};
  }
  return preview;
}

}  // namespace

Expected<std::vector<ExportedRoute>> exported_routes(const PlanResult& plan) {
  auto frame = LocalFrame::create(plan.environment->frame.origin_lon_deg, plan.environment->frame.origin_lat_deg);
  if (!frame) return Unexpected(frame.error());
  std::vector<ExportedRoute> routes;
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const PlannedRoute& r = plan.routes[k];
    ExportedRoute e;
    e.id = "route-" + std::to_string(k + 1);
    e.chosen = r.chosen;
    for (const Vec3& p : r.samples) {
      const GeoPoint g = frame->to_geographic(p);
      e.waypoints.push_back({g.lon_deg, g.lat_deg, g.depth_m});
    }
    const EvaluationResult& ev = r.evaluation;
    e.numbers = {{"time_lo_s", ev.time_s.lo()},   {"time_hi_s", ev.time_s.hi()}, {"danger_lo", ev.danger.lo()},
                 {"danger_hi", ev.danger.hi()},   {"length_m", ev.length_m.hi()}, {"smoothness", ev.smoothness},
                 {"min_clearance_lo_m", ev.min_clearance_m.lo()}};
    e.texts = {{"feasibility", ev.feasible() ? "feasible" : "infeasible"}};
    const bool flyable = r.certificate && r.certificate->overall == Verdict::Proven &&
                         !(r.arrival_after_data && !plan.time_extrapolation.any());
    e.texts.emplace_back("certificate", status_of(plan, r));
    e.texts.emplace_back("status", flyable ? "certified" : "uncertified");
    if (r.certificate) {
      const RouteCertificate& c = *r.certificate;
      e.numbers.insert(e.numbers.end(), {{"curve_time_lo_s", c.time_s.lo()},
                                         {"curve_time_hi_s", c.time_s.hi()},
                                         {"curve_danger_lo", c.danger.lo()},
                                         {"curve_danger_hi", c.danger.hi()}});
      for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
        const std::string name(certified_property_name(static_cast<CertifiedProperty>(p)));
        e.texts.emplace_back(name, std::string(verdict_name(c.properties[p].verdict)));
        e.numbers.emplace_back(name + "_margin_lo", c.properties[p].margin_m.lo());
        e.numbers.emplace_back(name + "_margin_hi", c.properties[p].margin_m.hi());
      }
    }
    routes.push_back(std::move(e));
  }
  return routes;
}

Expected<std::string> plan_result_json(const PlanResult& plan, const ResultProvenance& provenance) {
  const FpEnvironmentGuard guard;
  const Environment& env = *plan.environment;
  auto frame = LocalFrame::create(env.frame.origin_lon_deg, env.frame.origin_lat_deg);
  if (!frame) return Unexpected(frame.error());
  const Scenario& sc = plan.scenario;
  const optimise::OptimiserResult& opt = plan.optimiser;

  Json root;
  root["format"] = "auvplan-result";
  root["format_version"] = 1;
  Json prov;
  prov["auvplan_version"] = version_string();
  prov["git_revision"] = git_revision();
  prov["command"] = provenance.command;
  prov["seed"] = opt.seed;
  prov["strategy"] = plan.strategy;
  prov["scenario"] = {{"name", sc.name}, {"source", sc.source}, {"sha256", provenance.scenario_sha256}};
  Json files = Json::array();
  for (const auto& [path, hash] : provenance.data_files) files.push_back({{"path", path}, {"sha256", hash}});
  prov["data_files"] = files;
  root["provenance"] = prov;

  Json options;
  options["optimiser"] = opt.options.describe();
  options["strategy_options"] = opt.strategy_options;
  const EvaluatorOptions& eo = plan.evaluator->options();
  options["evaluator"] = {{"free_control_points", eo.route.free_points},
                          {"samples", eo.route.samples},
                          {"clearance_margin_m", eo.clearance_margin_m},
                          {"max_operating_depth_m", eo.max_operating_depth_m},
                          {"min_depth_m", eo.min_depth_m},
                          {"max_pitch_deg", eo.max_pitch_deg},
                          {"min_turning_radius_m", eo.min_turning_radius_m},
                          {"w1", eo.w1},
                          {"w2", eo.w2},
                          {"between_samples", eo.between_samples == BetweenSamples::curve ? "curve" : "sampled"}};
  root["options"] = options;

  Json scenario;
  scenario["name"] = sc.name;
  scenario["description"] = sc.description;
  scenario["region"] = {{"lon_min_deg", sc.region.lon_min_deg}, {"lon_max_deg", sc.region.lon_max_deg},
                        {"lat_min_deg", sc.region.lat_min_deg}, {"lat_max_deg", sc.region.lat_max_deg},
                        {"depth_min_m", sc.depth_min_m},       {"depth_max_m", sc.depth_max_m}};
  scenario["start"] = geo_json(frame->to_geographic(env.start));
  scenario["end"] = geo_json(frame->to_geographic(env.end));
  scenario["auv_speed_mps"] = env.auv_speed_mps;
  scenario["uncertainty"] = {{"enabled", sc.uncertainty.enabled},
                             {"phi_mps", sc.uncertainty.phi_mps},
                             {"theta_deg", sc.uncertainty.theta_deg},
                             {"hazard_radius_m", sc.uncertainty.hazard_radius_m}};
  Json hazards = Json::array();
  for (const Hazard& h : env.hazards) {
    const GeoPoint g = frame->to_geographic(h.centre);
    hazards.push_back({{"name", h.name},
                       {"lon_deg", g.lon_deg},
                       {"lat_deg", g.lat_deg},
                       {"depth_m", g.depth_m},
                       {"uncertainty_radius_m", h.uncertainty_radius_m},
                       {"l_min_m", h.l_min_m},
                       {"l_max_m", h.l_max_m}});
  }
  scenario["hazards"] = hazards;
  // The current model over time (docs/evaluator.md#time-varying-currents), so that evaluate and robustness can rebuild it.
  {
    const CurrentGrid& grid = env.currents;
    const char* mode = sc.currents.kind == CurrentSourceKind::builtin       ? "steady"
                       : sc.currents.time_mode == CurrentTimeMode::varying  ? "varying"
                       : sc.currents.time_mode == CurrentTimeMode::envelope ? "envelope"
                                                                            : "index";
    scenario["currents"] = {{"time_mode", mode},
                            {"snapshots", grid.nt()},
                            {"first_time_utc", format_utc_time(grid.times_s.front())},
                            {"last_time_utc", format_utc_time(grid.times_s.back())}};
  }
  scenario["frame"] = {{"origin_lon_deg", env.frame.origin_lon_deg},
                       {"origin_lat_deg", env.frame.origin_lat_deg},
                       {"method", env.frame.method},
                       {"max_distance_distortion", env.frame.max_distance_distortion}};
  root["scenario"] = scenario;

  Json routes = Json::array();
  for (std::size_t k = 0; k < plan.routes.size(); ++k) routes.push_back(route_json(plan, k, *frame));
  root["routes"] = routes;
  // The route handed out: "chosen_route" names it only when it is flyable (its certificate proven)
  // or the user allowed an unproven one; "candidate_route" always names the route the route files
  // describe, and "choice" says how it was chosen and, when it is not proven, why.
  const std::string candidate = plan.routes.empty() ? std::string() : "route-" + std::to_string(plan.chosen_index + 1);
  const bool hand_out = plan.choice.certified || provenance.allow_unproven;
  root["chosen_route"] = plan.routes.empty() || !hand_out ? Json(nullptr) : Json(candidate);
  root["candidate_route"] = plan.routes.empty() ? Json(nullptr) : Json(candidate);
  {
    Json reasons = Json::array();
    std::size_t from = 0;
    const std::string& why = plan.choice.reason;
    while (from < why.size()) {
      const std::size_t to = why.find('\n', from);
      const std::string line = why.substr(from, to == std::string::npos ? std::string::npos : to - from);
      const std::size_t text = line.find_first_not_of(' ');
      if (text != std::string::npos) reasons.push_back(line.substr(text));
      if (to == std::string::npos) break;
      from = to + 1;
    }
    root["choice"] = {{"rule", std::string(route_choice_name(plan.choice.rule))},
                      {"among", "routes whose certificate over the continuous curve is proven"},
                      {"certified", plan.choice.certified},
                      {"unproven_allowed", provenance.allow_unproven},
                      {"status", plan.choice.certified ? "flyable: the chosen route's certificate is proven"
                                 : provenance.allow_unproven
                                     ? "uncertified: no archived route is proven; --allow-unproven handed out the "
                                       "rule's choice among the feasible routes, which must not be flown as it is"
                                     : "uncertified: no archived route is proven; candidate_route is the best "
                                       "candidate, which must not be flown as it is"},
                      {"reasons", reasons}};
  }
  root["time_extrapolation"] = {{"allowed", provenance.allow_time_extrapolation},
                                {"warnings", plan.time_extrapolation.warnings}};

  Json history = Json::array();
  for (const optimise::ConvergenceRecord& c : opt.history) {
    history.push_back({{"iteration", c.iteration},
                       {"evaluations", c.evaluations},
                       {"archive_size", c.archive_size},
                       {"feasible_in_population", c.feasible_in_population},
                       {"hypervolume", number_or_null(c.hypervolume)}});
  }
  root["convergence"] = {{"iterations", opt.iterations},
                         {"evaluations", opt.evaluations},
                         {"hypervolume_reference", opt.hypervolume_reference},
                         {"history", history}};
  root["map_preview"] = map_preview(env, *frame);
  Json credits = Json::array();
  if (provenance.data_files.empty()) {
    credits.push_back("auvplan built-in synthetic scenario: no external data");
  } else {
    // Real scenarios carry their credit line in the description ("... Credits: <who>."), as
    // data/scenarios/*.json do; the full list is in docs/data.md.
    const std::size_t at = sc.description.find("Credits:");
    if (at != std::string::npos) credits.push_back(sc.description.substr(at));
    credits.push_back(std::to_string(provenance.data_files.size()) +
                      " data files (provenance.data_files in result.json); credit lines: docs/data.md");
  }
  root["credits"] = credits;
  Json written = Json::array();
  for (const auto& [name, hash] : provenance.files) written.push_back({{"name", name}, {"sha256", hash}});
  root["run_id"] = provenance.run_id;
  root["files"] = written;
  root["figures"] = provenance.figures;
  root["timing"] = {{"wall_time_s", plan.wall_time_s}};
  return root.dump(2) + "\n";
}

std::string run_identifier(const std::string& routes_geojson, const ResultProvenance& provenance) {
  return sha256_hex(routes_geojson + "\n" + provenance.command + "\n" + provenance.scenario_sha256);
}

Expected<std::string> route_entry_json(const PlanResult& plan, std::size_t k) {
  if (k >= plan.routes.size()) {
    return fail(ErrorCode::invalid_argument, "no such archived route", "route_entry_json", "k");
  }
  const FpEnvironmentGuard guard;
  auto frame = LocalFrame::create(plan.environment->frame.origin_lon_deg, plan.environment->frame.origin_lat_deg);
  if (!frame) return Unexpected(frame.error());
  return route_json(plan, k, *frame).dump(2);
}

namespace {

Json route_json(const PlanResult& plan, std::size_t k, const LocalFrame& frame) {
  const PlannedRoute& r = plan.routes[k];
  const EvaluationResult& ev = r.evaluation;
  Json route;
  route["id"] = "route-" + std::to_string(k + 1);
  route["chosen"] = r.chosen;
  route["feasible"] = ev.feasible();
  route["certificate_status"] = status_of(plan, r);
  // The sampled model's objectives (what the optimiser compared), then the continuous curve's.
  route["time_s"] = interval_json(ev.time_s);
  // Departure and arrival (ISO 8601 UTC; docs/result.md): the arrival window is departure + [T-, T+].
  {
    const double arrive_lo = round_down(r.departure_s + ev.time_s.lo());
    const double arrive_hi = round_up(r.departure_s + ev.time_s.hi());
    route["departure"] = {{"time_utc", format_utc_time(r.departure_s)},
                          {"time_s", r.departure_s},
                          {"chosen_by_optimiser", plan.evaluator && plan.evaluator->departure_is_decision()}};
    route["arrival_utc"] = {format_utc_time(arrive_lo), std::isfinite(ev.time_s.hi()) ? Json(format_utc_time(arrive_hi))
                                                                                        : Json(nullptr)};
  }
  route["danger"] = interval_json(ev.danger);
  route["length_m"] = interval_json(ev.length_m);
  route["min_clearance_m"] = interval_json(ev.min_clearance_m);
  if (r.certificate) {
    const RouteCertificate& c = *r.certificate;
    const double arrive_lo = round_down(r.departure_s + c.time_s.lo());
    const double arrive_hi = round_up(r.departure_s + c.time_s.hi());
    route["curve"] = {{"time_s", interval_json(c.time_s)},
                      {"danger", interval_json(c.danger)},
                      {"length_m", interval_json(c.length_m)},
                      {"arrival_utc", {format_utc_time(arrive_lo), std::isfinite(c.time_s.hi())
                                                                         ? Json(format_utc_time(arrive_hi))
                                                                         : Json(nullptr)}}};
    route["certificate"] = certificate_summary(c);
  } else {
    route["curve"] = nullptr;
    route["certificate"] = nullptr;
  }
  route["arrival_after_data"] = r.arrival_after_data;
  route["smoothness"] = {{"p1_rad", ev.p1_rad}, {"p2_rad", ev.p2_rad}, {"s", ev.smoothness}};
  route["constraint_violation"] = number_or_null(ev.constraint_violation);
  Json violations = Json::array();
  const std::size_t recorded = std::min(ev.violations.size(), ev.violation_count);
  for (std::size_t v = 0; v < recorded; ++v) {
    violations.push_back({{"constraint", std::string(constraint_name(ev.violations[v].kind))},
                          {"leg", ev.violations[v].leg},
                          {"amount", number_or_null(ev.violations[v].amount)}});
  }
  route["violations"] = violations;
  route["violation_count"] = ev.violation_count;
  Json control = Json::array();
  for (const Vec3& p : r.control_points) control.push_back(geo_json(frame.to_geographic(p)));
  route["control_points"] = control;
  // Everything an independent checker needs to rebuild the curve: the polygon above, in the local
  // frame too (scenario.frame), and the clamped knot vector (docs/evaluator.md, "Route").
  Json local = Json::array();
  for (const Vec3& p : r.control_points) local.push_back({p.x, p.y, p.z});
  route["control_points_local_m"] = local;
  route["knots"] = r.knots;
  route["degree"] = 3;
  Json waypoints = Json::array();
  for (const Vec3& p : r.samples) waypoints.push_back(geo_json(frame.to_geographic(p)));
  route["waypoints"] = waypoints;
  return route;
}

}  // namespace

}  // namespace auvplan
