// CurrentCell: one cell of the interval current field, as the evaluator's set-up and the tests
// read it (the decoded value of a CurrentGrid cell; packed_current_cells.hpp says how it is stored).
//
// The nominal horizontal current and the box of possible currents: magnitude in
// [speed_lo, speed_hi] (m/s, >= 0) and direction in [direction_lo, direction_hi] (radians, the
// direction the water flows TOWARDS, counter-clockwise from east; the interval may extend past
// +-pi; a width of 2 pi or more means every direction). The current has no vertical component
// (paper Eq. 1-4). A cell that is land or under the seabed in the source data is invalid.
#pragma once

#include "auvplan/config.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan {

struct CurrentCell {
  double east_mps = 0.0;   // nominal eastward velocity
  double north_mps = 0.0;  // nominal northward velocity
  Interval speed_mps;      // box: magnitude
  Interval direction_rad;  // box: direction (towards), counter-clockwise from east
  bool valid = false;      // false on land / under the seabed / missing in the data
};

}  // namespace auvplan
