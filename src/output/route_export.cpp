#include "auvplan/output/route_export.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

namespace auvplan {

std::string format_double(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string to_geojson(const std::vector<ExportedRoute>& routes) {
  nlohmann::ordered_json collection;
  collection["type"] = "FeatureCollection";
  collection["features"] = nlohmann::ordered_json::array();
  for (const ExportedRoute& route : routes) {
    nlohmann::ordered_json feature;
    feature["type"] = "Feature";
    feature["id"] = route.id;
    nlohmann::ordered_json coordinates = nlohmann::ordered_json::array();
    for (const GeoWaypoint& w : route.waypoints) {
      coordinates.push_back({w.lon_deg, w.lat_deg, -w.depth_m});
    }
    feature["geometry"] = {{"type", "LineString"}, {"coordinates", coordinates}};
    nlohmann::ordered_json properties;
    properties["id"] = route.id;
    properties["chosen"] = route.chosen;
    for (const auto& [name, value] : route.numbers) {
      if (std::isfinite(value)) {
        properties[name] = value;
      } else {
        properties[name] = nullptr;
        properties[name + "_note"] = std::isnan(value) ? "nan" : (value > 0 ? "+infinity" : "-infinity");
      }
    }
    for (const auto& [name, text] : route.texts) properties[name] = text;
    feature["properties"] = properties;
    collection["features"].push_back(feature);
  }
  return collection.dump(1) + "\n";
}

std::string to_gpx(const ExportedRoute& route, const std::string& name) {
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<gpx version=\"1.1\" creator=\"auvplan\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
         "xmlns:auvplan=\"urn:auvplan:gpx-extensions:1\">\n";
  out += "  <metadata><name>" + xml_escape(name) + "</name></metadata>\n";
  out += "  <trk>\n    <name>" + xml_escape(route.id) + "</name>\n    <trkseg>\n";
  for (const GeoWaypoint& w : route.waypoints) {
    // GPX <ele> is elevation above the WGS84 ellipsoid/geoid; for a vehicle under water it is
    // -depth. The depth itself is kept in the extension to avoid any ambiguity.
    out += "      <trkpt lat=\"" + format_double(w.lat_deg) + "\" lon=\"" + format_double(w.lon_deg) + "\"><ele>" +
           format_double(-w.depth_m) + "</ele><extensions><auvplan:depth_m>" + format_double(w.depth_m) +
           "</auvplan:depth_m></extensions></trkpt>\n";
  }
  out += "    </trkseg>\n  </trk>\n</gpx>\n";
  return out;
}

std::string to_waypoints_csv(const ExportedRoute& route) {
  std::string out = "index,lon_deg,lat_deg,depth_m\n";
  std::size_t index = 0;
  for (const GeoWaypoint& w : route.waypoints) {
    out += std::to_string(index++) + "," + format_double(w.lon_deg) + "," + format_double(w.lat_deg) + "," +
           format_double(w.depth_m) + "\n";
  }
  return out;
}

}  // namespace auvplan
