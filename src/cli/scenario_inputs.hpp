// The inputs a plan depends on, as result.json records them (provenance.scenario, provenance.data_files),
// and the checks of the commands that rebuild a plan's scenario from that record (robustness, and
// evaluate / certify when no scenario is named): the record is found again, and unchanged.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/environment/scenario.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::cli {

struct ScenarioInputHashes {
  std::string scenario_sha256;                                  // of the file, or of "builtin:<name>"
  std::vector<std::pair<std::string, std::string>> data_files;  // (path as the scenario names it, sha256)
};

// `name` is what the scenario was loaded from (a path or a built-in name).
Expected<ScenarioInputHashes> scenario_input_hashes(const std::string& name, const Scenario& scenario);

// The scenario a result.json (at result_path) says it was planned on, loaded again. A relative path
// is read from the current directory, as `plan` was given it: when it is not found from here, the
// error names the result's field and says so (it used to read "data/scenarios/paria.json: scenario
// file not found", as if the user had typed that path).
Expected<Scenario> load_planned_scenario(const std::string& source, const std::string& result_path);

// Fails (ErrorCode::file_format, naming the result's field) when the scenario file or a data file
// now differs from the one the result was planned with: the routes would be tested in another
// scenario than their own. Hashes the result does not record are not checked.
Expected<void> check_inputs_unchanged(const nlohmann::json& result, const std::string& result_path,
                                      const ScenarioInputHashes& now);

// The scenario evaluate and certify use for a route file: `name` as given, or, when `as_planned`
// (no scenario named and the file is a result.json that records one), the planned scenario, loaded
// by load_planned_scenario and checked by check_inputs_unchanged.
Expected<Scenario> load_route_scenario(const std::string& name, bool as_planned, const std::string& route_path);

}  // namespace auvplan::cli
