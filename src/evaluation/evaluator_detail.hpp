// Helpers shared by the rigorous Evaluator and its plain-double twin (not installed).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "auvplan/environment/environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan::evaluation_detail {

// The cells of one axis that a leg from pa to qa occupies (docs/evaluator.md "Cell coverage").
// start/end are the cells at the two ends, chosen by the direction of travel so that an end point
// lying exactly on an edge belongs to the cell the leg runs in; when pa == qa lies exactly on an
// interior edge the leg runs inside the common face and both cells count (start = end - 1... see
// both_sides).
struct AxisCells {
  std::ptrdiff_t start = 0;
  std::ptrdiff_t end = 0;
  bool both_sides = false;  // pa == qa on an interior edge: cells start and start + 1 both apply
  bool inside = true;
};

// Largest i with edges[i] <= v (-1 if none), found by walking from a hint (consecutive sample
// points are a cell or two apart, so the walk is a step or two).
inline std::ptrdiff_t last_at_or_below(const std::vector<double>& edges, double v, std::ptrdiff_t hint) noexcept {
  const auto size = static_cast<std::ptrdiff_t>(edges.size());
  std::ptrdiff_t i = std::clamp<std::ptrdiff_t>(hint, -1, size - 1);
  while (i + 1 < size && edges[static_cast<std::size_t>(i + 1)] <= v) ++i;
  while (i >= 0 && edges[static_cast<std::size_t>(i)] > v) --i;
  return i;
}
// The cells of one axis that a leg from pa to qa occupies, from its end points' cells, looked up
// once per sample point: at_or_below_p / at_or_below_q = last_at_or_below(edges, pa / qa, .) (a
// pure function of the value; the hint only shortens the walk). The largest i with edges[i] < v
// differs from it only for a value exactly on an edge (below_from_at_or_below). Tested against a
// linear-scan oracle of these rules (EvaluatorDetail.LocateFromPointCellsFollowsTheCellRules).
inline std::ptrdiff_t below_from_at_or_below(const std::vector<double>& edges, double v,
                                             std::ptrdiff_t at_or_below) noexcept {
  return at_or_below >= 0 && edges[static_cast<std::size_t>(at_or_below)] == v ? at_or_below - 1 : at_or_below;
}
inline AxisCells locate_axis_from_points(const std::vector<double>& edges, double pa, double qa,
                                         std::ptrdiff_t at_or_below_p, std::ptrdiff_t at_or_below_q) noexcept {
  AxisCells out;
  const double first = edges.front();
  const double last = edges.back();
  const auto n = static_cast<std::ptrdiff_t>(edges.size()) - 1;  // number of cells
  if (qa > pa) {
    if (pa < first || qa > last) { out.inside = false; return out; }
    out.start = at_or_below_p;
    out.end = below_from_at_or_below(edges, qa, at_or_below_q);
  } else if (qa < pa) {
    if (qa < first || pa > last) { out.inside = false; return out; }
    out.start = below_from_at_or_below(edges, pa, at_or_below_p);
    out.end = at_or_below_q;
  } else {
    if (pa < first || pa > last) { out.inside = false; return out; }
    std::ptrdiff_t i = at_or_below_p;
    if (i >= n) i = n - 1;  // on the last edge
    if (edges[static_cast<std::size_t>(i)] == pa && i > 0) {
      out.start = out.end = i - 1;
      out.both_sides = true;
    } else {
      out.start = out.end = i;
    }
  }
  return out;
}

// A view of a gridded seabed (node elevations, z up): used to decide rigorously whether a leg
// lies over the grid before asking the kernel for its clearance. node_x_m / node_y_m hold the
// enclosures [lo, hi] of the node coordinates origin + i * spacing (interleaved lo, hi), tabulated
// once by the Evaluator (node_coordinate below) instead of two interval products per leg.
struct SeabedGridView {
  double origin_x_m = 0.0, origin_y_m = 0.0;
  double inverse_spacing_x = 1.0, inverse_spacing_y = 1.0;  // 1 / spacing (rounded; a search hint only)
  std::size_t nx = 0, ny = 0;  // nodes
  const double* elevation_m = nullptr;
  const double* node_x_m = nullptr;  // 2 nx values
  const double* node_y_m = nullptr;  // 2 ny values
  [[nodiscard]] double node(std::size_t i, std::size_t j) const noexcept { return elevation_m[j * nx + i]; }
};

