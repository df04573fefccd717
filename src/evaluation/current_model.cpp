// Current boxes per cell and over time windows (docs/evaluator.md "Currents and time").
#include "auvplan/evaluation/current_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "auvplan/geometry/interval_math.hpp"

namespace auvplan {

namespace {
// Direction arc of `c` shifted by 2 pi n to the turn nearest `reference_rad` (rigorous shift).
Interval unwrap_arc(const Interval& direction_rad, double reference_rad) noexcept {
  const double turns = std::nearbyint((reference_rad - direction_rad.midpoint()) / (2.0 * std::numbers::pi));
  if (turns == 0.0) return direction_rad;
  const Interval shift = Interval(turns) * (Interval(2.0) * interval_pi());
  const Interval lo = Interval(direction_rad.lo()) + shift;
  const Interval hi = Interval(direction_rad.hi()) + shift;
  return {lo.lo(), hi.hi()};
}
}  // namespace

CurrentBox hull_of_boxes(const CurrentBox* boxes, std::size_t count, std::size_t stride) noexcept {
  CurrentBox hull = boxes[0];
  const double reference_rad = boxes[0].direction_rad.midpoint();
  for (std::size_t n = 1; n < count; ++n) {
    const CurrentBox& c = boxes[n * stride];
    hull.valid = hull.valid && c.valid;
    hull.speed_mps = auvplan::hull(hull.speed_mps, c.speed_mps);
    hull.direction_rad = auvplan::hull(hull.direction_rad, unwrap_arc(c.direction_rad, reference_rad));
  }
  return hull;
}

CurrentBox current_box_over_window(const CurrentGrid& grid, std::size_t k, std::size_t j, std::size_t i,
                                   const Interval& window_s) noexcept {
  const std::size_t nt = grid.nt();
  if (nt <= 1) {
    const CurrentCell& c = grid.cell(0, k, j, i);
    return {c.speed_mps, c.direction_rad, c.valid};
  }
  CurrentBox hull;
  bool first = true;
  double reference_rad = 0.0;
  for (std::size_t s = 0; s < nt; ++s) {
    // Support of snapshot s: [b_s, b_{s+1}); the boundaries enclosed as intervals.
    const bool starts_before_window_end =
        s == 0 || (Interval(0.5) * (Interval(grid.times_s[s - 1]) + Interval(grid.times_s[s]))).lo() <= window_s.hi();
    const bool ends_after_window_start =
        s + 1 == nt ||
        (Interval(0.5) * (Interval(grid.times_s[s]) + Interval(grid.times_s[s + 1]))).hi() >= window_s.lo();
    if (!starts_before_window_end || !ends_after_window_start) continue;
    const CurrentCell& c = grid.cell(s, k, j, i);
    if (first) {
      hull = {c.speed_mps, c.direction_rad, c.valid};
      reference_rad = c.direction_rad.midpoint();
      first = false;
      continue;
    }
    hull.valid = hull.valid && c.valid;
    hull.speed_mps = auvplan::hull(hull.speed_mps, c.speed_mps);
    hull.direction_rad = auvplan::hull(hull.direction_rad, unwrap_arc(c.direction_rad, reference_rad));
  }
  return hull;
}

SnapshotSpan CurrentModel::snapshots_over(const Interval& window_s) const noexcept {
  const std::size_t nt = times_.size();
  SnapshotSpan span{0, nt - 1};
  // first: the smallest s whose support can end after the window starts (b_{s+1}.hi >= lo).
  while (span.first + 1 < nt && boundary_hi_[span.first] < window_s.lo()) ++span.first;
  // last: the largest s whose support can start before the window ends (b_s.lo <= hi).
  while (span.last > span.first && boundary_lo_[span.last - 1] > window_s.hi()) --span.last;
  return span;
}

std::size_t CurrentModel::snapshot_at(double t_s) const noexcept {
  std::size_t s = 0;
  while (s + 1 < times_.size() && boundary_mid_[s] <= t_s) ++s;
  return s;
}

double CurrentModel::support_end_s(std::size_t s) const noexcept {
  return s + 1 < times_.size() ? boundary_mid_[s] : std::numeric_limits<double>::infinity();
}

const CurrentBoxTrig& CurrentModel::trig_over(std::size_t cell, SnapshotSpan span,
                                              CurrentBoxTrig& scratch) const noexcept {
  if (snapshot_trig_.empty()) return trig_[cell];
  const std::size_t cells = trig_.size();
  if (span.first == span.last) return snapshot_trig_[span.first * cells + cell];
  if (span.last == span.first + 1) return pair_trig_[span.first * cells + cell];
  if (span.first == 0 && span.last + 1 == times_.size()) return trig_[cell];
  const CurrentBox box =
      hull_of_boxes(&snapshot_box_[span.first * cells + cell], span.last - span.first + 1, cells);
  scratch = make_current_box_trig(box.speed_mps, box.direction_rad, box.valid);
  return scratch;
}

namespace {
Expected<void> check_edges(const std::vector<double>& edges, const char* field) {
  if (edges.size() < 2) return fail(ErrorCode::invalid_data, "at least two cell edges are required", "CurrentGrid", field);
  for (std::size_t n = 0; n < edges.size(); ++n) {
    if (!std::isfinite(edges[n])) return fail(ErrorCode::non_finite_input, "cell edge is not finite", "CurrentGrid", field);
    if (n > 0 && !(edges[n] > edges[n - 1])) {
      return fail(ErrorCode::invalid_data, "cell edges must be strictly increasing (index " + std::to_string(n) + ")",
                  "CurrentGrid", field);
    }
  }
  return {};
}
}  // namespace

Expected<CurrentModel> CurrentModel::create(const CurrentGrid& grid) {
  if (auto ok = check_edges(grid.x_edges_m, "x_edges_m"); !ok) return Unexpected(ok.error());
  if (auto ok = check_edges(grid.y_edges_m, "y_edges_m"); !ok) return Unexpected(ok.error());
  if (auto ok = check_edges(grid.z_edges_m, "z_edges_m"); !ok) return Unexpected(ok.error());
  if (grid.nt() == 0) return fail(ErrorCode::invalid_data, "at least one snapshot time is required", "CurrentGrid", "times_s");
  for (std::size_t s = 1; s < grid.nt(); ++s) {
    if (!(grid.times_s[s] > grid.times_s[s - 1]) || !std::isfinite(grid.times_s[s])) {
      return fail(ErrorCode::invalid_data, "snapshot times must be finite and strictly increasing", "CurrentGrid", "times_s");
    }
  }
  const std::size_t spatial = grid.nx() * grid.ny() * grid.nz();
  if (grid.cells.size() != spatial * grid.nt()) {
    return fail(ErrorCode::invalid_data,
                "cells.size() must be nt * nz * ny * nx = " + std::to_string(spatial * grid.nt()) + ", got " +
                    std::to_string(grid.cells.size()),
                "CurrentGrid", "cells");
  }
  for (std::size_t n = 0; n < grid.cells.size(); ++n) {
    const CurrentCell& c = grid.cells[n];
    if (!c.valid) continue;
    if (!c.speed_mps.is_finite() || !c.direction_rad.is_finite() || c.speed_mps.lo() < 0.0 ||
        c.speed_mps.lo() > c.speed_mps.hi() || c.direction_rad.lo() > c.direction_rad.hi()) {
      return fail(ErrorCode::invalid_data, "a valid cell needs finite speed (lo >= 0) and direction intervals",
                  "CurrentGrid", "cells[" + std::to_string(n) + "]");
    }
  }
  CurrentModel model;
  model.nx_ = grid.nx();
  model.ny_ = grid.ny();
  model.nz_ = grid.nz();
  model.x_edges_ = grid.x_edges_m;
  model.y_edges_ = grid.y_edges_m;
  model.z_edges_ = grid.z_edges_m;
  model.time_varying_ = grid.nt() > 1;
  model.times_ = grid.times_s;
  for (std::size_t s = 1; s < grid.nt(); ++s) {
    const Interval b = Interval(0.5) * (Interval(grid.times_s[s - 1]) + Interval(grid.times_s[s]));
    model.boundary_lo_.push_back(b.lo());
    model.boundary_hi_.push_back(b.hi());
    // The plain boundary of realisations: any double inside the enclosure (clamped into it).
    model.boundary_mid_.push_back(std::clamp(0.5 * (grid.times_s[s - 1] + grid.times_s[s]), b.lo(), b.hi()));
  }
  model.trig_.resize(spatial);
  model.plain_.resize(spatial);
  model.box_.resize(spatial);
  for (std::size_t k = 0; k < model.nz_; ++k) {
    for (std::size_t j = 0; j < model.ny_; ++j) {
      for (std::size_t i = 0; i < model.nx_; ++i) {
        const std::size_t cell = model.index(i, j, k);
        const CurrentBox box = current_box_over_window(grid, k, j, i, Interval::entire());
        model.box_[cell] = box;
        model.trig_[cell] = make_current_box_trig(box.speed_mps, box.direction_rad, box.valid);
        PlainCurrentBox& plain = model.plain_[cell];
        plain.valid = box.valid;
        plain.speed_lo_mps = model.trig_[cell].speed_lo_mps;
        plain.speed_hi_mps = model.trig_[cell].speed_hi_mps;
        plain.cos_lo = std::cos(box.direction_rad.lo());
        plain.sin_lo = std::sin(box.direction_rad.lo());
        plain.cos_hi = std::cos(box.direction_rad.hi());
        plain.sin_hi = std::sin(box.direction_rad.hi());
        plain.width_rad = box.direction_rad.hi() - box.direction_rad.lo();
      }
    }
  }
  if (model.time_varying_) {
    // Per snapshot and per pair of consecutive snapshots (docs/evaluator.md "Time-varying currents").
    const std::size_t nt = grid.nt();
    model.snapshot_box_.resize(nt * spatial);
    model.snapshot_trig_.resize(nt * spatial);
    model.pair_trig_.resize((nt - 1) * spatial);
    for (std::size_t s = 0; s < nt; ++s) {
      for (std::size_t cell = 0; cell < spatial; ++cell) {
        const CurrentCell& c = grid.cells[s * spatial + cell];
        CurrentBox& box = model.snapshot_box_[s * spatial + cell];
        box = {c.speed_mps, c.direction_rad, c.valid};
        model.snapshot_trig_[s * spatial + cell] =
            make_current_box_trig(box.speed_mps, box.direction_rad, box.valid);
      }
    }
    for (std::size_t s = 0; s + 1 < nt; ++s) {
      for (std::size_t cell = 0; cell < spatial; ++cell) {
        const CurrentBox box = hull_of_boxes(&model.snapshot_box_[s * spatial + cell], 2, spatial);
        model.pair_trig_[s * spatial + cell] =
            make_current_box_trig(box.speed_mps, box.direction_rad, box.valid);
      }
    }
  }
  return model;
}

}  // namespace auvplan
