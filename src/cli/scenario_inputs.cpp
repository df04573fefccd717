// Provenance of a plan's inputs (scenario_inputs.hpp).
#include "cli/scenario_inputs.hpp"

#include <filesystem>
#include <map>

#include "auvplan/error.hpp"
#include "auvplan/output/sha256.hpp"
#include "cli/json_fields.hpp"
#include "cli/route_file.hpp"

namespace auvplan::cli {

Expected<ScenarioInputHashes> scenario_input_hashes(const std::string& name, const Scenario& scenario) {
  ScenarioInputHashes out;
  std::error_code ec;
  if (std::filesystem::is_regular_file(name, ec)) {
    auto hash = sha256_file_hex(name);
    if (!hash) return Unexpected(hash.error());
    out.scenario_sha256 = *hash;
  } else {
    out.scenario_sha256 = sha256_hex("builtin:" + scenario.name);
  }
  std::vector<std::string> files = scenario.currents.files;
  if (!scenario.bathymetry.file.empty()) files.push_back(scenario.bathymetry.file);
  files.insert(files.end(), scenario.bathymetry.structure_files.begin(), scenario.bathymetry.structure_files.end());
  for (const std::string& path : files) {
    auto hash = sha256_file_hex(path);
    if (!hash) return Unexpected(hash.error());
    out.data_files.emplace_back(path, *hash);
  }
  return out;
}

Expected<Scenario> load_planned_scenario(const std::string& source, const std::string& result_path) {
  auto loaded = load_scenario(source);
  if (loaded || loaded.error().code != ErrorCode::file_not_found) return loaded;
  const bool relative = !std::filesystem::path(source).is_absolute();
  return fail(ErrorCode::file_not_found,
              "the scenario the result was planned on, '" + source + "', is not found" +
                  (relative ? " from the current directory (a relative path, as plan was given it): run from the "
                              "directory plan ran in, or name the scenario"
                            : ""),
              result_path, "provenance.scenario.source");
}

Expected<void> check_inputs_unchanged(const nlohmann::json& result, const std::string& result_path,
                                      const ScenarioInputHashes& now) {
  const auto provenance = object_field(result, "provenance", result_path, "provenance");
  if (!provenance) return Unexpected(provenance.error());
  const auto scenario = object_field(*provenance, "scenario", result_path, "provenance.scenario");
  if (!scenario) return Unexpected(scenario.error());
  const auto recorded = string_field(*scenario, "sha256", "", result_path, "provenance.scenario.sha256");
  if (!recorded) return Unexpected(recorded.error());
  if (!recorded->empty() && *recorded != now.scenario_sha256) {
    return fail(ErrorCode::file_format,
                "the scenario has changed since the plan (sha256 now " + now.scenario_sha256.substr(0, 12) +
                    "..., recorded " + recorded->substr(0, 12) + "...): its routes would be tested in another scenario",
                result_path, "provenance.scenario.sha256");
  }
  if (!provenance->contains("data_files")) return {};
  const nlohmann::json& files = (*provenance)["data_files"];
  if (!files.is_array()) {
    return fail(ErrorCode::file_format, "expected an array, got " + shown_json(files), result_path, "provenance.data_files");
  }
  std::map<std::string, std::string> current(now.data_files.begin(), now.data_files.end());
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string at = "provenance.data_files[" + std::to_string(k) + "]";
    if (!files[k].is_object()) return fail(ErrorCode::file_format, "expected an object", result_path, at);
    const auto path = string_field(files[k], "path", "", result_path, at + ".path");
    if (!path) return Unexpected(path.error());
    const auto hash = string_field(files[k], "sha256", "", result_path, at + ".sha256");
    if (!hash) return Unexpected(hash.error());
    const auto found = current.find(*path);
    if (found == current.end()) {
      return fail(ErrorCode::file_format,
                  "the scenario no longer reads the data file '" + *path + "' it was planned with", result_path, at);
    }
    if (!hash->empty() && found->second != *hash) {
      return fail(ErrorCode::file_format,
                  "the data file '" + *path + "' has changed since the plan (sha256 now " +
                      found->second.substr(0, 12) + "..., recorded " + hash->substr(0, 12) + "...)",
                  result_path, at + ".sha256");
    }
  }
  return {};
}

Expected<Scenario> load_route_scenario(const std::string& name, bool as_planned, const std::string& route_path) {
  if (!as_planned) return load_scenario(name);
  auto scenario = load_planned_scenario(name, route_path);
  if (!scenario) return scenario;
  const auto hashes = scenario_input_hashes(name, *scenario);
  if (!hashes) return Unexpected(hashes.error());
  if (auto unchanged = check_inputs_unchanged(result_document(route_path), route_path, *hashes); !unchanged) {
    return Unexpected(unchanged.error());
  }
  return scenario;
}

}  // namespace auvplan::cli
