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

// A GPX 1.1 document with the route as one track; depth in an auvplan extension element.
std::string to_gpx(const ExportedRoute& route, const std::string& name);

// CSV with a header: index,lon_deg,lat_deg,depth_m
std::string to_waypoints_csv(const ExportedRoute& route);

// Shortest decimal text that reads back as the same double ("0.1", "1e+300"); "nan", "inf",
// "-inf" for non-finite values. Deterministic across platforms (std::to_chars).
std::string format_double(double value);

}  // namespace auvplan
