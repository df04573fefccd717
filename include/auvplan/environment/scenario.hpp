// Scenario: what a user asks for (docs/scenarios.md, schema docs/scenario.schema.json), in
// geographic terms, before any data is read. load_scenario() parses and validates a JSON file or
// names a built-in; build_environment() (environment_builder.hpp) turns it into an Environment.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/io/axis_variable_names.hpp"
#include "auvplan/io/bathymetry_file_format.hpp"

namespace auvplan {

// The paper's interval model of the current (phi on speed, theta on direction) and of the hazard
// positions (a ball of hazard_radius_m). enabled = false is MOSBOA (docs/design/algorithms.md#sec-3-5,
// docs/design/algorithms.md#z26): phi = theta = 0 and every hazard radius 0; hazards stay as points.
struct UncertaintySpec {
  bool enabled = true;
  double phi_mps = 0.05;           // half-width of the current speed interval
  double theta_deg = 10.0;         // half-width of the current direction interval
  double hazard_radius_m = 5000.0; // default hazard position uncertainty (paper r = 5 km)
};

struct HazardSpec {
  std::string name;
  double lon_deg = 0.0;
  double lat_deg = 0.0;
  double depth_m = 0.0;
  std::optional<double> uncertainty_radius_m;  // absent: UncertaintySpec::hazard_radius_m
  double l_min_m = 2000.0;                     // paper Eq. 10
  double l_max_m = 20000.0;
};

enum class CurrentSourceKind { files, builtin };
// index: the paper's box at one snapshot; envelope: the hull over every snapshot (both steady);
// varying: every snapshot kept, each with the paper's box, the evaluator following the time
// (docs/scenarios.md "Currents", docs/evaluator.md "Time-varying currents").
enum class CurrentTimeMode { index, envelope, varying };

struct ScenarioCurrents {
  CurrentSourceKind kind = CurrentSourceKind::builtin;
  std::vector<std::string> files;  // resolved paths (relative ones against the scenario's folder)
  std::string east_variable;       // empty: found by standard_name
  std::string north_variable;
  AxisVariableNames axes;          // "axes": coordinate variables the files do not label (lon, lat, depth, time)
  CurrentTimeMode time_mode = CurrentTimeMode::index;
  std::size_t time_index = 0;      // index into the concatenated times of all files
  std::string builtin;             // name of a built-in synthetic field ("paper-map1", ...)
  std::size_t nx = 0;              // local grid cells; 0: as many as the source has in the region
  std::size_t ny = 0;
};

enum class BathymetrySourceKind { file, from_current_fill_mask, mesh, builtin };
// How a geographic seabed is resampled on the regular local grid (docs/scenarios.md):
// conservative_max never puts the seabed below the source surface; bilinear follows the source.
enum class ResampleMode { conservative_max, bilinear };
// How a mesh file's vertex coordinates are read (docs/scenarios.md "Mesh seabeds and structures"):
// local: metres in the scenario's local frame (x east, y north, z up, origin at the frame origin);
// geographic: x = longitude deg, y = latitude deg (WGS84), z = elevation m (positive up).
enum class MeshCoordinates { local, geographic };

struct ScenarioBathymetry {
  BathymetrySourceKind kind = BathymetrySourceKind::builtin;
  std::string file;                // file and mesh kinds (resolved path)
  std::string variable;            // empty: elevation / z / ROSE / depth ... (reader's choice)
  // The file kind's format: NetCDF or MEDSLIK-II dtm.bath; absent: detected from the file's first
  // bytes (detect_bathymetry_file_format).
  std::optional<BathymetryFileFormat> format;
  AxisVariableNames axes;          // "axes": lon/lat coordinate variables of an unlabelled NetCDF grid
  std::string builtin;
  ResampleMode resample = ResampleMode::conservative_max;
  std::size_t nx = 0;              // local grid nodes; 0: from the source resolution
  std::size_t ny = 0;
  double land_elevation_m = 10.0;  // elevation given to missing (land) nodes, > 0
  std::vector<std::string> structure_files;  // meshes over the seabed (wrecks, structures), resolved
  MeshCoordinates mesh_coordinates = MeshCoordinates::local;  // of the mesh kind's file and structures
};

struct VehicleLimits {
  double max_pitch_deg = 30.0;
  double min_turning_radius_m = 100.0;
};

struct ScenarioRoute {
  std::size_t free_control_points = 4;
  std::size_t samples = 100;
  // "between_samples": "curve" (the default): the limits and the seabed margin also hold on the
  // continuous curve between the samples (EvaluatorOptions::between_samples), the model the
  // certificate proves; false ("sampled"): on the samples and the legs between them, the paper's
  // model (experiment paper reproduces the paper with it).
  bool check_curve_between_samples = true;
};

// When the vehicle leaves (docs/scenarios.md "Departure time"), seconds since 1970-01-01T00:00:00Z
// (ISO 8601 UTC in the file). Both absent: the first snapshot of the current data. earliest only:
// a fixed departure; earliest < latest: a window in which the planner also chooses the departure.
struct DepartureSpec {
  std::optional<double> earliest_s;
  std::optional<double> latest_s;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source;              // file path or "builtin:<name>"
  GeoBox region;
  double depth_min_m = 0.0;        // shallowest allowed depth of the route
  double depth_max_m = 1500.0;     // deepest allowed depth of the route
  std::optional<double> origin_lon_deg;  // frame origin; absent: centre of the region
  std::optional<double> origin_lat_deg;
  GeoPoint start;
  GeoPoint end;
  double auv_speed_mps = 0.9;
  UncertaintySpec uncertainty;
  std::vector<HazardSpec> hazards;
  ScenarioCurrents currents;
  ScenarioBathymetry bathymetry;
  double seabed_clearance_m = 0.0;
  VehicleLimits vehicle;
  ScenarioRoute route;
  DepartureSpec departure;
  std::string optimiser_json = "{}";  // the optional "optimiser" section, verbatim (validated later)
};

// One validation finding: the JSON path of the field ("hazards[2].l_max_m", "" for the root) and
// what was expected.
struct ScenarioIssue {
  std::string field;
  std::string message;
};

// All problems of a scenario text at once: JSON syntax, the schema (types, ranges, unknown and
// missing fields) and the semantic rules (ordering of bounds, positions inside the region, source
// fields that belong together, files that exist). Empty when the scenario is valid.
std::vector<ScenarioIssue> validate_scenario_text(std::string_view json_text, std::string_view base_dir = {});

// Parse and validate. On failure the error is invalid_scenario (or file_not_found); its message
// lists every issue as "field: message" separated by "; ", its field is the first issue's path.
Expected<Scenario> parse_scenario(std::string_view json_text, std::string_view source_name = "scenario",
                                  std::string_view base_dir = {});
// A path to a JSON file, or the name of a built-in ("paper-map1", "builtin:paper-map1").
Expected<Scenario> load_scenario(const std::string& path_or_builtin);

// MOSBOA's deterministic baseline of a scenario (section 3.5): uncertainty disabled.
Scenario without_uncertainty(Scenario scenario);

// The JSON Schema (draft 7) the validator uses; docs/scenario.schema.json holds the same text.
std::string_view scenario_schema_text() noexcept;

}  // namespace auvplan
