// Route files (route_file.hpp). The same formats as `auvplan evaluate` reads (docs/cli.md).
#include "cli/route_file.hpp"

#include <cfloat>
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
    // chosen_route is null when no archived route is proven: then the route files describe the
    // best candidate, candidate_route, which is what is read back (and found unproven again).
    const bool none_chosen = doc.contains("chosen_route") && doc["chosen_route"].is_null();
    const auto chosen = none_chosen ? string_field(doc, "candidate_route", "", path, "candidate_route")
                                    : string_field(doc, "chosen_route", "", path, "chosen_route");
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

// The document of a result.json at `path`, or an empty object when the file is not one (a route
// file: it has no planned scenario, current model or departure). read_route_free_points has read
// and checked the file already; the planned_* look-ups find what it does not need.
nlohmann::json result_document(const std::string& path) {
  const auto text = read_text_file(path, "route file");
  if (!text) return nlohmann::json::object();
  nlohmann::json doc = nlohmann::json::parse(*text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || !doc.contains("format") || doc["format"] != "auvplan-result") {
    return nlohmann::json::object();
  }
  return doc;
}

// The scenario a result.json was planned on ("builtin:<name>" -> "<name>"), or "" if it does not
// say. Evaluating a result's route on another scenario than its own would report a meaningless
// route, so that scenario is the default. A field of another type is an error naming it.
Expected<std::string> planned_scenario_of(const nlohmann::json& doc, const std::string& path) {
  const auto provenance = object_field(doc, "provenance", path, "provenance");
  if (!provenance) return Unexpected(provenance.error());
  const auto scenario = object_field(*provenance, "scenario", path, "provenance.scenario");
  if (!scenario) return Unexpected(scenario.error());
  auto source = string_field(*scenario, "source", "", path, "provenance.scenario.source");
  if (!source) return source;
  const std::string builtin_prefix = "builtin:";
  if (source->rfind(builtin_prefix, 0) == 0) return source->substr(builtin_prefix.size());
  return source;
}

// The current time mode a result.json was planned with (scenario.currents.time_mode), or "".
Expected<std::string> planned_time_mode_of(const nlohmann::json& doc, const std::string& path) {
  const auto scenario = object_field(doc, "scenario", path, "scenario");
  if (!scenario) return Unexpected(scenario.error());
  const auto currents = object_field(*scenario, "currents", path, "scenario.currents");
  if (!currents) return Unexpected(currents.error());
  auto mode = string_field(*currents, "time_mode", "", path, "scenario.currents.time_mode");
  if (!mode) return mode;
  return *mode == "steady" ? std::string() : *mode;
}

Expected<std::string> planned_between_samples_of(const nlohmann::json& doc, const std::string& path) {
  const auto options = object_field(doc, "options", path, "options");
  if (!options) return Unexpected(options.error());
  const auto evaluator = object_field(*options, "evaluator", path, "options.evaluator");
  if (!evaluator) return Unexpected(evaluator.error());
  auto between = string_field(*evaluator, "between_samples", "", path, "options.evaluator.between_samples");
  if (!between) return between;
  if (!between->empty() && *between != "sampled" && *between != "curve") {
    return fail(ErrorCode::file_format, "expected \"sampled\" or \"curve\", got \"" + *between + "\"", path,
                "options.evaluator.between_samples");
  }
  return between;
}

// The departure (s since 1970 UTC) recorded with a route of a result.json (route `id`, or the
// chosen one), if any.
Expected<std::optional<double>> planned_departure_of(const nlohmann::json& doc, const std::string& path,
                                                    const std::string& id) {
  if (!doc.contains("routes") || !doc["routes"].is_array()) return std::optional<double>();
  for (std::size_t k = 0; k < doc["routes"].size(); ++k) {
    const nlohmann::json& r = doc["routes"][k];
    const std::string at = "routes[" + std::to_string(k) + "]";
    const auto chosen = bool_field(r, "chosen", false, path, at + ".chosen");
    if (!chosen) return Unexpected(chosen.error());
    const auto route_id = string_field(r, "id", "", path, at + ".id");
    if (!route_id) return Unexpected(route_id.error());
    if (!(id.empty() ? *chosen : *route_id == id)) continue;
    const auto departure = object_field(r, "departure", path, at + ".departure");
    if (!departure) return Unexpected(departure.error());
    if (!departure->contains("time_s")) return std::optional<double>();
    const auto time = number_field(*departure, "time_s", 0.0, -DBL_MAX, path, at + ".departure.time_s");
    if (!time) return Unexpected(time.error());
    return std::optional<double>(*time);
  }
  return std::optional<double>();
}

Expected<std::vector<Vec3>> route_in_frame(const std::vector<GeoPoint>& free_points, const LocalFrame& frame,
                                           const std::string& route_path, const std::string& scenario_name,
                                           const std::string& planned_scenario) {
  std::vector<Vec3> local;
  local.reserve(free_points.size());
  for (std::size_t k = 0; k < free_points.size(); ++k) {
    const Vec3 p = frame.to_local(free_points[k]);
    if (!in_input_domain(p)) {
      std::string message = "free point " + std::to_string(k + 1) + " lies more than 10^4 km from scenario '" +
                            scenario_name + "' (outside its input domain, |x| <= 1e7 m)";
      if (!planned_scenario.empty() && planned_scenario != scenario_name) {
        message += "; the route was planned on '" + planned_scenario + "'";
      }
      return fail(ErrorCode::out_of_domain, message, route_path, "free_points[" + std::to_string(k) + "]");
    }
    local.push_back(p);
  }
  return local;
}

}  // namespace auvplan::cli
