// NetcdfFileSummary: what a NetCDF file holds and how auvplan would read it, for
// `auvplan inspect FILE.nc` (variables, dimensions, detected axes, units, fill values, packing,
// region, time range, and which variables would be read as currents / bathymetry and why).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

struct NetcdfDimensionSummary {
  std::string name;
  std::size_t length = 0;
  bool unlimited = false;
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
  std::vector<std::string> assumptions;  // what a reader would assume (missing units, ...)
  std::vector<std::string> problems;     // what would stop a reader (the error it would give)

  // A human-readable report (several lines, ending in a newline).
  [[nodiscard]] std::string to_text() const;
};

Expected<NetcdfFileSummary> describe_netcdf_file(const std::string& path);

}  // namespace auvplan
