// CurrentModel: the evaluator's pre-processed view of a CurrentGrid (immutable, shared by threads).
//
// For every spatial cell it holds the current box the evaluator uses and the cosines and sines of
// its direction bounds, enclosed once at set-up. Time: a leg entered during the arrival window
// [t-, t+] meets in each cell the hull of that cell's boxes over the snapshots that can be in force
// while it is there (issue 11). current_box_over_window() is that lookup; with one snapshot it
// returns the snapshot. Until the evaluator propagates arrival windows (issue 11), a grid with
// several snapshots is pre-processed with the window "all time" (the hull over every snapshot),
// which is conservative for every time-varying realisation consistent with the data.
#pragma once

#include <cstddef>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/current_grid.hpp"
#include "auvplan/evaluation/ground_speed.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan {

struct CurrentBox {
  Interval speed_mps;      // magnitude range, lo >= 0
  Interval direction_rad;  // direction range (towards, counter-clockwise from east), width <= 2 pi + rounding
  bool valid = false;      // false if any snapshot that can be in force is invalid (land, seabed)
};

// Snapshot s is in force on [b_s, b_{s+1}) with b_s = (t_{s-1} + t_s) / 2, b_0 = -inf,
// b_nt = +inf (nearest-snapshot rule). Returns the hull of the boxes of every snapshot whose
// support can meet `window_s` (boundaries treated conservatively); direction arcs are unwrapped
// about the first such snapshot before taking the hull. With nt == 1 it is the snapshot itself.
// Preconditions: indices in range, times_s strictly increasing, window_s not empty.
CurrentBox current_box_over_window(const CurrentGrid& grid, std::size_t k, std::size_t j, std::size_t i,
                                   const Interval& window_s) noexcept;

class CurrentModel {
 public:
  // Validates the grid: edges strictly increasing and finite (>= 2 each), at least one snapshot,
  // cells.size() == nt * nz * ny * nx, every valid cell with finite speed lo >= 0 and direction.
  static Expected<CurrentModel> create(const CurrentGrid& grid);

  [[nodiscard]] std::size_t nx() const noexcept { return nx_; }
  [[nodiscard]] std::size_t ny() const noexcept { return ny_; }
  [[nodiscard]] std::size_t nz() const noexcept { return nz_; }
  [[nodiscard]] const std::vector<double>& x_edges_m() const noexcept { return x_edges_; }
  [[nodiscard]] const std::vector<double>& y_edges_m() const noexcept { return y_edges_; }
  [[nodiscard]] const std::vector<double>& z_edges_m() const noexcept { return z_edges_; }
  [[nodiscard]] std::size_t cell_count() const noexcept { return trig_.size(); }
  [[nodiscard]] std::size_t index(std::size_t i, std::size_t j, std::size_t k) const noexcept {
    return (k * ny_ + j) * nx_ + i;
  }
  [[nodiscard]] const CurrentBoxTrig& trig(std::size_t cell) const noexcept { return trig_[cell]; }
  [[nodiscard]] const PlainCurrentBox& plain(std::size_t cell) const noexcept { return plain_[cell]; }
  [[nodiscard]] const CurrentBox& box(std::size_t cell) const noexcept { return box_[cell]; }
  [[nodiscard]] bool time_varying() const noexcept { return time_varying_; }

 private:
  CurrentModel() = default;
  std::size_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<double> x_edges_, y_edges_, z_edges_;
  std::vector<CurrentBoxTrig> trig_;
  std::vector<PlainCurrentBox> plain_;
  std::vector<CurrentBox> box_;
  bool time_varying_ = false;
};

}  // namespace auvplan
