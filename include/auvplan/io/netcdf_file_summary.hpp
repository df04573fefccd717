// NetcdfFileSummary: what a NetCDF file holds and how auvplan would read it, for
// `auvplan inspect FILE.nc` (variables, dimensions, detected axes, units, fill values, packing,
// region, time range, and which variables would be read as currents / bathymetry and why), and what
// the values say: per data variable the range of valid values and the share of missing ones per
// depth level, per time axis the span in UTC, for a bathymetry the elevation range and land share.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/io/bathymetry_value_summary.hpp"

namespace auvplan {

struct NetcdfDimensionSummary {
  std::string name;
  std::size_t length = 0;
  bool unlimited = false;
};

// The values of one depth level of a variable (all times together).
struct NetcdfLevelShare {
  std::string level;  // the depth coordinate's value and units ("10 m"), or "level 3"
  std::size_t values = 0;
  std::size_t missing = 0;
};

// The values of a data variable as a reader decodes them: missing = _FillValue, missing_value,
// outside valid_range / valid_min / valid_max, or NaN; min and max over the others, unpacked
// (scale_factor, add_offset), in the variable's own units.
struct NetcdfValueStatistics {
  std::size_t values = 0;
  std::size_t missing = 0;
  std::optional<double> min;
  std::optional<double> max;
  std::vector<NetcdfLevelShare> levels;  // when the variable has a vertical axis of length > 1
};

struct NetcdfVariableSummary {
  std::string name;
  std::string type;                     // "short", "float", ...
  std::vector<std::string> dimensions;  // storage order
  std::string standard_name;
  std::string long_name;
  std::string units;
  std::optional<double> fill_value;     // _FillValue (raw)
  std::optional<double> missing_value;  // missing_value (raw)
  bool packed = false;
  double scale_factor = 1.0;
  double add_offset = 0.0;
  std::string axis_role;  // for coordinate variables: "longitude", "vertical", ...; else empty
  std::string axis_reason;
  std::optional<NetcdfValueStatistics> values;  // data variables (not coordinates), when scanned
  std::string values_note;                      // why the values were not scanned, if not
  std::optional<double> first_time_s;           // time coordinates: the span, seconds since 1970Z
  std::optional<double> last_time_s;
};

struct NetcdfFileSummary {
  std::string path;
  std::string format;
  std::vector<NetcdfDimensionSummary> dimensions;
  std::vector<NetcdfVariableSummary> variables;
  std::vector<std::string> global_attributes;  // "name = value" for title, source, institution, Conventions, ...

  std::optional<double> min_lon_deg, max_lon_deg, min_lat_deg, max_lat_deg;
  std::optional<double> first_time_s, last_time_s;  // seconds since 1970-01-01Z
  std::size_t time_count = 0;
  std::vector<double> depths_m;  // of the current variables' vertical axis, positive down

  // How auvplan would read it; empty when nothing would be read as that role.
  std::string current_variables;   // "uo, vo"
  std::string current_reason;
  std::string bathymetry_variable;
  std::string bathymetry_reason;
  std::optional<BathymetryValueSummary> bathymetry_values;  // of the bathymetry variable, as read
  std::vector<std::string> assumptions;  // what a reader would assume (missing units, ...)
  std::vector<std::string> problems;     // what would stop a reader (the error it would give)

  // A human-readable report (several lines, ending in a newline).
  [[nodiscard]] std::string to_text() const;
};

// Variables with more values than this are described without scanning their values.
inline constexpr std::size_t kMaxInspectedValues = 400'000'000;

Expected<NetcdfFileSummary> describe_netcdf_file(const std::string& path);

}  // namespace auvplan
