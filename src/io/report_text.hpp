// Numbers as `auvplan inspect` prints them (netcdf_file_summary.cpp, bathymetry_value_summary.cpp).
#pragma once

#include <cstddef>
#include <ios>
#include <sstream>
#include <string>

namespace auvplan::io::detail {

// "12.5 %": part of whole, one decimal; "0.0 %" for an empty whole.
inline std::string percent_text(std::size_t part, std::size_t whole) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << (whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole)) << " %";
  return s.str();
}

}  // namespace auvplan::io::detail
