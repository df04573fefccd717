// Reading a route for `auvplan certify` and `auvplan evaluate`: a result.json of
// `auvplan plan` (its chosen route, or a given id) or {"control_points": [...]} with the full
// polygon S,S,S,F1..Fn,E,E,E, or {"free_points": [...]} with F1..Fn only.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/environment/local_frame.hpp"
#include "auvplan/geometry/vec3.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::cli {

// The free control points F1..Fn (geographic) of the route file.
Expected<std::vector<GeoPoint>> read_route_free_points(const std::string& path, const std::string& route_id);

// What a result.json records beside its routes, for the commands that read one back (evaluate,
// certify): the parsed document (an empty object when the file is not a result.json), the scenario
// it was planned on ("builtin:<name>" -> "<name>"; "" when it does not say), the current time mode
// ("" for steady or unsaid) and the departure of route `id` (or of the chosen route). A field of
// another type is an input error naming it (nlohmann's value() threw type_error).
nlohmann::json result_document(const std::string& path);

// The free points in the local frame of the scenario they are checked on. A point outside the input
// domain there (|x| > 1e7 m: a route far from that scenario, as one planned on another) is an input
// error naming the route file and both scenarios, not a library's message about its own argument
// ("CubicBSpline: control_points[3]: ...") or an "invalid_decision" verdict.
Expected<std::vector<Vec3>> route_in_frame(const std::vector<GeoPoint>& free_points, const LocalFrame& frame,
                                           const std::string& route_path, const std::string& scenario_name,
                                           const std::string& planned_scenario);
Expected<std::string> planned_scenario_of(const nlohmann::json& doc, const std::string& path);
Expected<std::string> planned_time_mode_of(const nlohmann::json& doc, const std::string& path);
// options.evaluator.between_samples: "sampled", "curve", or "" when the result does not say (older
// results: sampled).
Expected<std::string> planned_between_samples_of(const nlohmann::json& doc, const std::string& path);
Expected<std::optional<double>> planned_departure_of(const nlohmann::json& doc, const std::string& path,
                                                     const std::string& id);

}  // namespace auvplan::cli
