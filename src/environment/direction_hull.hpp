// Internal: the smallest arc of the circle containing a set of direction arcs (a hull of
// directions for interval currents), as an Interval of radians of width <= 2 pi.
#pragma once

#include <vector>

#include "auvplan/geometry/interval.hpp"

namespace auvplan::detail {

class DirectionHull {
 public:
  // An arc from lo_rad counter-clockwise to hi_rad (hi >= lo; width >= 2 pi is the full circle).
  void add(double lo_rad, double hi_rad);
  [[nodiscard]] bool empty() const noexcept { return arcs_.empty() && !full_; }
  // Forget every arc, keeping the storage (for reuse in a loop).
  void clear() noexcept {
    arcs_.clear();
    full_ = false;
  }
  // The hull, lo in (-pi, pi], rounded outward; the full circle is [-pi, pi].
  [[nodiscard]] Interval hull() const;

 private:
  struct Arc {
    double start;  // in [0, 2 pi)
    double width;
  };
  std::vector<Arc> arcs_;
  bool full_ = false;
};

}  // namespace auvplan::detail
