// The paper's Section 5 experiments on our maps (see include/auvplan/robustness/paper_experiment.hpp).
#include "auvplan/robustness/paper_experiment.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "auvplan/environment/scenario.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::robustness {

namespace {

using Json = nlohmann::ordered_json;

struct StrategyName {
  const char* id;
  const char* label;
};
constexpr StrategyName kInterval[] = {
    {"woa", "IMOWOA"}, {"jaya", "IMOJAYA"}, {"boa", "IMOBOA"}, {"sswo", "IMOSSWO"}, {"sboa", "IMOSBOA"}};

// The paper's Table 7 (docs/design/algorithms.md#sec-8-6; the (10 deg, 0.10) MOSBOA entry read as 21, docs/design/algorithms.md#z25).
struct PaperTable7Row {
  double theta_deg, phi_mps;
  int imosboa, mosboa;
};
constexpr PaperTable7Row kPaperTable7[] = {{5, 0.05, 0, 0},  {5, 0.10, 0, 0},  {5, 0.15, 0, 0},
                                           {10, 0.05, 0, 0}, {10, 0.10, 0, 21}, {10, 0.15, 3, 54},
                                           {20, 0.05, 5, 87}, {20, 0.10, 9, 132}, {20, 0.15, 20, 275}};


Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json interval_json(const Interval& x) { return Json::array({number_or_null(x.lo()), number_or_null(x.hi())}); }

std::string fmt(double v, int digits = 4) {
  if (std::isnan(v)) return "–";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string interval_text(const Interval& x, double scale, int digits = 4) {
  std::ostringstream o;  // (string operator+ chains trip g++ 12's -Wrestrict false positive)
  o << '[' << fmt(x.lo() / scale, digits) << ", " << fmt(x.hi() / scale, digits) << ']';
  return o.str();
}

// Median and range over seeds, "median (min–max)"; NaN entries are skipped.
struct Spread {
  double median = std::numeric_limits<double>::quiet_NaN();
  double min = median, max = median;
  std::size_t count = 0;
};
Spread spread(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  Spread s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.min = v.front();
  s.max = v.back();
  return s;
}
std::string spread_text(const std::vector<double>& v, int digits = 4) {
  const Spread s = spread(v);
  if (s.count == 0) return "–";
  if (s.count == 1) return fmt(s.median, digits);
  std::ostringstream o;
  o << fmt(s.median, digits) << " (" << fmt(s.min, digits) << "–" << fmt(s.max, digits) << ')';
  return o.str();
}
Json spread_json(const std::vector<double>& v) {
  const Spread s = spread(v);
  return Json{{"median", number_or_null(s.median)}, {"min", number_or_null(s.min)}, {"max", number_or_null(s.max)},
              {"count", s.count}};
}

std::vector<Vec3> free_points_of(const PlannedRoute& r) {
  return std::vector<Vec3>(r.control_points.begin() + 3, r.control_points.end() - 3);
}

std::size_t chosen_index(const PlanResult& p) {
  for (std::size_t k = 0; k < p.routes.size(); ++k) {
    if (p.routes[k].chosen) return k;
  }
  return 0;
}

Json route_json(const PlannedRoute& r) {
  const EvaluationResult& e = r.evaluation;
  return Json{{"chosen", r.chosen},
              {"feasible", e.feasible()},
              {"length_m", number_or_null(e.length_m.lo())},
              {"time_s", interval_json(e.time_s)},
              {"danger", interval_json(e.danger)},
              {"smoothness", e.smoothness}};
}

Json robustness_json(const RouteRobustness& r) {
  return Json{{"samples", r.samples},
              {"time_min_s", number_or_null(r.time_min_s)},
              {"time_max_s", number_or_null(r.time_max_s)},
              {"time_mean_s", number_or_null(r.time_mean_s)},
              {"time_variance_s2", number_or_null(r.time_variance_s2)},
              {"danger_min", r.danger_min},
              {"danger_max", r.danger_max},
              {"danger_mean", r.danger_mean},
              {"danger_variance", r.danger_variance},
              {"infeasible", r.infeasible},
              {"impassable", r.impassable},
              {"danger_one", r.danger_one},
              {"inside_planned_share", r.inside_share()}};
}

struct SeedRun {
  std::uint64_t seed = 0;
  std::map<std::string, PlanResult> map1, map2;  // by strategy id (map1 also has "mosboa")
  std::vector<RouteRobustness> table5, table6;
  // Table 7, row-major over (theta, phi): chosen IMOSBOA and MOSBOA routes.
  std::vector<RouteRobustness> table7_imosboa, table7_mosboa;
  std::vector<RouteRobustness> stress_imosboa, stress_mosboa;  // options.stress_levels
  std::vector<RouteRobustness> replan_imosboa;                 // options.table7_replan
};

Expected<PlanResult> plan(const Scenario& scenario, const std::string& strategy, std::uint64_t seed,
                          const PaperExperimentOptions& o) {
  PlanRequest request;
  request.strategy = strategy;
  request.optimiser.seed = seed;
  request.optimiser.population_size = o.population;
  request.optimiser.budget.max_iterations = o.iterations;
  request.optimiser.threads = o.threads;
  request.optimiser.record_history = false;
  // The paper's model and choice: limits checked on the sampled route, the smoothest archived route
  // chosen without a certificate (docs/reproduction.md, "The paper's model").
  request.certify = false;
  Scenario as_in_the_paper = scenario;
  as_in_the_paper.route.check_curve_between_samples = false;
  return plan_routes(as_in_the_paper, request);
}

Expected<RouteRobustness> assess(const PlanResult& p, std::size_t k, double phi, double theta, std::uint64_t seed,
                                 std::uint64_t route_index, const PaperExperimentOptions& o, double radius_m = -1.0) {
  MonteCarloOptions mc;
  mc.samples = o.samples;
  mc.seed = seed;
  mc.phi_mps = phi;
  mc.theta_deg = theta;
  mc.hazard_radius_m = radius_m >= 0.0 ? radius_m : o.hazard_radius_m.value_or(5000.0);  // MOSBOA's environment has radius 0: test both alike
  mc.threads = o.threads;
  mc.keep_samples = false;
  const PlannedRoute& r = p.routes[k];
  const std::vector<Vec3> free_points = free_points_of(r);
  return assess_route(*p.evaluator, free_points, r.evaluation.time_s, r.evaluation.danger, mc, route_index);
}

std::string archive_table(const PlanResult& p, bool intervals) {
  std::ostringstream md;
  md << "| Path | Length km | Time ×10³ s | Danger | Smoothness S (rad) | chosen |\n|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < p.routes.size(); ++k) {
    const EvaluationResult& e = p.routes[k].evaluation;
    // A deterministic plan's intervals are points up to rounding; but MOSBOA on an envelope
    // scenario keeps the hull over the snapshots (docs/reproduction.md 5.1): show it as an interval.
    const bool wide_time = e.time_s.hi() - e.time_s.lo() > 1e-6 * std::fabs(e.time_s.hi());
    const bool wide_danger = e.danger.hi() - e.danger.lo() > 1e-9;
    md << "| " << k + 1 << " | " << fmt(e.length_m.lo() / 1e3) << " | "
       << (intervals || wide_time ? interval_text(e.time_s, 1e3) : fmt(e.time_s.lo() / 1e3)) << " | "
       << (intervals || wide_danger ? interval_text(e.danger, 1.0) : fmt(e.danger.lo())) << " | " << fmt(e.smoothness) << " | "
       << (p.routes[k].chosen ? "yes" : "") << (e.feasible() ? "" : " infeasible") << " |\n";
  }
  return md.str();
}

std::string robustness_table(const std::vector<RouteRobustness>& rows) {
  std::ostringstream md;
  md << "| Path | T min | T max | T var | H min | H max | H var | infeasible (impassable / H=1) | inside planned |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const RouteRobustness& r = rows[k];
    md << "| " << k + 1 << " | " << fmt(r.time_min_s / 1e3) << " | " << fmt(r.time_max_s / 1e3) << " | "
       << fmt(r.time_variance_s2 / 1e6) << " | " << fmt(r.danger_min) << " | " << fmt(r.danger_max) << " | "
       << fmt(r.danger_variance) << " | " << r.infeasible << " (" << r.impassable << " / " << r.danger_one << ") | "
       << fmt(100.0 * r.inside_share(), 1) << " % |\n";
  }
  return md.str();
}

}  // namespace

