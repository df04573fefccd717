// Route files (route_file.hpp). The same formats as `auvplan evaluate` reads (docs/cli.md).
#include "cli/route_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "auvplan/io/text_file.hpp"
#include "cli/json_fields.hpp"

namespace auvplan::cli {

namespace {

Expected<std::vector<GeoPoint>> points_of(const nlohmann::json& array, const std::string& source,
                                          const std::string& field) {
  if (!array.is_array() || array.empty()) {
    return fail(ErrorCode::invalid_scenario, "expected a non-empty array of points", source, field);
  }
  std::vector<GeoPoint> points;
  for (std::size_t k = 0; k < array.size(); ++k) {
    const auto& p = array[k];
    const std::string where = field + "[" + std::to_string(k) + "]";
    for (const char* key : {"lon_deg", "lat_deg", "depth_m"}) {
      if (!p.is_object() || !p.contains(key) || !p[key].is_number()) {
        return fail(ErrorCode::invalid_scenario, std::string("expected a number field \"") + key + "\"", source, where);
      }
      if (!std::isfinite(p[key].get<double>())) {
        return fail(ErrorCode::non_finite_input, std::string("\"") + key + "\" must be finite", source, where);
      }
    }
    points.push_back({p["lon_deg"].get<double>(), p["lat_deg"].get<double>(), p["depth_m"].get<double>()});
  }
  return points;
}

}  // namespace

Expected<std::vector<GeoPoint>> read_route_free_points(const std::string& path, const std::string& route_id) {
  const auto text = read_text_file(path, "route file");
  if (!text) return Unexpected(text.error());
  const nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return fail(ErrorCode::file_format, "not a JSON object", path);
  nlohmann::json control;
  std::string field = "control_points";
  const auto format = string_field(doc, "format", "", path, "format");
  if (!format) return Unexpected(format.error());
  if (*format == "auvplan-result") {
    if (!doc.contains("routes") || !doc["routes"].is_array()) {
      return fail(ErrorCode::file_format, "expected an array", path, "routes");
    }
    const auto chosen = string_field(doc, "chosen_route", "", path, "chosen_route");
    if (!chosen) return Unexpected(chosen.error());
    const std::string wanted = route_id.empty() ? *chosen : route_id;
    for (std::size_t k = 0; k < doc["routes"].size(); ++k) {
      const auto& r = doc["routes"][k];
      const std::string at = "routes[" + std::to_string(k) + "]";
      if (!r.is_object()) return fail(ErrorCode::file_format, "expected a JSON object, got " + shown_json(r), path, at);
      const auto id = string_field(r, "id", "", path, at + ".id");
      if (!id) return Unexpected(id.error());
      if (*id == wanted) {
        control = r.value("control_points", nlohmann::json());
        field = at + ".control_points";
      }
    }
    if (control.is_null()) return fail(ErrorCode::invalid_argument, "no route with id \"" + wanted + "\"", path, "routes");
  } else if (doc.contains("free_points")) {
    return points_of(doc["free_points"], path, "free_points");
  } else if (doc.contains("control_points")) {
    control = doc["control_points"];
  } else {
    return fail(ErrorCode::file_format, "expected \"control_points\", \"free_points\" or an auvplan result", path);
  }
  auto points = points_of(control, path, field);
  if (!points) return points;
  if (points->size() < 7) {
    return fail(ErrorCode::invalid_scenario, "a control polygon needs S x3, at least one free point and E x3", path, field);
  }
  return std::vector<GeoPoint>(points->begin() + 3, points->end() - 3);
}

}  // namespace auvplan::cli
