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
  char line[640];
  std::snprintf(line, sizeof line, "\n%s: %s, seed %llu, %zu iterations, %zu evaluations, %.2f s\n",
                plan.scenario.name.c_str(), plan.strategy.c_str(),
                static_cast<unsigned long long>(plan.optimiser.seed), plan.optimiser.iterations,
                plan.optimiser.evaluations, plan.wall_time_s);
  out += line;
  // Two enclosures per objective, each labelled: the continuous curve's (the certificate's, what the
  // vehicle flies) and the sampled model's (what the optimiser compared).
  std::snprintf(line, sizeof line, "  %-9s %9s  %-19s  %-17s  %-19s  %-17s  %7s  %-28s  %s\n", "route", "length km",
                "curve time 10^3 s", "curve danger", "sampled time 10^3 s", "sampled danger", "smooth", "sampled model",
                "certificate");
  out += line;
  for (std::size_t k = 0; k < plan.routes.size(); ++k) {
    const PlannedRoute& r = plan.routes[k];
    const EvaluationResult& e = r.evaluation;
    // snprintf rather than string concatenation: GCC 12 reports a false -Wrestrict on the latter.
    char time[64], danger[64], curve_time[64], curve_danger[64], feasibility[128], verdict[64];
    std::snprintf(time, sizeof time, "[%s, %s]", bound(e.time_s.lo() / 1e3, "%.3f").c_str(),
                  bound(e.time_s.hi() / 1e3, "%.3f").c_str());
    std::snprintf(danger, sizeof danger, "[%s, %s]", bound(e.danger.lo(), "%.4f").c_str(),
                  bound(e.danger.hi(), "%.4f").c_str());
    if (r.certificate) {
      std::snprintf(curve_time, sizeof curve_time, "[%s, %s]", bound(r.certificate->time_s.lo() / 1e3, "%.3f").c_str(),
                    bound(r.certificate->time_s.hi() / 1e3, "%.3f").c_str());
      std::snprintf(curve_danger, sizeof curve_danger, "[%s, %s]", bound(r.certificate->danger.lo(), "%.4f").c_str(),
                    bound(r.certificate->danger.hi(), "%.4f").c_str());
      std::snprintf(verdict, sizeof verdict, "%s%s", std::string(verdict_name(r.certificate->overall)).c_str(),
                    r.arrival_after_data ? " (arrives after the data)" : "");
    } else {
      std::snprintf(curve_time, sizeof curve_time, "-");
      std::snprintf(curve_danger, sizeof curve_danger, "-");
      std::snprintf(verdict, sizeof verdict, "not certified");
    }
    if (!e.feasible() && !e.violations.empty()) {
      std::snprintf(feasibility, sizeof feasibility, "infeasible (%s, %zu)",
                    std::string(constraint_name(e.violations.front().kind)).c_str(), e.violation_count);
    } else {
      std::snprintf(feasibility, sizeof feasibility, "%s", e.feasible() ? "feasible" : "infeasible");
    }
    std::snprintf(line, sizeof line, "%c route-%-3zu %9.3f  %-19s  %-17s  %-19s  %-17s  %7.4f  %-28s  %s\n",
                  r.chosen ? '*' : ' ', k + 1, e.length_m.hi() / 1e3, curve_time, curve_danger, time, danger,
                  e.smoothness, feasibility, verdict);
    out += line;
  }
  const std::string rule(route_choice_name(plan.choice.rule));
  if (plan.choice.certified) {
    out += "  (* = chosen: the " + rule +
           " route among those whose certificate over the continuous curve is proven; every interval is a proven "
           "enclosure)\n";
  } else {
    out += "  (* = the best candidate by the " + rule +
           " rule: NO archived route is proven, so it is marked uncertified; every interval is a proven enclosure)\n";
  }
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
