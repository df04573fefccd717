#include "auvplan/output/route_export.hpp"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <system_error>

#include "auvplan/environment/utc_time.hpp"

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

namespace {

// Fixed notation with `decimals` digits (xsd:decimal allows no exponent); std::to_chars is
// locale-independent and does not read the rounding mode.
std::string fixed(double value, int decimals) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) return "0";
  std::string text(buffer, result.ptr);
  if (text == "-0" || text.find_first_not_of("-0.") == std::string::npos) text = text.substr(text[0] == '-' ? 1 : 0);
  return text;
}

// Whole seconds, rounded outwards: an earliest arrival down, a latest one up.
std::string utc_floor(double t) { return format_utc_time(std::floor(t)); }
std::string utc_ceil(double t) { return format_utc_time(std::ceil(t)); }

}  // namespace

std::string to_gpx(const NavigationRoute& route) {
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<gpx version=\"1.1\" creator=\"auvplan\" xmlns=\"http://www.topografix.com/GPX/1/1\" "
         "xmlns:auvplan=\"urn:auvplan:gpx-extensions:1\">\n";
  out += "  <metadata>\n    <name>" + xml_escape(route.name) + "</name>\n    <desc>" + xml_escape(route.description) +
         "</desc>\n";
  if (std::isfinite(route.departure_s)) out += "    <time>" + utc_floor(route.departure_s) + "</time>\n";
  out += "  </metadata>\n";
  out += "  <rte>\n    <name>" + xml_escape(route.name) + "</name>\n    <desc>" + xml_escape(route.description) +
         "</desc>\n    <type>" + (route.certified ? std::string("certified") : std::string("uncertified")) +
         "</type>\n";
  out += "    <extensions><auvplan:certificate>" + xml_escape(route.verdict) + "</auvplan:certificate></extensions>\n";
  std::size_t index = 0;
  for (const NavigationPoint& p : route.points) {
    // GPX <ele> is the elevation; for a vehicle under water it is -depth. The depth itself is in
    // the extension, beside the latest arrival, so that no reader has to guess the sign.
    out += "    <rtept lat=\"" + fixed(p.position.lat_deg, 9) + "\" lon=\"" + fixed(p.position.lon_deg, 9) + "\">";
    out += "<ele>" + fixed(-p.position.depth_m, 3) + "</ele>";
    if (std::isfinite(p.earliest_s)) out += "<time>" + utc_floor(p.earliest_s) + "</time>";
    out += "<name>" + xml_escape(route.id) + "-" + std::to_string(index++) + "</name>";
    out += "<extensions><auvplan:depth_m>" + fixed(p.position.depth_m, 3) + "</auvplan:depth_m><auvplan:distance_m>" +
           fixed(p.distance_m, 3) + "</auvplan:distance_m>";
    out += "<auvplan:latest_arrival>" + (std::isfinite(p.latest_s) ? utc_ceil(p.latest_s) : std::string("unbounded")) +
           "</auvplan:latest_arrival></extensions></rtept>\n";
  }
  out += "  </rte>\n";
  out += "  <trk>\n    <name>" + xml_escape(route.name) + "</name>\n    <desc>the dense continuous curve</desc>\n"
         "    <type>" + (route.certified ? std::string("certified") : std::string("uncertified")) + "</type>\n"
         "    <trkseg>\n";
  for (const GeoWaypoint& w : route.track) {
    out += "      <trkpt lat=\"" + fixed(w.lat_deg, 9) + "\" lon=\"" + fixed(w.lon_deg, 9) + "\"><ele>" +
           fixed(-w.depth_m, 3) + "</ele></trkpt>\n";
  }
  out += "    </trkseg>\n  </trk>\n</gpx>\n";
  return out;
}

std::string to_navigation_csv(const NavigationRoute& route) {
  std::string out = "# " + route.name + "; certificate: " + route.verdict +
                    (std::isfinite(route.departure_s) ? "; departure " + utc_floor(route.departure_s) : std::string()) +
                    "\n";
  out += "index,lon_deg,lat_deg,depth_m,distance_m,earliest_utc,latest_utc,earliest_s,latest_s\n";
  std::size_t index = 0;
  for (const NavigationPoint& p : route.points) {
    const bool bounded = std::isfinite(p.latest_s);
    out += std::to_string(index++) + "," + format_double(p.position.lon_deg) + "," + format_double(p.position.lat_deg) +
           "," + format_double(p.position.depth_m) + "," + format_double(p.distance_m) + "," + utc_floor(p.earliest_s) +
           "," + (bounded ? utc_ceil(p.latest_s) : std::string()) + "," +
           format_double(p.earliest_s - route.departure_s) + "," +
           (bounded ? format_double(p.latest_s - route.departure_s) : std::string()) + "\n";
  }
  return out;
}

}  // namespace auvplan