// Node coordinate origin + i * spacing, enclosed.
inline Interval node_coordinate(double origin, double spacing, std::size_t i) noexcept {
  return Interval(origin) + Interval(static_cast<double>(i)) * Interval(spacing);
}

// The table SeabedGridView::node_*_m of one axis: lo, hi of node_coordinate for every node.
inline std::vector<double> node_coordinate_table(double origin, double spacing, std::size_t nodes) {
  std::vector<double> table(2 * nodes);
  for (std::size_t i = 0; i < nodes; ++i) {
    const Interval c = node_coordinate(origin, spacing, i);
    table[2 * i] = c.lo();
    table[2 * i + 1] = c.hi();
  }
  return table;
}

// Cells [first, last] of one axis whose closed extent can meet [lo, hi] (rigorous: node
// coordinates are enclosed, `node` is that axis's table); false when [lo, hi] is not provably
// within the grid. The result is first = the largest cell whose upper node enclosure lies below
// lo (else 0) and last = the largest cell from first whose lower node enclosure is <= hi: the
// walks below find it from any start, so the start is only a guess (the scaled coordinate,
// truncated; no division or floor needed).
inline bool cell_range(double origin, double inverse_spacing, std::size_t nodes, const double* node, double lo,
                       double hi, std::size_t& first, std::size_t& last) noexcept {
  auto node_lo = [&](std::size_t i) { return node[2 * i]; };
  auto node_hi = [&](std::size_t i) { return node[2 * i + 1]; };
  if (!(lo >= origin) || !(node_lo(nodes - 1) >= hi)) return false;
  const std::size_t cells = nodes - 1;
  const double last_cell = static_cast<double>(cells - 1);
  auto clamp_cell = [&](double v) {
    const double f = (v - origin) * inverse_spacing;  // >= 0 here up to rounding
    return f >= last_cell ? cells - 1 : (f > 0.0 ? static_cast<std::size_t>(f) : std::size_t{0});
  };
  first = clamp_cell(lo);
  while (first > 0 && node_hi(first) >= lo) --first;
  while (first + 1 < cells && node_hi(first + 1) < lo) ++first;
  last = std::max(first, clamp_cell(hi));
  while (last + 1 < cells && node_lo(last + 1) <= hi) ++last;
  while (last > first && node_lo(last) > hi) --last;
  return true;
}

// H(d) of seed Eq. 10 (docs/design/algorithms.md#sec-6), non-increasing in d: an upper bound from a lower
// bound of d and a lower bound from an upper bound of d.
inline double danger_upper(double distance_lo, double l_min, double l_max) noexcept {
  if (distance_lo <= l_min) return 1.0;
  if (distance_lo >= l_max) return 0.0;
  const double v = ((Interval(l_max) - Interval(distance_lo)) / (Interval(l_max) - Interval(l_min))).hi();
  return std::min(1.0, v);
}
inline double danger_lower(double distance_hi, double l_min, double l_max) noexcept {
  if (distance_hi <= l_min) return 1.0;
  if (distance_hi >= l_max) return 0.0;
  const double v = ((Interval(l_max) - Interval(distance_hi)) / (Interval(l_max) - Interval(l_min))).lo();
  return std::max(0.0, v);
}
inline double danger_plain(double distance, double l_min, double l_max) noexcept {
  if (distance <= l_min) return 1.0;
  if (distance >= l_max) return 0.0;
  return (l_max - distance) / (l_max - l_min);
}

// Plain squared distance from o to the segment a -> a + v, with inv_vv = 1 / |v|^2 (0 for v = 0).
inline double plain_squared_distance(const Vec3& o, const Vec3& a, const Vec3& v, double inv_vv) noexcept {
  const double wx = o.x - a.x, wy = o.y - a.y, wz = o.z - a.z;
  double t = (wx * v.x + wy * v.y + wz * v.z) * inv_vv;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const double rx = wx - t * v.x, ry = wy - t * v.y, rz = wz - t * v.z;
  return rx * rx + ry * ry + rz * rz;
}

// Plain distance from o to the segment a -> b (docs/design/algorithms.md#sec-6).
inline double plain_point_segment_distance(const Vec3& o, const Vec3& a, const Vec3& b) noexcept {
  const Vec3 v = b - a;
  const Vec3 w = o - a;
  const double vv = dot(v, v);
  double t = vv > 0.0 ? dot(w, v) / vv : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  const Vec3 r = w - t * v;
  return std::sqrt(dot(r, r));
}

}  // namespace auvplan::evaluation_detail
