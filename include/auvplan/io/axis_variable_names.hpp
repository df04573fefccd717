// Which coordinate variables of a gridded file are the longitude, latitude, depth and time axes,
// for files whose axes do not say it themselves: a GMT/COARDS grid `z(y, x)` whose `x` and `y`
// carry no units, or any axis the CF rules of docs/data.md ("Axes and dimension order") would take
// for another. Each name must be a 1-D variable on one of the data variable's dimensions; the
// scenario field is `bathymetry.axes` / `currents.axes`.
#pragma once

#include <string>

#include "auvplan/config.hpp"

namespace auvplan {

struct AxisVariableNames {
  std::string lon;    // empty: detected
  std::string lat;
  std::string depth;  // currents only (a bathymetry has no vertical axis)
  std::string time;   // currents only

  [[nodiscard]] bool empty() const noexcept { return lon.empty() && lat.empty() && depth.empty() && time.empty(); }
};

}  // namespace auvplan
