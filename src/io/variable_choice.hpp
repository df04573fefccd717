// Which variables of a file auvplan reads as currents or bathymetry, and why: the rules of
// docs/data.md ("Choosing variables"), shared by the readers and `auvplan inspect`.
#pragma once

#include <optional>
#include <string>

#include "auvplan/expected.hpp"
#include "io/netcdf_file.hpp"

namespace auvplan::io::detail {

struct CurrentChoice {
  const NcVariable* east = nullptr;
  const NcVariable* north = nullptr;
  bool grid_relative = false;  // x_/y_ components that need rotation
  std::string reason;
};

// explicit names (both or none), else by standard_name, else by conventional names (uo/vo, ...).
Expected<CurrentChoice> choose_current_variables(const NetcdfFile& file, const std::string& east_name,
                                                 const std::string& north_name);

struct BathymetryChoice {
  const NcVariable* variable = nullptr;
  std::string reason;
};
Expected<BathymetryChoice> choose_bathymetry_variable(const NetcdfFile& file, const std::string& name);

// Sign convention of a bathymetry variable: true = positive up (heights), with the rule used.
bool bathymetry_positive_up(const NcVariable& var, std::string& rule, bool& assumed);

}  // namespace auvplan::io::detail
