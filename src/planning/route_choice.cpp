#include "auvplan/planning/route_choice.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {

constexpr double kWorst = std::numeric_limits<double>::infinity();

// NaN ranks after every number, +inf included.
bool less_than(double a, double b) noexcept {
  if (std::isnan(a)) return false;
  if (std::isnan(b)) return true;
  return a < b;
}

// Lexicographic (primary, secondary) with NaN last; the caller keeps the smaller index on ties.
bool better(double p_a, double s_a, double p_b, double s_b) noexcept {
  if (less_than(p_a, p_b)) return true;
  if (less_than(p_b, p_a)) return false;
  return less_than(s_a, s_b);
}

double finite_or_worst(double v) noexcept { return std::isfinite(v) ? v : kWorst; }

}  // namespace

std::string_view route_choice_name(RouteChoice rule) noexcept {
  switch (rule) {
    case RouteChoice::smoothest: return "smoothest";
    case RouteChoice::fastest: return "fastest";
    case RouteChoice::safest: return "safest";
    case RouteChoice::knee: return "knee";
  }
  return "smoothest";
}

Expected<RouteChoice> parse_route_choice(std::string_view text, std::string_view field) {
  for (RouteChoice rule : {RouteChoice::smoothest, RouteChoice::fastest, RouteChoice::safest, RouteChoice::knee}) {
    if (text == route_choice_name(rule)) return rule;
  }
  return fail(ErrorCode::invalid_argument,
              "expected one of smoothest, fastest, safest, knee, got '" + std::string(text) + "'", "route choice",
              std::string(field));
}

std::optional<std::size_t> choose_route(RouteChoice rule, std::span<const RouteChoiceCandidate> candidates) noexcept {
  // The knee's normalisation rounds: the choice must not depend on the caller's rounding mode.
  const FpEnvironmentGuard guard;
  std::optional<std::size_t> best;
  const auto consider = [&](std::size_t k, double primary, double secondary, double best_primary,
                            double best_secondary) {
    if (!best || better(primary, secondary, best_primary, best_secondary)) best = k;
  };
  if (rule != RouteChoice::knee) {
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const RouteChoiceCandidate& c = candidates[k];
      if (!c.eligible) continue;
      const RouteChoiceCandidate* b = best ? &candidates[*best] : nullptr;
      switch (rule) {
        case RouteChoice::smoothest:
          consider(k, c.smoothness, 0.0, b ? b->smoothness : kWorst, 0.0);
          break;
        case RouteChoice::fastest:
          consider(k, finite_or_worst(c.time_s.hi()), c.danger.hi(), b ? finite_or_worst(b->time_s.hi()) : kWorst,
                   b ? b->danger.hi() : kWorst);
          break;
        case RouteChoice::safest:
          consider(k, c.danger.hi(), finite_or_worst(c.time_s.hi()), b ? b->danger.hi() : kWorst,
                   b ? finite_or_worst(b->time_s.hi()) : kWorst);
          break;
        case RouteChoice::knee: break;
      }
    }
    return best;
  }

  // Knee of the interval front: each route is the point (T, H) of its enclosures' midpoints,
  // normalised to [0, 1] over the eligible routes. The knee is the route farthest on the ideal side
  // of the line through the two extreme routes (the fastest, (0, h_f), and the safest, (t_s, 0)),
  // the usual knee of a two-objective front. When no route lies strictly on that side (two routes,
  // or a straight front) it is the route nearest the ideal point (0, 0).
  double t_min = kWorst, t_max = -kWorst, h_min = kWorst, h_max = -kWorst;
  std::size_t eligible = 0;
  for (const RouteChoiceCandidate& c : candidates) {
    if (!c.eligible || !c.time_s.is_finite() || !c.danger.is_finite()) continue;
    ++eligible;
    t_min = std::fmin(t_min, c.time_s.midpoint());
    t_max = std::fmax(t_max, c.time_s.midpoint());
    h_min = std::fmin(h_min, c.danger.midpoint());
    h_max = std::fmax(h_max, c.danger.midpoint());
  }
  if (eligible == 0) return choose_route(RouteChoice::fastest, candidates);  // only unbounded times left
  const double t_span = t_max > t_min ? t_max - t_min : 1.0;
  const double h_span = h_max > h_min ? h_max - h_min : 1.0;
  std::vector<double> t(candidates.size()), h(candidates.size());
  std::optional<std::size_t> fastest, safest;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const RouteChoiceCandidate& c = candidates[k];
    if (!c.eligible || !c.time_s.is_finite() || !c.danger.is_finite()) continue;
    t[k] = (c.time_s.midpoint() - t_min) / t_span;
    h[k] = (c.danger.midpoint() - h_min) / h_span;
    if (!fastest || better(t[k], h[k], t[*fastest], h[*fastest])) fastest = k;
    if (!safest || better(h[k], t[k], h[*safest], t[*safest])) safest = k;
  }
  // Signed distance to the line through F = (t_f, h_f) and S = (t_s, h_s), positive on the ideal
  // side: ((S - F) x (P - F)) / |S - F| with the sign chosen so that (0, 0) is positive.
  const double ax = t[*fastest], ay = h[*fastest], bx = t[*safest], by = h[*safest];
  const double dx = bx - ax, dy = by - ay;
  const double length = std::hypot(dx, dy);
  const double ideal_side = dx * (0.0 - ay) - dy * (0.0 - ax);
  double best_distance = 0.0;
  if (length > 0.0 && ideal_side != 0.0) {
    const double sign = ideal_side > 0.0 ? 1.0 : -1.0;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const RouteChoiceCandidate& c = candidates[k];
      if (!c.eligible || !c.time_s.is_finite() || !c.danger.is_finite()) continue;
      const double d = sign * (dx * (h[k] - ay) - dy * (t[k] - ax)) / length;
      if (d > best_distance) {
        best_distance = d;
        best = k;
      }
    }
  }
  if (best) return best;
  double nearest = kWorst;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const RouteChoiceCandidate& c = candidates[k];
    if (!c.eligible || !c.time_s.is_finite() || !c.danger.is_finite()) continue;
    const double d = std::hypot(t[k], h[k]);
    if (d < nearest) {
      nearest = d;
      best = k;
    }
  }
  return best;
}

}  // namespace auvplan