Expected<void> PaperExperimentOptions::validate() const {
  if (seeds.empty()) return fail(ErrorCode::invalid_argument, "expected at least one seed", "experiment", "seeds");
  // Every limit is checked here, before the first plan, so that a bad option fails at once and not
  // after the tables before it have been computed (the optimiser and the Monte Carlo runs check the
  // same limits again, late).
  if (population < 4 || population > 100000) {
    return fail(ErrorCode::invalid_argument, "expected a population in 4 .. 100000", "experiment", "population");
  }
  if (iterations < 1 || iterations > 10000000) {
    return fail(ErrorCode::invalid_argument, "expected iterations in 1 .. 10^7", "experiment", "iterations");
  }
  if (samples < 1 || samples > MonteCarloOptions::kMaxSamples) {
    return fail(ErrorCode::invalid_argument, "expected samples in 1 .. 10^8", "experiment", "samples");
  }
  if (threads < 1 || threads > MonteCarloOptions::kMaxThreads) {
    return fail(ErrorCode::invalid_argument, "expected threads in 1 .. 256", "experiment", "threads");
  }
  if (hazard_radius_m && !(*hazard_radius_m >= 0.0 && *hazard_radius_m <= 1e6)) {
    return fail(ErrorCode::invalid_argument, "expected a tested hazard radius in 0 .. 1e6 m", "experiment",
                "hazard_radius_m");
  }
  for (const double theta : table7_theta_deg) {
    if (!(theta >= 0.0 && theta <= 180.0)) {
      return fail(ErrorCode::invalid_argument, "expected Table 7 directions in 0 .. 180 degrees", "experiment",
                  "table7_theta_deg");
    }
  }
  for (const double phi : table7_phi_mps) {
    if (!(phi >= 0.0 && std::isfinite(phi))) {
      return fail(ErrorCode::invalid_argument, "expected finite Table 7 speeds >= 0 (m/s)", "experiment",
                  "table7_phi_mps");
    }
  }
  if (table7_theta_deg.empty() || table7_phi_mps.empty()) {
    return fail(ErrorCode::invalid_argument, "expected a non-empty Table 7 grid", "experiment", "table7");
  }
  return {};
}

