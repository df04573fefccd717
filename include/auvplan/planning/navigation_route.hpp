// A route for navigation: points spaced evenly along the route's continuous B-spline (the curve
// the certificate proves, not the sampled polyline), each with the enclosure of its arrival time
// from the certificate's timed pieces, and the dense curve as a track (docs/cli.md, "export").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/config.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/output/route_export.hpp"

namespace auvplan {

struct NavigationOptions {
  double spacing_m = 1000.0;            // route point spacing along the curve (first and last exact)
  std::size_t track_points_per_span = 32;  // dense track: points per cubic piece of the curve
  std::size_t max_route_points = 100000;   // spacing_m too small for the route's length is an error
  [[nodiscard]] Expected<void> validate() const;
};

// What the points are labelled with (name, description, verdict) is the caller's; `certified` must
// be true only for a route whose certificate is Proven.
struct NavigationLabels {
  std::string id;           // "route-3"
  std::string name;         // "paper-map1 route-3"
  std::string description;  // one line on the certificate
  bool certified = false;
  std::string verdict;      // "proven", "refuted", "unknown" or "not certified"
};

// The route through `control_points` (local frame, with the clamped uniform knots of
// route_spline) in the environment's frame; arrival times are departure_s + the certificate's
// enclosure of the time to reach each point ([0, +inf] without a certificate).
Expected<NavigationRoute> navigation_route(const Environment& environment, const std::vector<Vec3>& control_points,
                                           const RouteCertificate* certificate, double departure_s,
                                           const NavigationLabels& labels, const NavigationOptions& options);

}  // namespace auvplan
