// Shared harness of the evaluator's enclosure property (docs/evaluator.md#enclosure-property): for random (route, realisation)
// pairs the realised time and danger lie inside the reported intervals. Realisations are drawn
// inside the boxes and balls, alternately uniformly and at their extremes.
//
// Tolerance: the realisation oracle is plain double arithmetic over ~100-400 pieces; its own
// rounding error is below 1e-12 relative, so a pair counts as a violation only if it lies outside
// the interval by more than 1e-9 relative (time) or 1e-12 absolute (danger).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/height_field.hpp"
#include "support/test_seed.hpp"

namespace auvplan::testing {

struct Stored {
  Interval time, danger;
  bool feasible;
};

// Decision vectors: a third uniform in the whole region box (the evaluator's D-frame, wider than
// the optimiser's inset decision box: the evaluator must be right on the region's faces too), the
// rest near the straight line at moderate depth (mostly feasible, passing hazards and the jet).
inline std::vector<double> random_decision(const Evaluator& ev, RandomStream& rs) {
  const FpEnvironmentGuard fixture_guard;  // the same routes for a seed in every FP environment
  std::vector<double> ub = ev.frame().upper_bounds();
  if (ev.departure_is_decision()) ub.push_back(ev.decision_upper_bounds().back());
  std::vector<double> d(ub.size());
  const Environment& env = ev.environment();
  const bool uniform = rs.uniform01() < 0.33;
  const bool shallow = rs.uniform01() < 0.5;
  const std::size_t n = ev.route().free_point_count();
  // A departure offset (time-varying scenarios with a departure window): uniform in the window.
  if (ev.departure_is_decision()) d.back() = rs.uniform(0.0, ub.back());
  for (std::size_t i = 0; i < n; ++i) {
    if (uniform) {
      for (std::size_t a = 0; a < 3; ++a) d[3 * i + a] = rs.uniform(0.0, ub[3 * i + a]);
    } else {
      const double f = (static_cast<double>(i) + 1.0) / (static_cast<double>(n) + 1.0);
      d[3 * i] = std::clamp(env.start.x + f * (env.end.x - env.start.x) + rs.uniform(-60e3, 60e3), 0.0, ub[3 * i]);
      d[3 * i + 1] = std::clamp(env.start.y + f * (env.end.y - env.start.y) + rs.uniform(-60e3, 60e3), 0.0, ub[3 * i + 1]);
      // Between 1 % and 50 % of the region's depth range below the surface (D-frame: z - min_z).
      // Half of them shallow (1-15 % of the depth range), half down to mid-depth.
      d[3 * i + 2] = ub[3 * i + 2] * (shallow ? rs.uniform(0.85, 0.99) : rs.uniform(0.5, 0.99));
    }
  }
  return d;
}

inline void run_enclosure(const std::shared_ptr<Environment>& env, const char* name, std::uint64_t routes_n,
                          std::uint64_t realisations_n, const EvaluatorOptions& options = {}) {
  auto ev = Evaluator::create(env, options);
  ASSERT_TRUE(ev) << ev.error().describe();
  auto ws = ev->make_workspace();
  RandomStream rs(test_seed(name));
  std::vector<std::vector<double>> routes;
  std::vector<Stored> stored;
  std::size_t feasible = 0, infinite = 0;
  std::uint64_t clearance_points = 0, clearance_violations = 0;
  // routes_n routes with a finite T+ (so that their time enclosure is a real test), plus up to a
  // quarter as many with T+ = inf (impassable, through seabed cells, outside the data).
  std::uint64_t finite_routes = 0, infinite_routes = 0;
  for (std::uint64_t attempt = 0; finite_routes < routes_n && attempt < 40 * routes_n; ++attempt) {
    std::vector<double> d = random_decision(*ev, rs);
    const EvaluationResult& r = ev->evaluate(d, ws);
    const bool finite_time = std::isfinite(r.time_s.hi());
    if (finite_time) {
      ++finite_routes;
    } else if (4 * infinite_routes < routes_n) {
      ++infinite_routes;
    } else {
      continue;
    }
    routes.push_back(std::move(d));
    stored.push_back({r.time_s, r.danger, r.feasible()});
    // Seabed clearance: no point of the route (10 per leg) may be closer to the seabed than the
    // reported lower bound (the kernel's seabed_elevation encloses the surface height).
    if (env->seabed && std::isfinite(r.min_clearance_m.lo())) {
      const FpEnvironmentGuard guard;
      const auto pts = ws.points();
      for (std::size_t leg = 0; leg + 1 < pts.size(); ++leg) {
        for (int k = 0; k <= 10; ++k) {
          const double t = k / 10.0;
          const Vec3 p = pts[leg] + t * (pts[leg + 1] - pts[leg]);
          const auto h = seabed_elevation(guard, *env->seabed, p.x, p.y);
          if (!h) continue;
          ++clearance_points;
          if (p.z - h->lo() < r.min_clearance_m.lo() - 1e-9) ++clearance_violations;
        }
      }
    }
    feasible += r.feasible();
    infinite += !std::isfinite(r.time_s.hi());
  }
  std::uint64_t pairs = 0, time_violations = 0, danger_violations = 0, finite_pairs = 0;
  double worst_time_slack = 1e300;
  Realisation real;
  for (std::uint64_t j = 0; j < realisations_n; ++j) {
    ev->sample_realisation(rs, j % 2 == 0 ? RealisationSampling::uniform : RealisationSampling::extremes, real);
    for (std::size_t i = 0; i < routes.size(); ++i) {
      const RealisedValues v = ev->evaluate_realisation(routes[i], real, ws);
      ++pairs;
      const Interval& t = stored[i].time;
      const Interval& h = stored[i].danger;
      const double tol = 1e-9 * (std::isfinite(v.time_s) ? v.time_s : 0.0);
      if (!(v.time_s >= t.lo() - tol && v.time_s <= t.hi() + tol)) {
        if (time_violations < 5) {
          ADD_FAILURE() << "time " << v.time_s << " outside [" << t.lo() << ", " << t.hi() << "] route " << i
                        << " realisation " << j;
        }
        ++time_violations;
      }
      if (std::isfinite(t.hi())) ++finite_pairs;
      if (std::isfinite(v.time_s) && std::isfinite(t.hi())) {
        worst_time_slack = std::min({worst_time_slack, (v.time_s - t.lo()) / v.time_s, (t.hi() - v.time_s) / v.time_s});
      }
      if (!(v.danger >= h.lo() - 1e-12 && v.danger <= h.hi() + 1e-12)) {
        if (danger_violations < 5) {
          ADD_FAILURE() << "danger " << v.danger << " outside [" << h.lo() << ", " << h.hi() << "] route " << i;
        }
        ++danger_violations;
      }
    }
  }
  std::printf("[ enclosure] %s: %llu pairs (%llu with finite T+), %zu routes (%zu feasible, %zu with T+ = inf), "
              "time violations %llu, danger violations %llu, smallest relative time slack %.3e\n",
              name, static_cast<unsigned long long>(pairs), static_cast<unsigned long long>(finite_pairs), routes.size(),
              feasible, infinite,
              static_cast<unsigned long long>(time_violations), static_cast<unsigned long long>(danger_violations),
              worst_time_slack);
  if (clearance_points > 0) {
    std::printf("[ enclosure] %s: %llu route points checked against the clearance lower bound, %llu below it\n", name,
                static_cast<unsigned long long>(clearance_points), static_cast<unsigned long long>(clearance_violations));
  }
  EXPECT_EQ(clearance_violations, 0u);
  EXPECT_EQ(time_violations, 0u);
  EXPECT_EQ(danger_violations, 0u);
  EXPECT_GE(finite_pairs, routes_n * realisations_n);
}

}  // namespace auvplan::testing