Expected<PaperExperimentOutput> run_paper_experiment(const PaperExperimentOptions& options,
                                                     const ExperimentProgress& progress) {
  const FpEnvironmentGuard guard;
  if (auto ok = options.validate(); !ok) return Unexpected(ok.error());
  PaperExperimentOptions o = options;
  const auto started = std::chrono::steady_clock::now();
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  auto map1 = load_scenario(o.map1);
  if (!map1) return Unexpected(map1.error());
  // Without a second map (a single real scenario), Table 3 is left out.
  const bool have_map2 = !o.map2.empty();
  auto map2 = have_map2 ? load_scenario(o.map2) : Expected<Scenario>(Scenario{});
  if (!map2) return Unexpected(map2.error());
  if (!o.hazard_radius_m) o.hazard_radius_m = map1->uncertainty.hazard_radius_m;
  const bool synthetic_maps = !map1->source.empty() && map1->source.rfind("builtin", 0) == 0;
  const double phi0 = map1->uncertainty.phi_mps, theta0 = map1->uncertainty.theta_deg;

  std::vector<SeedRun> runs;
  for (std::uint64_t seed : o.seeds) {
    SeedRun run;
    run.seed = seed;
    for (const StrategyName& s : kInterval) {
      std::ostringstream line;
      line << "seed " << seed << ": " << s.label << " on " << o.map1;
      if (have_map2) line << " and " << o.map2;
      say(line.str());
      auto p1 = plan(*map1, s.id, seed, o);
      if (!p1) return Unexpected(p1.error());
      run.map1.emplace(s.id, std::move(*p1));
      if (!have_map2) continue;
      auto p2 = plan(*map2, s.id, seed, o);
      if (!p2) return Unexpected(p2.error());
      run.map2.emplace(s.id, std::move(*p2));
    }
    say("seed " + std::to_string(seed) + ": MOSBOA");
    auto mos = plan(*map1, "mosboa", seed, o);
    if (!mos) return Unexpected(mos.error());
    run.map1.emplace("mosboa", std::move(*mos));

    // Tables 5 and 6: every archived route at the planned uncertainty; route k of both archives
    // uses the same streams (common random numbers).
    say("seed " + std::to_string(seed) + ": Monte Carlo");
    const PlanResult& imo = run.map1.at("sboa");
    const PlanResult& det = run.map1.at("mosboa");
    for (std::size_t k = 0; k < imo.routes.size(); ++k) {
      auto r = assess(imo, k, phi0, theta0, seed, k, o);
      if (!r) return Unexpected(r.error());
      run.table5.push_back(std::move(*r));
    }
    for (std::size_t k = 0; k < det.routes.size(); ++k) {
      auto r = assess(det, k, phi0, theta0, seed, k, o);
      if (!r) return Unexpected(r.error());
      run.table6.push_back(std::move(*r));
    }
    // Table 7, plan_once (docs/design/algorithms.md#sec-8-6): the chosen routes planned at the default uncertainty,
    // tested at every (theta, phi) with the same realisation streams for both.
    std::uint64_t row = 1000;
    for (double theta : o.table7_theta_deg) {
      for (double phi : o.table7_phi_mps) {
        auto a = assess(imo, chosen_index(imo), phi, theta, seed, row, o);
        if (!a) return Unexpected(a.error());
        auto b = assess(det, chosen_index(det), phi, theta, seed, row, o);
        if (!b) return Unexpected(b.error());
        run.table7_imosboa.push_back(std::move(*a));
        run.table7_mosboa.push_back(std::move(*b));
        ++row;
      }
    }
    if (o.table7_replan) {
      std::uint64_t replan_row = 2000;
      for (double theta : o.table7_theta_deg) {
        for (double phi : o.table7_phi_mps) {
          Scenario at_level = *map1;
          at_level.uncertainty.phi_mps = phi;
          at_level.uncertainty.theta_deg = theta;
          auto replanned = plan(at_level, "sboa", seed, o);
          if (!replanned) return Unexpected(replanned.error());
          // Same realisation streams as the plan_once row (stream 1000 + row).
          auto a = assess(*replanned, chosen_index(*replanned), phi, theta, seed, replan_row - 1000, o);
          if (!a) return Unexpected(a.error());
          run.replan_imosboa.push_back(std::move(*a));
          ++replan_row;
        }
      }
    }
    for (const auto& level : o.stress_levels) {
      auto a = assess(imo, chosen_index(imo), level.phi_mps, level.theta_deg, seed, row, o, level.hazard_radius_m);
      if (!a) return Unexpected(a.error());
      auto b = assess(det, chosen_index(det), level.phi_mps, level.theta_deg, seed, row, o, level.hazard_radius_m);
      if (!b) return Unexpected(b.error());
      run.stress_imosboa.push_back(std::move(*a));
      run.stress_mosboa.push_back(std::move(*b));
      ++row;
    }
    runs.push_back(std::move(run));
  }

  // ---- outputs ----
  Json root;
  root["format"] = "auvplan-paper-experiment";
  root["format_version"] = 1;
  root["mode"] = o.mode_label;
  root["settings"] = {{"seeds", o.seeds},         {"population", o.population},
                      {"iterations", o.iterations}, {"samples", o.samples},
                      {"map1", o.map1},             {"map2", o.map2},
                      {"phi_mps", phi0},            {"theta_deg", theta0},
                      {"hazard_radius_m", *o.hazard_radius_m},
                      {"monte_carlo", "per-cell independent normal draws, sigma = half-width / 3, untruncated"},
                      {"table7_mode", o.table7_replan ? "plan_once and replan" : "plan_once"}};
  std::ostringstream md;
  md << "# Paper experiments (" << o.mode_label << ")\n\n"
     << "Seeds: ";
  for (std::size_t i = 0; i < o.seeds.size(); ++i) md << (i ? ", " : "") << o.seeds[i];
  md << "; population " << o.population << ", iterations " << o.iterations << ", Monte Carlo samples " << o.samples
     << " per route; maps " << o.map1 << (have_map2 ? ", " + o.map2 : std::string(" (no second map: no Table 3)"))
     << (synthetic_maps ? " (synthetic: not the paper's data).\n" : ".\n")
     << "Entries over seeds are `median (min–max)`. Times in 10³ s, lengths in km.\n\n";

  const SeedRun& first = runs.front();
  md << "## Table 1 — IMOSBOA archive, " << o.map1 << " (seed " << first.seed << ")\n\n" << archive_table(first.map1.at("sboa"), true);
  md << "\n## Table 4 — MOSBOA archive, " << o.map1 << " (seed " << first.seed << ")\n\n"
     << archive_table(first.map1.at("mosboa"), false);

  // Tables 2 and 3: chosen route of each strategy, over seeds.
  for (int m = 0; m < (have_map2 ? 2 : 1); ++m) {
    md << "\n## Table " << (m == 0 ? 2 : 3) << " — chosen (smoothest) route of five interval strategies, "
       << (m == 0 ? o.map1 : o.map2) << ", over seeds\n\n"
       << "| Algorithm | T⁻ | T⁺ | H⁻ | H⁺ | Length km | feasible | run time s |\n|---|---|---|---|---|---|---|---|\n";
    Json table = Json::array();
    for (const StrategyName& s : kInterval) {
      std::vector<double> tlo, thi, hlo, hhi, len, feas, wall;
      Json per_seed = Json::array();
      for (const SeedRun& run : runs) {
        const PlanResult& p = (m == 0 ? run.map1 : run.map2).at(s.id);
        const PlannedRoute& r = p.routes[chosen_index(p)];
        tlo.push_back(r.evaluation.time_s.lo() / 1e3);
        thi.push_back(std::isfinite(r.evaluation.time_s.hi()) ? r.evaluation.time_s.hi() / 1e3
                                                              : std::numeric_limits<double>::quiet_NaN());
        hlo.push_back(r.evaluation.danger.lo());
        hhi.push_back(r.evaluation.danger.hi());
        len.push_back(r.evaluation.length_m.lo() / 1e3);
        feas.push_back(r.evaluation.feasible() ? 1.0 : 0.0);
        wall.push_back(p.wall_time_s);
        Json j = route_json(r);
        j["seed"] = run.seed;
        j["archive_size"] = p.routes.size();
        j["run_time_s"] = p.wall_time_s;
        per_seed.push_back(j);
      }
      double feasible_count = 0;
      for (double f : feas) feasible_count += f;
      md << "| " << s.label << " | " << spread_text(tlo) << " | " << spread_text(thi) << " | " << spread_text(hlo)
         << " | " << spread_text(hhi) << " | " << spread_text(len) << " | " << fmt(feasible_count, 0) << "/"
         << runs.size() << " | " << spread_text(wall, 2) << " |\n";
      table.push_back({{"strategy", s.label},
                       {"time_lo_ks", spread_json(tlo)},
                       {"time_hi_ks", spread_json(thi)},
                       {"danger_lo", spread_json(hlo)},
                       {"danger_hi", spread_json(hhi)},
                       {"length_km", spread_json(len)},
                       {"run_time_s", spread_json(wall)},
                       {"per_seed", per_seed}});
    }
    root[m == 0 ? "table2" : "table3"] = table;
  }

  // Tables 1 and 4 per seed in the JSON.
  for (const char* which : {"sboa", "mosboa"}) {
    Json arr = Json::array();
    for (const SeedRun& run : runs) {
      Json routes = Json::array();
      for (const PlannedRoute& r : run.map1.at(which).routes) routes.push_back(route_json(r));
      arr.push_back({{"seed", run.seed}, {"routes", routes}});
    }
    root[which[0] == 's' ? "table1" : "table4"] = arr;
  }

  // Tables 5 and 6.
  for (int t = 0; t < 2; ++t) {
    const char* name = t == 0 ? "IMOSBOA" : "MOSBOA";
    md << "\n## Table " << (t == 0 ? 5 : 6) << " — Monte Carlo robustness of the " << name
       << " archive, " << o.map1 << " (seed " << first.seed << ", " << o.samples << " realisations, phi " << phi0
       << " m/s, theta " << theta0 << "°, r " << *o.hazard_radius_m / 1e3 << " km)\n\n"
       << robustness_table(t == 0 ? first.table5 : first.table6);
    std::vector<double> total, worst_var, routes_infeasible;
    Json arr = Json::array();
    for (const SeedRun& run : runs) {
      const auto& rows = t == 0 ? run.table5 : run.table6;
      double sum = 0, var = 0, bad = 0;
      Json rj = Json::array();
      for (const RouteRobustness& r : rows) {
        sum += static_cast<double>(r.infeasible);
        bad += r.infeasible > 0 ? 1.0 : 0.0;
        var = std::max(var, std::isnan(r.time_variance_s2) ? 0.0 : r.time_variance_s2 / 1e6);
        rj.push_back(robustness_json(r));
      }
      total.push_back(sum);
      worst_var.push_back(var);
      routes_infeasible.push_back(bad);
      arr.push_back({{"seed", run.seed}, {"routes", rj}});
    }
    md << "\nOver seeds: infeasible realisations summed over the archive " << spread_text(total, 0)
       << "; archive routes with any infeasible realisation " << spread_text(routes_infeasible, 0)
       << "; largest time variance (10⁶ s²) " << spread_text(worst_var) << ".\n";
    root[t == 0 ? "table5" : "table6"] = arr;
  }

  // Table 7.
  md << "\n## Table 7 — infeasible realisations of the chosen routes (of " << o.samples
     << "), plan_once, over seeds\n\n"
     << "| θ deg | φ m/s | IMOSBOA | MOSBOA | IMOSBOA ≤ MOSBOA (seeds) | paper IMOSBOA | paper MOSBOA |\n"
        "|---|---|---|---|---|---|---|\n";
  Json t7 = Json::array();
  std::size_t claim_holds = 0, claim_cases = 0;
  std::size_t cell = 0;
  for (double theta : o.table7_theta_deg) {
    for (double phi : o.table7_phi_mps) {
      std::vector<double> a, b;
      std::size_t holds = 0;
      Json per_seed = Json::array();
      for (const SeedRun& run : runs) {
        const RouteRobustness& ra = run.table7_imosboa[cell];
        const RouteRobustness& rb = run.table7_mosboa[cell];
        a.push_back(static_cast<double>(ra.infeasible));
        b.push_back(static_cast<double>(rb.infeasible));
        if (ra.infeasible <= rb.infeasible) ++holds;
        per_seed.push_back({{"seed", run.seed}, {"imosboa", robustness_json(ra)}, {"mosboa", robustness_json(rb)}});
      }
      claim_holds += holds;
      claim_cases += runs.size();
      std::string pa = "–", pb = "–";
      for (const PaperTable7Row& p : kPaperTable7) {
        if (std::abs(p.theta_deg - theta) < 1e-9 && std::abs(p.phi_mps - phi) < 1e-9) {
          pa = std::to_string(p.imosboa);
          pb = std::to_string(p.mosboa);
        }
      }
      md << "| " << fmt(theta, 0) << " | " << fmt(phi, 2) << " | " << spread_text(a, 0) << " | " << spread_text(b, 0)
         << " | " << holds << "/" << runs.size() << " | " << pa << " | " << pb << " |\n";
      t7.push_back({{"theta_deg", theta},
                    {"phi_mps", phi},
                    {"imosboa_infeasible", spread_json(a)},
                    {"mosboa_infeasible", spread_json(b)},
                    {"claim_holds_seeds", holds},
                    {"per_seed", per_seed}});
      ++cell;
    }
  }
  md << "\nCentral claim (IMOSBOA's chosen route infeasible no more often than MOSBOA's): holds in " << claim_holds
     << " of " << claim_cases << " (uncertainty level, seed) cases.\n";
  root["table7"] = t7;
  if (o.table7_replan) {
    md << "\n## Table 7, mode replan — IMOSBOA re-planned at every (θ, φ), same realisations as above\n\n"
       << "| θ deg | φ m/s | IMOSBOA replanned | MOSBOA | replanned ≤ MOSBOA (seeds) | inside planned (median %) |\n"
          "|---|---|---|---|---|---|\n";
    Json replan = Json::array();
    std::size_t c = 0;
    for (double theta : o.table7_theta_deg) {
      for (double phi : o.table7_phi_mps) {
        std::vector<double> a, b, inside;
        std::size_t holds = 0;
        Json per_seed = Json::array();
        for (const SeedRun& run : runs) {
          const RouteRobustness& ra = run.replan_imosboa[c];
          const RouteRobustness& rb = run.table7_mosboa[c];
          a.push_back(static_cast<double>(ra.infeasible));
          b.push_back(static_cast<double>(rb.infeasible));
          inside.push_back(100.0 * ra.inside_share());
          if (ra.infeasible <= rb.infeasible) ++holds;
          per_seed.push_back({{"seed", run.seed}, {"imosboa_replanned", robustness_json(ra)}});
        }
        md << "| " << fmt(theta, 0) << " | " << fmt(phi, 2) << " | " << spread_text(a, 0) << " | " << spread_text(b, 0)
           << " | " << holds << "/" << runs.size() << " | " << spread_text(inside, 1) << " |\n";
        replan.push_back({{"theta_deg", theta},
                          {"phi_mps", phi},
                          {"imosboa_infeasible", spread_json(a)},
                          {"mosboa_infeasible", spread_json(b)},
                          {"claim_holds_seeds", holds},
                          {"per_seed", per_seed}});
        ++c;
      }
    }
    root["table7_replan"] = replan;
  }
  if (!o.stress_levels.empty()) {
    md << "\n## Table 7 supplement (not in the paper) — levels far outside the planned box, plan_once\n\n"
       << "| θ deg | φ m/s | r km | IMOSBOA | MOSBOA | IMOSBOA ≤ MOSBOA (seeds) | impassable / H=1 (IMOSBOA; MOSBOA), summed |\n"
          "|---|---|---|---|---|---|---|\n";
    Json stress = Json::array();
    for (std::size_t l = 0; l < o.stress_levels.size(); ++l) {
      const auto& level = o.stress_levels[l];
      std::vector<double> a, b;
      std::size_t holds = 0, ai = 0, ad = 0, bi = 0, bd = 0;
      Json per_seed = Json::array();
      for (const SeedRun& run : runs) {
        const RouteRobustness& ra = run.stress_imosboa[l];
        const RouteRobustness& rb = run.stress_mosboa[l];
        a.push_back(static_cast<double>(ra.infeasible));
        b.push_back(static_cast<double>(rb.infeasible));
        if (ra.infeasible <= rb.infeasible) ++holds;
        ai += ra.impassable;
        ad += ra.danger_one;
        bi += rb.impassable;
        bd += rb.danger_one;
        per_seed.push_back({{"seed", run.seed}, {"imosboa", robustness_json(ra)}, {"mosboa", robustness_json(rb)}});
      }
      md << "| " << fmt(level.theta_deg, 0) << " | " << fmt(level.phi_mps, 2) << " | " << fmt(level.hazard_radius_m / 1e3, 0)
         << " | " << spread_text(a, 0) << " | " << spread_text(b, 0) << " | " << holds << "/" << runs.size() << " | " << ai
         << " / " << ad << "; " << bi << " / " << bd << " |\n";
      stress.push_back({{"theta_deg", level.theta_deg},
                        {"phi_mps", level.phi_mps},
                        {"hazard_radius_m", level.hazard_radius_m},
                        {"imosboa_infeasible", spread_json(a)},
                        {"mosboa_infeasible", spread_json(b)},
                        {"claim_holds_seeds", holds},
                        {"per_seed", per_seed}});
    }
    root["table7_stress"] = stress;
  }
  root["claim"] = {{"holds", claim_holds}, {"cases", claim_cases}};

  PaperExperimentOutput out;
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  root["timing"] = {{"wall_time_s", out.wall_time_s}};
  md << "\nWall time: " << fmt(out.wall_time_s, 1) << " s.\n";
  out.markdown = md.str();
  out.json = root.dump(2) + "\n";
  return out;
}

}  // namespace auvplan::robustness
