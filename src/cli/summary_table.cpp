#include "cli/summary_table.hpp"

#include <cmath>
#include <cstdio>

#include "auvplan/environment/utc_time.hpp"

namespace auvplan::cli {

namespace {
std::string bound(double v, const char* format) {
  if (std::isinf(v)) return v > 0 ? "+inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}
}  // namespace

std::string summary_table(const PlanResult& plan) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "\n%s: %s, seed %llu, %zu iterations, %zu evaluations, %.2f s\n",
                plan.scenario.name.c_str(), plan.strategy.c_str(),
                static_cast<unsigned long long>(plan.optimiser.seed), plan.optimiser.iterations,
                plan.optimiser.evaluations, plan.wall_time_s);
  out += line;
  std::snprintf(line, sizeof line, "  %-9s %11s  %-23s  %-17s  %10s  %s\n", "route", "length km", "time 10^3 s",
                "danger", "smoothness", "feasibility");
  out += line;
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const PlannedRoute& r = plan.routes[k];
    const EvaluationResult& e = r.evaluation;
    // snprintf rather than string concatenation: GCC 12 reports a false -Wrestrict on the latter.
    char time[64];
    char danger[64];
    char feasibility[128];
    std::snprintf(time, sizeof time, "[%s, %s]", bound(e.time_s.lo() / 1e3, "%.4f").c_str(),
                  bound(e.time_s.hi() / 1e3, "%.4f").c_str());
    std::snprintf(danger, sizeof danger, "[%s, %s]", bound(e.danger.lo(), "%.4f").c_str(),
                  bound(e.danger.hi(), "%.4f").c_str());
    if (!e.feasible() && !e.violations.empty()) {
      std::snprintf(feasibility, sizeof feasibility, "infeasible (%s, %zu violations)",
                    std::string(constraint_name(e.violations.front().kind)).c_str(), e.violation_count);
    } else {
      std::snprintf(feasibility, sizeof feasibility, "%s", e.feasible() ? "feasible" : "infeasible");
    }
    std::snprintf(line, sizeof line, "%c route-%-3zu %11.3f  %-23s  %-17s  %10.4f  %s\n", r.chosen ? '*' : ' ', k + 1,
                  e.length_m.hi() / 1e3, time, danger, e.smoothness, feasibility);
    out += line;
  }
  out += "  (* = chosen: the smoothest archived route; every interval is a proven enclosure)\n";
  // Time-varying currents and departure windows (docs/evaluator.md#time-varying-currents): when each route leaves.
  if (plan.evaluator &&
      (plan.evaluator->departure_is_decision() || plan.evaluator->currents().time_varying())) {
    for (std::size_t k = 0; k < plan.routes.size(); ++k) {
      std::snprintf(line, sizeof line, "  route-%-3zu departs %s%s\n", k + 1,
                    format_utc_time(plan.routes[k].departure_s).c_str(),
                    plan.evaluator->departure_is_decision() ? " (chosen in the departure window)" : "");
      out += line;
    }
  }
  return out;
}

}  // namespace auvplan::cli
