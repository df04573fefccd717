// Route exchange formats: GeoJSON (all archived routes), GPX 1.1 (the chosen route) and CSV
// waypoints. Coordinates are WGS84 lon/lat in degrees and depth in metres positive down; GeoJSON
// positions are [lon, lat, elevation] (RFC 7946 section 3.1.1), so elevation = -depth.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "auvplan/config.hpp"

namespace auvplan {

struct GeoWaypoint {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
  double depth_m = 0.0;  // positive down
};

struct ExportedRoute {
  std::string id;  // "route-1"
  bool chosen = false;
  std::vector<GeoWaypoint> waypoints;
  // Properties carried into GeoJSON (numbers; non-finite values are written as null with a
  // "<name>_note" string saying "+infinity" or "-infinity" or "nan") and text properties.
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, std::string>> texts;
};

// A GeoJSON FeatureCollection with one LineString Feature per route.
std::string to_geojson(const std::vector<ExportedRoute>& routes);

// One point for navigation along a route's curve: where, how far along the curve, and the earliest
// and latest arrival (seconds since 1970-01-01T00:00:00Z; latest +inf when not bounded).
struct NavigationPoint {
  GeoWaypoint position;
  double distance_m = 0.0;
  double earliest_s = 0.0;
  double latest_s = 0.0;
};

struct NavigationRoute {
  std::string id;           // "route-3"
  std::string name;         // carries "(uncertified)" when the route's certificate is not Proven
  std::string description;
  bool certified = false;
  std::string verdict;      // "proven", "refuted", "unknown", "not certified"
  double departure_s = 0.0;
  std::vector<NavigationPoint> points;  // route points, evenly spaced along the curve
  std::vector<GeoWaypoint> track;       // the dense curve
};

// GPX 1.1 (validated against the published schema by the tests): a <rte> of the route points, each
// with <ele> = -depth, <time> = earliest arrival and an auvplan extension with the latest arrival,
// the depth and the distance along the curve; then a <trk> of the dense curve. Coordinates are
// written in fixed notation (xsd:decimal has no exponent): 9 decimals of a degree, 3 of a metre.
std::string to_gpx(const NavigationRoute& route);

// CSV, one row per route point:
// index,lon_deg,lat_deg,depth_m,distance_m,earliest_utc,latest_utc,earliest_s,latest_s
// (seconds since the departure; latest empty when unbounded), with a comment line first naming the
// route, its verdict and the departure.
std::string to_navigation_csv(const NavigationRoute& route);

// Shortest decimal text that reads back as the same double ("0.1", "1e+300"); "nan", "inf",
// "-inf" for non-finite values. Deterministic across platforms (std::to_chars).
std::string format_double(double value);

}  // namespace auvplan
