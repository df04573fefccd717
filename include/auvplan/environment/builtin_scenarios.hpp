// Built-in scenarios that need no data files: the paper's two settings (docs/design/algorithms.md#sec-8-1)
// on documented synthetic seabeds and layered current fields (docs/scenarios.md, "Built-in maps").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

struct BuiltinScenarioInfo {
  std::string name;
  std::string description;  // one line
};

// The embedded default is the first entry ("paper-map1").
std::vector<BuiltinScenarioInfo> list_builtin_scenarios();
inline constexpr std::string_view kDefaultScenarioName = "paper-map1";

// "paper-map1", "paper-map2", and their deterministic baselines "paper-map1-mosboa",
// "paper-map2-mosboa"; invalid_argument for an unknown name (the message lists the known ones).
Expected<Scenario> builtin_scenario(std::string_view name);

// The synthetic fields, in normalised region coordinates (xi, eta) in [0, 1]^2 (xi east, eta
// north across the local region box); exposed for tests and figures.
struct SyntheticCurrent {
  double east_mps = 0.0;  // local x
  double north_mps = 0.0; // local y
};
// Seabed elevation (m, positive up) of the named built-in field; NaN for an unknown name.
double synthetic_seabed_elevation_m(std::string_view field, double xi, double eta);
// Current at (xi, eta) and depth (m, positive down), given the local seabed elevation there.
SyntheticCurrent synthetic_current(std::string_view field, double xi, double eta, double depth_m,
                                   double seabed_elevation_m);
// The 24 depth levels (m, positive down) of the built-in current grids (docs/design/algorithms.md#sec-8-1).
const std::vector<double>& builtin_depth_levels_m();

}  // namespace auvplan
