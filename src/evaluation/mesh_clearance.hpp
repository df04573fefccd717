// Clearance of a sampled route from the environment's triangle mesh (seabed or structures):
// the kernel's certified segment-mesh distance per leg (docs/evaluator.md "Seabed clearance",
// docs/scenarios.md "Mesh seabeds and structures"). Internal to src/evaluation/.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "auvplan/evaluation/evaluation_result.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/triangle_mesh.hpp"

namespace auvplan::evaluation_detail {

// Rigorous lower bound of the distance between the boxes [alo, ahi] and [blo, bhi] (per-axis gaps
// rounded down, downward-rounded squares, sum and root). A segment lies in its box, the mesh in its
// bounds, so this bounds the distance of the leg to every triangle.
inline double box_gap_lower_bound(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) noexcept {
  auto gap = [](double a_lo, double a_hi, double b_lo, double b_hi) {
    const double g = std::max(round_down(b_lo - a_hi), round_down(a_lo - b_hi));
    return g > 0.0 ? g : 0.0;
  };
  const double gx = gap(alo.x, ahi.x, blo.x, bhi.x), gy = gap(alo.y, ahi.y, blo.y, bhi.y);
  const double gz = gap(alo.z, ahi.z, blo.z, bhi.z);
  const double sum = round_down(round_down(round_down(gx * gx) + round_down(gy * gy)) + round_down(gz * gz));
  if (!(sum > 0.0)) return 0.0;
  const double lb = round_down(std::sqrt(sum));
  return lb > 0.0 ? lb : 0.0;
}

inline double leg_mesh_gap(const Vec3& p, const Vec3& q, const TriangleMesh& mesh) noexcept {
  return box_gap_lower_bound({std::min(p.x, q.x), std::min(p.y, q.y), std::min(p.z, q.z)},
                             {std::max(p.x, q.x), std::max(p.y, q.y), std::max(p.z, q.z)}, mesh.bounds_min(),
                             mesh.bounds_max());
}

// Per leg: the certified distance to the mesh, combined into the leg's clearance enclosure and the
// route's [clear_lo, clear_hi]; a leg that touches the mesh, or whose distance may be below
// `margin_m`, is a seabed_clearance violation of (margin - lower bound) metres. Exact where it can
// matter: legs are queried nearest-box first, and a leg whose box gap is positive, at least the
// margin and at least the smallest upper bound found so far can neither violate nor lower the
// route's minimum, so it keeps [gap, +inf] (the route's enclosure is the same as querying every
// leg). When the first sample is not exactly `start`, the segment from start to it is checked as
// part of leg 0, so the checked polyline is joined to the start the builder proved to be in water.
// MeshSeed::bvh_only: no allocation unless a triangle needs the exact fallback.
template <class Record>
void mesh_clearance_pass(const FpEnvironmentGuard& guard, const TriangleMesh& mesh, const Vec3& start,
                         std::span<const Vec3> pts, std::span<LegRecord> legs, double margin_m, double& clear_lo,
                         double& clear_hi, Record&& record) noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const std::size_t nlegs = legs.size();
  if (nlegs == 0) return;
  double best_hi = kInf;
  auto query = [&](std::size_t leg, const Vec3& a, const Vec3& b) {
    LegRecord& rec = legs[leg];
    const Expected<MeshDistance> d = segment_mesh_distance(guard, mesh, Segment3{a, b}, MeshSeed::bvh_only);
    if (!d) {  // out of the kernel's domain (far outside any region) or an internal failure
      rec.clearance_m = Interval(-kInf, kInf);
      clear_lo = -kInf;
      record(ConstraintKind::seabed_clearance, leg, kInf);
      return;
    }
    const Interval c = d->distance_m;
    rec.clearance_m = Interval(std::min(rec.clearance_m.lo(), c.lo()), std::min(rec.clearance_m.hi(), c.hi()));
    clear_lo = std::min(clear_lo, c.lo());
    clear_hi = std::min(clear_hi, c.hi());
    best_hi = std::min(best_hi, c.hi());
    if (d->in_contact == Verdict::Proven || c.lo() < margin_m) {
      record(ConstraintKind::seabed_clearance, leg, std::max(0.0, margin_m - c.lo()));
    }
  };
  if (pts.front() != start) query(0, start, pts.front());
  // The leg of the smallest box gap first: its upper bound lets most far legs be skipped.
  std::size_t nearest = 0;
  double nearest_gap = kInf;
  for (std::size_t leg = 0; leg < nlegs; ++leg) {
    const double g = leg_mesh_gap(pts[leg], pts[leg + 1], mesh);
    if (g < nearest_gap) {
      nearest_gap = g;
      nearest = leg;
    }
  }
  query(nearest, pts[nearest], pts[nearest + 1]);
  for (std::size_t leg = 0; leg < nlegs; ++leg) {
    if (leg == nearest) continue;
    const double g = leg_mesh_gap(pts[leg], pts[leg + 1], mesh);
    if (g > 0.0 && g >= margin_m && g >= best_hi) {
      LegRecord& rec = legs[leg];
      rec.clearance_m = Interval(std::min(rec.clearance_m.lo(), g), rec.clearance_m.hi());
      continue;
    }
    query(leg, pts[leg], pts[leg + 1]);
  }
}

}  // namespace auvplan::evaluation_detail
