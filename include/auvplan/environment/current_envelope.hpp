// Interval currents per cell of the geographic grid, from current data read from files: the box
// of possible currents (speed interval x direction interval) the evaluator plans against.
//
// Two ways (docs/data.md, "Current envelopes", states the rules precisely):
//  (a) current_box_at_time: the paper's box around one chosen time (seed Eq. 1, docs/design/algorithms.md
//      §5.2): speed |c| +- phi with the lower bound clamped at 0 (a speed is a magnitude: the clamp
//      is the physical domain, not a loss of rigour, since no current has a negative speed), and
//      direction atan2(north, east) +- theta.
//  (b) current_envelope_over_times: per cell, the range over a window of times (days of a
//      forecast, members of an ensemble concatenated along time): speed [min, max] over the times,
//      direction the smallest arc of the circle holding every time's direction (found as the
//      complement of the largest gap between the sorted directions, so wrap-around at +-pi is
//      handled), both optionally widened by phi and theta.
// In both, a cell whose speed at some time is at most `calm_speed_mps` gets the full circle of
// directions (the direction of a near-zero vector is set by the data's quantisation, and the flow
// may turn anywhere while it passes through calm), and an arc that would reach 2 pi becomes the
// full circle. A cell missing (NaN) at any time of the window is invalid.
//
// Rigour: the speed and direction of each data vector (as the double the reader produced) are
// enclosed with outward-rounded interval arithmetic (the kernel's Interval, sqrt and atan2), so
// every box contains the exact speed and direction of every data vector it was built from. The
// full circle is [-pi+, pi+] (pi rounded up), one ulp wider than 2 pi.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/current_grid.hpp"
#include "auvplan/environment/geo_data.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

// Per cell (k, j, i) on the grid of the source data: index (k * ny + j) * nx + i. Each CurrentCell
// holds the nominal vector (inside the box), the speed and direction intervals and validity.
struct GeoCurrentEnvelope {
  GeoHorizontalGrid grid;
  std::vector<double> depth_m;    // nz levels, positive down
  std::vector<double> time_s;     // the times the boxes were built from
  std::vector<CurrentCell> cells; // nz * ny * nx
  std::string method;             // how the boxes were computed, with the parameters
  DataProvenance provenance;

  [[nodiscard]] std::size_t index(std::size_t k, std::size_t j, std::size_t i) const noexcept {
    return (k * grid.ny + j) * grid.nx + i;
  }
  [[nodiscard]] const CurrentCell& cell(std::size_t k, std::size_t j, std::size_t i) const noexcept {
    return cells[index(k, j, i)];
  }
};

struct CurrentBoxOptions {
  double speed_halfwidth_mps = 0.05;          // phi (paper: 0.05 m/s)
  double direction_halfwidth_rad = 0.1745329251994329577;  // theta (paper: 10 degrees)
  double calm_speed_mps = 1e-3;               // at or below: direction unconstrained (full circle)
};

struct CurrentEnvelopeOptions {
  std::size_t first_time_index = 0;
  std::optional<std::size_t> time_count;  // nullopt = all times from first_time_index on
  double speed_widening_mps = 0.0;        // phi added on both sides of [min, max] (lower clamped at 0)
  double direction_widening_rad = 0.0;    // theta added on both sides of the arc
  double calm_speed_mps = 1e-3;           // a time at or below this speed makes the direction free
};

// (a) The paper's box around time index `time_index`.
Expected<GeoCurrentEnvelope> current_box_at_time(const GeoCurrentData& data, std::size_t time_index,
                                                 const CurrentBoxOptions& options = {});

// (b) The envelope over a window of times.
Expected<GeoCurrentEnvelope> current_envelope_over_times(const GeoCurrentData& data,
                                                         const CurrentEnvelopeOptions& options = {});

// Whether direction `angle_rad` lies in `direction` modulo 2 pi (the intervals may pass +-pi).
bool direction_in_interval(double angle_rad, const Interval& direction) noexcept;

}  // namespace auvplan
