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
};

// The JSON text of a plan (2-space indented, trailing newline).
Expected<std::string> plan_result_json(const PlanResult& plan, const ResultProvenance& provenance);

// Each archived route in geographic coordinates (waypoints = the sampled polyline), for GeoJSON,
// GPX and CSV.
Expected<std::vector<ExportedRoute>> exported_routes(const PlanResult& plan);

}  // namespace auvplan
