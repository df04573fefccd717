// Five strategies (and MOSBOA) on one scenario (see include/auvplan/robustness/strategy_comparison.hpp).
#include "auvplan/robustness/strategy_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "auvplan/planning/planner.hpp"
#include "auvplan/robustness/monte_carlo.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::robustness {

namespace {

using Json = nlohmann::ordered_json;

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string fmt(double v, int digits) {
  if (std::isnan(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string median_range(std::vector<double> v, int digits) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return "–";
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double med = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  if (n == 1) return fmt(med, digits);
  std::ostringstream o;  // (string operator+ chains trip g++ 12's -Wrestrict false positive)
  o << fmt(med, digits) << " (" << fmt(v.front(), digits) << "–" << fmt(v.back(), digits) << ')';
  return o.str();
}

}  // namespace

Expected<ComparisonOutput> compare_strategies(const Scenario& scenario, const ComparisonOptions& o) {
  const FpEnvironmentGuard guard;
  if (o.strategies.empty() || o.seeds.empty()) {
    return fail(ErrorCode::invalid_argument, "expected at least one strategy and one seed", "compare", "strategies");
  }
  Json rows = Json::array();
  std::ostringstream md;
  md << "# Strategies on " << scenario.name << "\n\nSeeds " << o.seeds.size() << ", N " << o.population << ", T "
     << o.iterations << ", " << o.samples << " realisations per chosen route (phi " << scenario.uncertainty.phi_mps
     << " m/s, theta " << scenario.uncertainty.theta_deg << "°, r " << scenario.uncertainty.hazard_radius_m / 1e3
     << " km). Entries: median (min–max) over seeds.\n\n"
     << "| Strategy | T⁻ ks | T⁺ ks | H⁻ | H⁺ | Length km | feasible | MC infeasible | MC mean T ks | run s |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& strategy : o.strategies) {
    std::vector<double> tlo, thi, hlo, hhi, len, inf, mean_t, wall;
    std::size_t feasible = 0;
    Json per_seed = Json::array();
    for (std::uint64_t seed : o.seeds) {
      PlanRequest request;
      request.strategy = strategy;
      request.optimiser.seed = seed;
      request.optimiser.population_size = o.population;
      request.optimiser.budget.max_iterations = o.iterations;
      request.optimiser.threads = o.threads;
      request.optimiser.record_history = false;
      auto p = plan_routes(scenario, request);
      if (!p) return Unexpected(p.error());
      std::size_t k = 0;
      for (std::size_t i = 0; i < p->routes.size(); ++i) {
        if (p->routes[i].chosen) k = i;
      }
      if (p->routes.empty()) return fail(ErrorCode::internal, "empty archive", "compare", strategy);
      const PlannedRoute& r = p->routes[k];
      const EvaluationResult& e = r.evaluation;
      tlo.push_back(e.time_s.lo() / 1e3);
      thi.push_back(e.time_s.hi() / 1e3);
      hlo.push_back(e.danger.lo());
      hhi.push_back(e.danger.hi());
      len.push_back(e.length_m.lo() / 1e3);
      wall.push_back(p->wall_time_s);
      if (e.feasible()) ++feasible;
      Json j{{"seed", seed},
             {"time_s", {number_or_null(e.time_s.lo()), number_or_null(e.time_s.hi())}},
             {"danger", {e.danger.lo(), e.danger.hi()}},
             {"length_m", e.length_m.lo()},
             {"smoothness", e.smoothness},
             {"feasible", e.feasible()},
             {"run_time_s", p->wall_time_s}};
      if (o.samples > 0) {
        MonteCarloOptions mc;
        mc.samples = o.samples;
        mc.seed = seed;
        mc.phi_mps = scenario.uncertainty.phi_mps;
        mc.theta_deg = scenario.uncertainty.theta_deg;
        mc.hazard_radius_m = scenario.uncertainty.hazard_radius_m;
        mc.threads = o.threads;
        mc.keep_samples = false;
        const std::vector<Vec3> fp(r.control_points.begin() + 3, r.control_points.end() - 3);
        auto rob = assess_route(*p->evaluator, fp, e.time_s, e.danger, mc, 0);
        if (!rob) return Unexpected(rob.error());
        inf.push_back(static_cast<double>(rob->infeasible));
        mean_t.push_back(rob->time_mean_s / 1e3);
        j["monte_carlo"] = {{"infeasible", rob->infeasible},
                            {"impassable", rob->impassable},
                            {"danger_one", rob->danger_one},
                            {"time_mean_s", number_or_null(rob->time_mean_s)},
                            {"time_variance_s2", number_or_null(rob->time_variance_s2)},
                            {"inside_planned_share", rob->inside_share()}};
      }
      per_seed.push_back(j);
    }
    md << "| " << strategy << " | " << median_range(tlo, 2) << " | " << median_range(thi, 2) << " | "
       << median_range(hlo, 3) << " | " << median_range(hhi, 3) << " | " << median_range(len, 1) << " | " << feasible
       << "/" << o.seeds.size() << " | " << median_range(inf, 0) << " | " << median_range(mean_t, 2) << " | "
       << median_range(wall, 2) << " |\n";
    rows.push_back({{"strategy", strategy}, {"per_seed", per_seed}});
  }
  Json root{{"format", "auvplan-comparison"},
            {"format_version", 1},
            {"scenario", scenario.name},
            {"settings",
             {{"seeds", o.seeds}, {"population", o.population}, {"iterations", o.iterations}, {"samples", o.samples}}},
            {"strategies", rows}};
  return ComparisonOutput{md.str(), root.dump(2) + "\n"};
}

}  // namespace auvplan::robustness
