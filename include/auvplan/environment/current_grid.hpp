// CurrentGrid: the interval current field on a regular grid in the local frame, as the evaluator
// consumes it. Built by the environment layer from NetCDF files or the built-in scenarios.
//
// Each cell (current_cell.hpp) holds the nominal horizontal current and the box of possible
// currents: magnitude in [speed_lo, speed_hi] (m/s, >= 0) and direction in [direction_lo,
// direction_hi] (radians, the direction the water flows TOWARDS, counter-clockwise from east, the
// interval may extend past +-pi; a width of 2 pi or more means every direction). The current has no
// vertical component (paper Eq. 1-4). A cell that is land or under the seabed in the source data is
// marked invalid.
//
// Storage and precision (packed_current_cells.hpp, docs/data.md "What the current grid stores"):
// 24 bytes and one bit per cell, the six numbers in binary32. Box bounds are rounded OUTWARD (lower
// bounds down, upper bounds up), so the stored box contains the box the builder computed in double
// and is at most one float ulp (2^-24 relative) wider at each end; the nominal vector is rounded to
// nearest. cell() returns the decoded CurrentCell (exact doubles of the stored floats); cells.set()
// writes one.
//
// Time: times_s holds one or more snapshot times (seconds since the scenario epoch, strictly
// increasing); a single snapshot means a steady field. Cell (t, k, j, i) is at
// index ((t * nz + k) * ny + j) * nx + i.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/current_cell.hpp"
#include "auvplan/environment/packed_current_cells.hpp"

namespace auvplan {

struct CurrentGrid {
  // Cell boundaries along each axis, strictly increasing, metres in the local frame (z up, so
  // z_edges_m runs from the deepest boundary, negative, up to 0 at the surface).
  std::vector<double> x_edges_m;
  std::vector<double> y_edges_m;
  std::vector<double> z_edges_m;
  std::vector<double> times_s;  // >= 1 snapshot
  PackedCurrentCells cells;

  [[nodiscard]] std::size_t nx() const noexcept { return x_edges_m.empty() ? 0 : x_edges_m.size() - 1; }
  [[nodiscard]] std::size_t ny() const noexcept { return y_edges_m.empty() ? 0 : y_edges_m.size() - 1; }
  [[nodiscard]] std::size_t nz() const noexcept { return z_edges_m.empty() ? 0 : z_edges_m.size() - 1; }
  [[nodiscard]] std::size_t nt() const noexcept { return times_s.size(); }
  [[nodiscard]] std::size_t index(std::size_t t, std::size_t k, std::size_t j, std::size_t i) const noexcept {
    return ((t * nz() + k) * ny() + j) * nx() + i;
  }
  [[nodiscard]] const CurrentCell cell(std::size_t t, std::size_t k, std::size_t j, std::size_t i) const noexcept {
    return cells[index(t, k, j, i)];
  }
  // Bytes held by the grid (cells and axes).
  [[nodiscard]] std::size_t memory_bytes() const noexcept {
    return cells.memory_bytes() +
           sizeof(double) * (x_edges_m.capacity() + y_edges_m.capacity() + z_edges_m.capacity() + times_s.capacity());
  }
};

}  // namespace auvplan
