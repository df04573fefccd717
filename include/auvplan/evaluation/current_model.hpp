// CurrentModel: the evaluator's pre-processed view of a CurrentGrid (immutable, shared by threads).
//
// For every spatial cell it holds the current box the evaluator uses and the cosines and sines of
// its direction bounds, enclosed once at set-up. Time (docs/evaluator.md "Time-varying
// currents"): the field is piecewise constant in time, snapshot s being in force on
// [b_s, b_{s+1}) with b_s = (t_{s-1} + t_s) / 2 (nearest-snapshot rule; the first and last
// snapshots persist before and after the data). A leg entered during the arrival window [t-, t+]
// meets in each cell the hull of that cell's boxes over the snapshots that can be in force while it
// is there. The model pre-computes the trig boxes of every snapshot and of every pair of
// consecutive snapshots (the windows of legs shorter than the snapshot spacing); longer spans are
// hulled on demand, without allocation. trig(cell) / box(cell) / plain(cell) are the hull over
// every snapshot (time-independent users: certification, the plain twin); with one snapshot all of
// these are that snapshot.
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

// The hull of boxes[0 .. count - 1] (count >= 1): speed hull, validity the conjunction, direction
// arcs unwrapped to the turn nearest the first box's arc (shifts by 2 pi n enclosed) and hulled.
CurrentBox hull_of_boxes(const CurrentBox* boxes, std::size_t count, std::size_t stride) noexcept;

// The snapshots [first, last] that can be in force during a time window.
struct SnapshotSpan {
  std::size_t first = 0;
  std::size_t last = 0;
};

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

  // Time axis. snapshot_count() >= 1; times in seconds since 1970-01-01T00:00:00Z.
  [[nodiscard]] std::size_t snapshot_count() const noexcept { return times_.size(); }
  [[nodiscard]] const std::vector<double>& times_s() const noexcept { return times_; }
  // Every snapshot whose support can meet [window.lo, window.hi] (support boundaries enclosed, so
  // a snapshot is left out only when it is certainly not in force anywhere in the window).
  [[nodiscard]] SnapshotSpan snapshots_over(const Interval& window_s) const noexcept;
  // The snapshot in force at time t (plain doubles: the boundary as the rounded midpoint, which lies
  // inside the enclosure the rigorous lookup uses). For realisations.
  [[nodiscard]] std::size_t snapshot_at(double t_s) const noexcept;
  // Start of the support of snapshot s + 1 as a plain double (+inf for the last snapshot).
  [[nodiscard]] double support_end_s(std::size_t s) const noexcept;
  // The trig box of `cell` over the snapshots of `span` (hull): a pre-computed one when the span
  // has one or two snapshots, else computed into `scratch` (returned). No allocation.
  [[nodiscard]] const CurrentBoxTrig& trig_over(std::size_t cell, SnapshotSpan span,
                                                CurrentBoxTrig& scratch) const noexcept;
  // The box of `cell` at snapshot s (s < snapshot_count()).
  [[nodiscard]] const CurrentBox& snapshot_box(std::size_t s, std::size_t cell) const noexcept {
    return snapshot_box_.empty() ? box_[cell] : snapshot_box_[s * trig_.size() + cell];
  }

 private:
  CurrentModel() = default;
  std::size_t nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<double> x_edges_, y_edges_, z_edges_;
  std::vector<CurrentBoxTrig> trig_;
  std::vector<PlainCurrentBox> plain_;
  std::vector<CurrentBox> box_;
  bool time_varying_ = false;
  std::vector<double> times_;
  std::vector<double> boundary_lo_, boundary_hi_, boundary_mid_;  // b_s for s = 1 .. nt-1, at [s - 1]
  std::vector<CurrentBox> snapshot_box_;                          // nt * cells (empty when nt == 1)
  std::vector<CurrentBoxTrig> snapshot_trig_;                     // nt * cells (empty when nt == 1)
  std::vector<CurrentBoxTrig> pair_trig_;  // (nt - 1) * cells: hull of snapshots s and s + 1
  struct SpanBox {
    double speed_lo, speed_hi, dir_lo, dir_hi, dir_mid;
    bool valid;
  };
  std::vector<SpanBox> span_boxes_;  // cells * nt, cell-major: the boxes trig_over hulls
  bool sorted_boundaries_ = false;   // boundary enclosures non-decreasing: binary search
};

}  // namespace auvplan
