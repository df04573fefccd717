// result.json: everything about a plan, with provenance (docs/result.md). Apart from the fields
// under "timing", the text is a deterministic function of the inputs, the options and the seed.
#pragma once

#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/output/route_export.hpp"
#include "auvplan/planning/planner.hpp"

namespace auvplan {

struct ResultProvenance {
  std::string command;                        // the command line as given
  std::string scenario_sha256;                // of the scenario file, or of the built-in's name
  std::vector<std::pair<std::string, std::string>> data_files;  // (path, sha256)
  // The run's other files (name in the output folder, sha256) and the identifier every file of the
  // run carries, so that no file of an earlier run can be taken for this one's (docs/result.md).
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> figures;  // written after result.json, from it (no hash)
  std::string run_id;
  // --allow-unproven: an unproven route is handed out as "chosen_route" (still marked uncertified).
  bool allow_unproven = false;
  bool allow_time_extrapolation = false;
};

// The identifier of a run (hex sha256 over the routes' GeoJSON, the command and the scenario's
// hash): the same inputs, options and seed give the same identifier.
std::string run_identifier(const std::string& routes_geojson, const ResultProvenance& provenance);

// The JSON text of routes[k] of result.json (its control points and knots among it): the route a
// certificate written beside it is about, hashed into the certificate.
Expected<std::string> route_entry_json(const PlanResult& plan, std::size_t k);

// The JSON text of a plan (2-space indented, trailing newline).
Expected<std::string> plan_result_json(const PlanResult& plan, const ResultProvenance& provenance);

// Each archived route in geographic coordinates (waypoints = the sampled polyline), for GeoJSON,
// with its certificate's overall verdict and each property's verdict and margin as properties.
Expected<std::vector<ExportedRoute>> exported_routes(const PlanResult& plan);

}  // namespace auvplan
