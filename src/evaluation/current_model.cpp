// Current boxes per cell and over time windows (docs/evaluator.md "Currents and time").
#include "auvplan/evaluation/current_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "auvplan/geometry/interval_math.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {
// The class of the arc [lo, hi] by its enclosed width: the rule of make_current_box_trig
// (ground_speed.cpp), which the test CurrentModelTime.LongSpanHullsEqualTheDirectComputation
// keeps equal.
DirectionArc arc_class(double lo_rad, double hi_rad) noexcept {
  const Interval width = Interval(hi_rad) - Interval(lo_rad);
  const Interval pi = interval_pi();
  const Interval two_pi = Interval(2.0) * pi;
  if (!width.is_finite() || width.hi() >= two_pi.lo()) return DirectionArc::full;
  if (width.hi() < pi.lo()) return DirectionArc::narrow;
  return DirectionArc::wide;
}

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
  const FpEnvironmentGuard guard;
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
  const FpEnvironmentGuard guard;
  const std::size_t nt = grid.nt();
  if (nt <= 1) {
    const CurrentCell c = grid.cell(0, k, j, i);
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
    const CurrentCell c = grid.cell(s, k, j, i);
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
  if (nt == 1) return span;
  if (sorted_boundaries_) {
    // first: the smallest s whose support can end after the window starts (b_{s+1}.hi >= lo);
    // last: the largest s whose support can start before the window ends (b_s.lo <= hi).
    span.first = static_cast<std::size_t>(
        std::lower_bound(boundary_hi_.begin(), boundary_hi_.end(), window_s.lo()) - boundary_hi_.begin());
    const auto starts = static_cast<std::size_t>(
        std::upper_bound(boundary_lo_.begin(), boundary_lo_.end(), window_s.hi()) - boundary_lo_.begin());
    span.last = std::max(span.first, starts);
    return span;
  }
  while (span.first + 1 < nt && boundary_hi_[span.first] < window_s.lo()) ++span.first;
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
  // The turn test (nearbyint) and the arc class round: the default FP environment, whatever the
  // caller's (a nested guard inside evaluate() only reads the control registers).
  const FpEnvironmentGuard guard;
  // Three or more snapshots. When no arc needs a turn of unwrapping (the usual case: directions
  // within pi of the first snapshot's), the hull's bounds are bounds of some snapshots' arcs, as
  // the same doubles, so their cos/sin enclosures are those snapshots' pre-computed ones: the box
  // is exactly what make_current_box_trig(hull_of_boxes(...)) gives, without any sin/cos.
  // The cell's snapshots are contiguous in span_boxes_ (cell-major), for this loop.
  const SpanBox* boxes = &span_boxes_[cell * times_.size()];
  const double reference_rad = boxes[span.first].dir_mid;
  std::size_t lo_at = span.first, hi_at = span.first;
  double speed_lo = boxes[span.first].speed_lo, speed_hi = boxes[span.first].speed_hi;
  double dir_lo = boxes[span.first].dir_lo, dir_hi = boxes[span.first].dir_hi;
  bool valid = boxes[span.first].valid;
  bool unwrapped = true;
  for (std::size_t s = span.first + 1; s <= span.last; ++s) {
    const SpanBox& b = boxes[s];
    // The turn hull_of_boxes would unwrap by is 0 when |difference| < 3 < pi (no division).
    const double d = reference_rad - b.dir_mid;
    if (!(std::fabs(d) < 3.0) && std::nearbyint(d / (2.0 * std::numbers::pi)) != 0.0) {
      unwrapped = false;
      break;
    }
    valid = valid && b.valid;
    speed_lo = std::min(speed_lo, b.speed_lo);
    speed_hi = std::max(speed_hi, b.speed_hi);
    if (b.dir_lo < dir_lo) {
      dir_lo = b.dir_lo;
      lo_at = s;
    }
    if (b.dir_hi > dir_hi) {
      dir_hi = b.dir_hi;
      hi_at = s;
    }
  }
  if (!unwrapped) {
    const CurrentBox box =
        hull_of_boxes(&snapshot_box_[span.first * cells + cell], span.last - span.first + 1, cells);
    scratch = make_current_box_trig(box.speed_mps, box.direction_rad, box.valid);
    return scratch;
  }
  const CurrentBoxTrig& at_lo = snapshot_trig_[lo_at * cells + cell];
  const CurrentBoxTrig& at_hi = snapshot_trig_[hi_at * cells + cell];
  scratch.valid = valid;
  scratch.speed_lo_mps = speed_lo < 0.0 ? 0.0 : speed_lo;
  scratch.speed_hi_mps = speed_hi < scratch.speed_lo_mps ? scratch.speed_lo_mps : speed_hi;
  scratch.cos_lo = at_lo.cos_lo;
  scratch.sin_lo = at_lo.sin_lo;
  scratch.cos_lo_mid = at_lo.cos_lo_mid;
  scratch.sin_lo_mid = at_lo.sin_lo_mid;
  scratch.cos_hi = at_hi.cos_hi;
  scratch.sin_hi = at_hi.sin_hi;
  scratch.cos_hi_mid = at_hi.cos_hi_mid;
  scratch.sin_hi_mid = at_hi.sin_hi_mid;
  scratch.narrow_trig = scratch.cos_lo.width() <= 1e-15 && scratch.sin_lo.width() <= 1e-15 &&
                        scratch.cos_hi.width() <= 1e-15 && scratch.sin_hi.width() <= 1e-15;
  scratch.arc = arc_class(dir_lo, dir_hi);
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
  const FpEnvironmentGuard guard;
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
    const CurrentCell c = grid.cells[n];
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
        const CurrentCell c = grid.cells[s * spatial + cell];
        CurrentBox& box = model.snapshot_box_[s * spatial + cell];
        box = {c.speed_mps, c.direction_rad, c.valid};
        model.snapshot_trig_[s * spatial + cell] =
            make_current_box_trig(box.speed_mps, box.direction_rad, box.valid);
      }
    }
    model.span_boxes_.resize(nt * spatial);
    for (std::size_t cell = 0; cell < spatial; ++cell) {
      for (std::size_t s = 0; s < nt; ++s) {
        const CurrentBox& b = model.snapshot_box_[s * spatial + cell];
        model.span_boxes_[cell * nt + s] = {b.speed_mps.lo(),           b.speed_mps.hi(),
                                            b.direction_rad.lo(),       b.direction_rad.hi(),
                                            b.direction_rad.midpoint(), b.valid};
      }
    }
    model.sorted_boundaries_ = std::is_sorted(model.boundary_lo_.begin(), model.boundary_lo_.end()) &&
                               std::is_sorted(model.boundary_hi_.begin(), model.boundary_hi_.end());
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
