#include "auvplan/planning/navigation_route.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/environment/local_frame.hpp"
#include "auvplan/geometry/bspline_enclosure.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

Expected<void> NavigationOptions::validate() const {
  if (!std::isfinite(spacing_m) || spacing_m <= 0.0 || spacing_m > 1e7) {
    return fail(ErrorCode::invalid_argument, "the route point spacing must be a distance in (0, 1e7] m",
                "NavigationOptions", "spacing_m");
  }
  if (track_points_per_span < 2 || track_points_per_span > 100000) {
    return fail(ErrorCode::invalid_argument, "expected 2 .. 100000 track points per piece of the curve",
                "NavigationOptions", "track_points_per_span");
  }
  if (max_route_points < 2) {
    return fail(ErrorCode::invalid_argument, "expected at least 2 route points", "NavigationOptions", "max_route_points");
  }
  return {};
}

namespace {

GeoWaypoint waypoint(const LocalFrame& frame, const Vec3& p) {
  const GeoPoint g = frame.to_geographic(p);
  return {g.lon_deg, g.lat_deg, g.depth_m};
}

}  // namespace

Expected<NavigationRoute> navigation_route(const Environment& environment, const std::vector<Vec3>& control_points,
                                           const RouteCertificate* certificate, double departure_s,
                                           const NavigationLabels& labels, const NavigationOptions& options) {
  if (auto ok = options.validate(); !ok) return Unexpected(ok.error());
  const FpEnvironmentGuard guard;
  if (control_points.size() < 7) {
    return fail(ErrorCode::invalid_argument, "expected the polygon S,S,S,F1..Fn,E,E,E (at least 7 points)",
                "navigation_route", "control_points");
  }
  const std::vector<Vec3> free_points(control_points.begin() + 3, control_points.end() - 3);
  auto spline = route_spline(control_points.front(), free_points, control_points.back());
  if (!spline) return Unexpected(spline.error());
  auto frame = LocalFrame::create(environment.frame.origin_lon_deg, environment.frame.origin_lat_deg);
  if (!frame) return Unexpected(frame.error());

  // The dense curve: track_points_per_span points per non-empty span, uniform in u, and the arc
  // length along it (the chord sum, within a relative 1e-4 or so of the arc length at 32 points
  // per piece of these gently curving routes; the route points are placed by it, their positions
  // and times are those of the curve itself).
  std::vector<double> u_dense;
  for (std::size_t span = 0; span < spline->span_count(); ++span) {
    const double a = spline->span_u_lo(span), b = spline->span_u_hi(span);
    for (std::size_t k = 0; k < options.track_points_per_span; ++k) {
      u_dense.push_back(a + (b - a) * static_cast<double>(k) / static_cast<double>(options.track_points_per_span));
    }
  }
  u_dense.push_back(spline->u_max());
  std::vector<Vec3> dense(u_dense.size());
  std::vector<double> along(u_dense.size(), 0.0);
  for (std::size_t k = 0; k < u_dense.size(); ++k) {
    dense[k] = evaluate_plain(*spline, u_dense[k]);
    if (k > 0) along[k] = along[k - 1] + norm(dense[k] - dense[k - 1]);
  }
  dense.front() = control_points.front();  // exactly S and E, not their de Boor sums
  dense.back() = control_points.back();
  const double total_m = along.back();
  const double count = std::floor(total_m / options.spacing_m);
  if (!(count + 2.0 <= static_cast<double>(options.max_route_points))) {
    return fail(ErrorCode::invalid_argument,
                "a spacing of " + std::to_string(options.spacing_m) + " m gives more than " +
                    std::to_string(options.max_route_points) + " route points on this " +
                    std::to_string(total_m / 1000.0) + " km route",
                "navigation_route", "spacing_m");
  }

  NavigationRoute route;
  route.id = labels.id;
  route.name = labels.name;
  route.description = labels.description;
  route.certified = labels.certified;
  route.verdict = labels.verdict;
  route.departure_s = departure_s;
  for (const Vec3& p : dense) route.track.push_back(waypoint(*frame, p));

  const auto point_at = [&](double u, const Vec3& p, double distance_m) {
    NavigationPoint n;
    n.position = waypoint(*frame, p);
    n.distance_m = distance_m;
    const Interval t = certificate ? time_to_reach(*certificate, u) : Interval(0.0, interval_detail::infinity);
    // Rounded outwards, except where the enclosure is exactly 0 (the start): the departure itself.
    n.earliest_s = t.lo() == 0.0 ? departure_s : round_down(departure_s + t.lo());
    n.latest_s = !std::isfinite(t.hi()) ? interval_detail::infinity
                 : t.hi() == 0.0        ? departure_s
                                        : round_up(departure_s + t.hi());
    route.points.push_back(n);
  };
  point_at(spline->u_min(), control_points.front(), 0.0);
  std::size_t segment = 1;
  const auto whole = static_cast<std::size_t>(count);
  for (std::size_t k = 1; k <= whole; ++k) {
    const double s = static_cast<double>(k) * options.spacing_m;
    if (!(s < total_m)) break;  // the end is added exactly below
    while (segment + 1 < along.size() && along[segment] < s) ++segment;
    const double d0 = along[segment - 1], d1 = along[segment];
    const double f = d1 > d0 ? (s - d0) / (d1 - d0) : 0.0;
    const double u = u_dense[segment - 1] + f * (u_dense[segment] - u_dense[segment - 1]);
    point_at(u, evaluate_plain(*spline, u), s);
  }
  point_at(spline->u_max(), control_points.back(), total_m);
  return route;
}

}  // namespace auvplan
