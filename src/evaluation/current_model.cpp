// Current boxes per cell and over time windows (docs/evaluator.md "Currents and time").
#include "auvplan/evaluation/current_model.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "auvplan/geometry/interval_math.hpp"

namespace auvplan {

CurrentBox current_box_over_window(const CurrentGrid& grid, std::size_t k, std::size_t j, std::size_t i,
                                   const Interval& window_s) noexcept {
  const std::size_t nt = grid.nt();
  if (nt <= 1) {
    const CurrentCell& c = grid.cell(0, k, j, i);
    return {c.speed_mps, c.direction_rad, c.valid};
  }
  const Interval two_pi = Interval(2.0) * interval_pi();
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
    // Unwrap the arc to the turn nearest the reference before taking the hull (rigorous shift).
    const double turns = std::nearbyint((reference_rad - c.direction_rad.midpoint()) / (2.0 * std::numbers::pi));
    const Interval shift = Interval(turns) * two_pi;
    const Interval lo = Interval(c.direction_rad.lo()) + shift;
    const Interval hi = Interval(c.direction_rad.hi()) + shift;
    hull.direction_rad = auvplan::hull(hull.direction_rad, Interval(lo.lo(), hi.hi()));
  }
  return hull;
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
  return model;
}

}  // namespace auvplan
