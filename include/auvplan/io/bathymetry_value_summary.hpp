// What the values of a bathymetry say, for `auvplan inspect`: the elevation range and how much of
// the grid is land (elevation at or above sea level, or missing: the fill of a GEBCO cut, the 9999
// of a MEDSLIK-II dtm.bath), as the planner would see it after reading.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "auvplan/config.hpp"
#include "auvplan/environment/geo_data.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

struct BathymetryValueSummary {
  std::size_t nodes = 0;
  std::size_t missing = 0;                // NaN after reading (fill, missing_value, 9999 of a dtm.bath)
  std::size_t at_or_above_sea_level = 0;  // elevation >= 0 m
  std::optional<double> min_elevation_m;  // over the nodes with a value
  std::optional<double> max_elevation_m;

  // (missing + at_or_above_sea_level) / nodes: the share the planner takes as land.
  [[nodiscard]] double land_share() const noexcept;
  // One line: "elevation -4952 .. -1 m (positive up); land 23.4 % of 2401 nodes (...)".
  [[nodiscard]] std::string to_text() const;
};

BathymetryValueSummary summarise_bathymetry_values(const GeoBathymetry& bathymetry);

// `auvplan inspect` of a MEDSLIK-II dtm.bath: the header, the grid, the depth range and the land
// share, and the assumptions of the reader (several lines, ending in a newline). Errors are those of
// read_medslik_bathymetry.
Expected<std::string> describe_medslik_bathymetry_file(const std::string& path);

}  // namespace auvplan
