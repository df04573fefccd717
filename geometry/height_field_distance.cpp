// Euclidean distance from a segment to the triangulated height-field surface, enclosed
// (docs/numerics-heightfield.md, section 4). The only CGAL translation unit of the height field.
//
// Method: (1) the vertical clearance (rigorous, height_field.cpp) decides touching/crossing and
// gives an upper bound D_up of the distance (the vertical drop from any segment point to the
// surface is a path to the surface); (2) only cells whose box may come within the current best
// upper bound of the segment are visited; (3) per candidate triangle, the exact segment-triangle
// distance is 0 if they intersect, else the least of the two end point-triangle distances and the
// three segment-edge distances (the closest pair of two disjoint convex sets can be moved to a
// pair in which one point is a segment end or the triangle point is on an edge); each is
// evaluated with CGAL's interval kernel under one rounding guard, and recomputed with exact
// rationals when an interval comparison cannot be decided. The interval evaluation uses our own
// case-hull formulas on point coordinates near the exact ones, widened by the displacement bound.
#include <CGAL/FPU.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Uncertain.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <vector>

#include "auvplan/geometry/height_field.hpp"

namespace auvplan {

namespace {

using IntervalKernel = CGAL::Simple_cartesian<CGAL::Interval_nt<false>>;
using ExactKernel = CGAL::Simple_cartesian<CGAL::Gmpq>;
using In = CGAL::Interval_nt<false>;

// A double within `error` of an exact coordinate (computed under upward rounding, so the width
// sup - inf is rounded up).
struct NearCoordinate {
  double value = 0.0;
  double error = 0.0;
};
inline NearCoordinate near(const In& enclosure) {
  return {enclosure.inf(), enclosure.sup() - enclosure.inf()};
}

// Node coordinate x0 + i h - shift. Distances are translation invariant; shifting by the segment's
// start keeps magnitudes small (metres, not 1e6 m UTM offsets). The interval kernel is fed POINT
// coordinates (a double near the exact one) so that equal coordinates stay exactly equal (an
// interval minus itself is not zero, which would make CGAL's tests for parallel or axis-aligned
// edges undecidable); the displacement is accounted for afterwards: if every triangle vertex moves
// by at most dv and every segment end by at most ds, every point of either set moves by at most dv
// (ds) (convex combinations), so the segment-triangle distance changes by at most dv + ds.
NearCoordinate node_coordinate(double origin, double spacing, std::size_t i, double shift) {
  return near((In(origin) - In(shift)) + In(static_cast<double>(i)) * In(spacing));
}
CGAL::Gmpq exact_node_coordinate(double origin, double spacing, std::size_t i) {
  return CGAL::Gmpq(origin) + CGAL::Gmpq(static_cast<double>(i)) * CGAL::Gmpq(spacing);
}

template <class K, class MakeX, class MakeY>
typename K::Triangle_3 make_triangle(const HeightField& f, std::size_t m, std::size_t j, bool upper,
                                     MakeX&& x, MakeY&& y) {
  using P = typename K::Point_3;
  using FT = typename K::FT;
  const P p00(x(m), y(j), FT(f.node_elevation_m(m, j)));
  const P p11(x(m + 1), y(j + 1), FT(f.node_elevation_m(m + 1, j + 1)));
  const P corner = upper ? P(x(m), y(j + 1), FT(f.node_elevation_m(m, j + 1)))
                         : P(x(m + 1), y(j), FT(f.node_elevation_m(m + 1, j)));
  return typename K::Triangle_3(p00, corner, p11);
}

// Squared segment-triangle distance in kernel K; throws CGAL::Uncertain_conversion_exception with
// the interval kernel when a comparison is undecided.
template <class K>
typename K::FT squared_segment_triangle_distance(const typename K::Point_3& a, const typename K::Point_3& b,
                                                 const typename K::Triangle_3& tri) {
  using FT = typename K::FT;
  if (a == b) return CGAL::squared_distance(a, tri);
  const typename K::Segment_3 seg(a, b);
  if (CGAL::do_intersect(seg, tri)) return FT(0);
  FT best = CGAL::squared_distance(a, tri);
  const FT db = CGAL::squared_distance(b, tri);
  if (db < best) best = db;
  for (int e = 0; e < 3; ++e) {
    const typename K::Segment_3 edge(tri.vertex(e), tri.vertex((e + 1) % 3));
    const FT d = CGAL::squared_distance(seg, edge);
    if (d < best) best = d;
  }
  return best;
}

// Interval comparisons of CGAL::Interval_nt return Uncertain<bool>; `a == b` on points of the
// interval kernel likewise. A degenerate segment given as doubles is decided exactly by the
// caller, so the interval path never needs to decide a == b for inexact coordinates.
struct SquaredDistance {
  double lo = 0.0;
  double hi = 0.0;
};

// ---- interval distance formulas over double (point) coordinates ------------------------------
// Each returns an interval that contains the exact squared distance, formed as the hull of every
// case (clamping region) that the interval signs cannot exclude: the true value is one of the
// cases' values, so the hull contains it. nullopt: a degenerate configuration (zero-length edge,
// possibly parallel lines) for which the caller takes the exact path.

std::optional<Interval> point_segment_squared(const IntervalVec3& p, const IntervalVec3& a,
                                              const IntervalVec3& b) {
  const IntervalVec3 ap = p - a;
  const IntervalVec3 d = b - a;
  const Interval dd = squared_norm(d);
  if (!(dd.lo() > 0.0)) return std::nullopt;
  const Interval along = dot(ap, d);
  const Interval beyond = along - dd;
  bool have = false;
  Interval result;
  auto include = [&](const Interval& piece) {
    result = have ? hull(result, piece) : piece;
    have = true;
  };
  if (along.lo() <= 0.0) include(squared_norm(ap));
  if (beyond.hi() >= 0.0) include(squared_norm(p - b));
  if (along.hi() > 0.0 && beyond.lo() < 0.0)
    include((squared_norm(cross(d, ap)) / dd).nonnegative_by_construction());
  return result;
}

std::optional<Interval> point_triangle_squared(const IntervalVec3& p, const IntervalVec3& t0,
                                               const IntervalVec3& t1, const IntervalVec3& t2) {
  const IntervalVec3 n = cross(t1 - t0, t2 - t0);
  const Interval nn = squared_norm(n);
  if (!(nn.lo() > 0.0)) return std::nullopt;
  const auto e0 = point_segment_squared(p, t0, t1);
  const auto e1 = point_segment_squared(p, t1, t2);
  const auto e2 = point_segment_squared(p, t2, t0);
  if (!e0 || !e1 || !e2) return std::nullopt;
  const Interval edges = min(min(*e0, *e1), *e2);
  // The projection of p lies in the triangle iff it is on the inner side of all three edges.
  const Interval s0 = dot(cross(t1 - t0, p - t0), n);
  const Interval s1 = dot(cross(t2 - t1, p - t1), n);
  const Interval s2 = dot(cross(t0 - t2, p - t2), n);
  const bool certainly_inside = s0.lo() >= 0.0 && s1.lo() >= 0.0 && s2.lo() >= 0.0;
  const bool certainly_outside = s0.hi() < 0.0 || s1.hi() < 0.0 || s2.hi() < 0.0;
  if (certainly_outside) return edges;
  const Interval plane = (square(dot(p - t0, n)) / nn).nonnegative_by_construction();
  if (certainly_inside) return plane;
  return hull(plane, edges);
}

std::optional<Interval> segment_segment_squared(const IntervalVec3& p0, const IntervalVec3& p1,
                                                const IntervalVec3& q0, const IntervalVec3& q1) {
  const auto b0 = point_segment_squared(p0, q0, q1);
  const auto b1 = point_segment_squared(p1, q0, q1);
  const auto b2 = point_segment_squared(q0, p0, p1);
  const auto b3 = point_segment_squared(q1, p0, p1);
  if (!b0 || !b1 || !b2 || !b3) return std::nullopt;
  const Interval boundary = min(min(*b0, *b1), min(*b2, *b3));
  // Stationary point of |P(s) - Q(t)|^2 (a convex quadratic on the unit square): s = s_num / nn,
  // t = t_num / nn with nn = |u x v|^2; if it lies in the square it is the minimum (the line-line
  // distance), otherwise the minimum is on the boundary.
  const IntervalVec3 u = p1 - p0;
  const IntervalVec3 v = q1 - q0;
  const IntervalVec3 w = p0 - q0;
  const IntervalVec3 n = cross(u, v);
  const Interval nn = squared_norm(n);
  if (!(nn.lo() > 0.0)) {
    // Possibly parallel: exactly parallel segments attain their minimum on the boundary, but a
    // nearly parallel pair may not; only an exact computation can tell.
    return std::nullopt;
  }
  const Interval a = dot(u, u), b = dot(u, v), c = dot(v, v), d = dot(u, w), e = dot(v, w);
  const Interval s_num = b * e - c * d;
  const Interval t_num = a * e - b * d;
  const bool certainly_inside =
      s_num.lo() >= 0.0 && (s_num - nn).hi() <= 0.0 && t_num.lo() >= 0.0 && (t_num - nn).hi() <= 0.0;
  const bool certainly_outside =
      s_num.hi() < 0.0 || (s_num - nn).lo() > 0.0 || t_num.hi() < 0.0 || (t_num - nn).lo() > 0.0;
  if (certainly_outside) return boundary;
  const Interval interior = (square(dot(w, n)) / nn).nonnegative_by_construction();
  if (certainly_inside) return interior;
  return hull(interior, boundary);
}

SquaredDistance exact_triangle_squared_distance(const HeightField& f, const Segment3& s, std::size_t m,
                                                std::size_t j, bool upper) {
  auto x = [&](std::size_t i) { return exact_node_coordinate(f.origin_x_m(), f.spacing_x_m(), i); };
  auto y = [&](std::size_t i) { return exact_node_coordinate(f.origin_y_m(), f.spacing_y_m(), i); };
  const auto tri = make_triangle<ExactKernel>(f, m, j, upper, x, y);
  const ExactKernel::Point_3 a(s.a.x, s.a.y, s.a.z);
  const ExactKernel::Point_3 b(s.b.x, s.b.y, s.b.z);
  const CGAL::Gmpq d = squared_segment_triangle_distance<ExactKernel>(a, b, tri);  // exact: no shift needed
  const std::pair<double, double> enclosure = CGAL::to_interval(d);
  return {enclosure.first, enclosure.second};
}

SquaredDistance triangle_squared_distance(const HeightField& f, const Segment3& s, std::size_t m,
                                          std::size_t j, bool upper, bool degenerate) {
  try {
    using P = IntervalKernel::Point_3;
    const NearCoordinate x0 = node_coordinate(f.origin_x_m(), f.spacing_x_m(), m, s.a.x);
    const NearCoordinate x1 = node_coordinate(f.origin_x_m(), f.spacing_x_m(), m + 1, s.a.x);
    const NearCoordinate y0 = node_coordinate(f.origin_y_m(), f.spacing_y_m(), j, s.a.y);
    const NearCoordinate y1 = node_coordinate(f.origin_y_m(), f.spacing_y_m(), j + 1, s.a.y);
    const NearCoordinate bx = near(In(s.b.x) - In(s.a.x));
    const NearCoordinate by = near(In(s.b.y) - In(s.a.y));
    // Largest displacement of a vertex (x and y errors add up to at most their sum) plus that of
    // the segment's end b (a is exact at the origin).
    const double vertex_shift = std::max(x0.error, x1.error) + std::max(y0.error, y1.error);
    const double end_shift = bx.error + by.error;
    const double delta = vertex_shift + end_shift;  // rounded upward (protected block)
    const P p00(x0.value, y0.value, f.node_elevation_m(m, j));
    const P p11(x1.value, y1.value, f.node_elevation_m(m + 1, j + 1));
    const P corner = upper ? P(x0.value, y1.value, f.node_elevation_m(m, j + 1))
                           : P(x1.value, y0.value, f.node_elevation_m(m + 1, j));
    const IntervalKernel::Triangle_3 tri(p00, corner, p11);
    const P a(0.0, 0.0, s.a.z);
    const P b(bx.value, by.value, s.b.z);
    // Intersection by CGAL's filtered predicates; the distances by our own case-hull formulas
    // (CGAL's point-triangle distance compares two edge distances that are exactly equal when the
    // nearest point is a vertex, which intervals cannot decide).
    const IntervalVec3 va{Interval(0.0), Interval(0.0), Interval(s.a.z)};
    const IntervalVec3 vb{Interval(bx.value), Interval(by.value), Interval(s.b.z)};
    auto to_vec = [](const P& q) {
      return IntervalVec3{Interval(q.x().inf()), Interval(q.y().inf()), Interval(q.z().inf())};
    };
    const IntervalVec3 t0 = to_vec(tri.vertex(0)), t1 = to_vec(tri.vertex(1)), t2 = to_vec(tri.vertex(2));
    std::optional<Interval> dist2;
    if (degenerate) {
      dist2 = point_triangle_squared(va, t0, t1, t2);
    } else if (!CGAL::do_intersect(IntervalKernel::Segment_3(a, b), tri)) {
      const auto da = point_triangle_squared(va, t0, t1, t2);
      const auto db = point_triangle_squared(vb, t0, t1, t2);
      const auto e0 = segment_segment_squared(va, vb, t0, t1);
      const auto e1 = segment_segment_squared(va, vb, t1, t2);
      const auto e2 = segment_segment_squared(va, vb, t2, t0);
      if (da && db && e0 && e1 && e2) dist2 = min(min(min(*da, *db), min(*e0, *e1)), *e2);
    } else {
      dist2 = Interval(0.0);
    }
    const In d = dist2 ? In(dist2->lo(), dist2->hi()) : In(std::numeric_limits<double>::quiet_NaN());
    if (dist2 && std::isfinite(d.inf()) && std::isfinite(d.sup())) {
      // Distance of the displaced geometry, then +-delta for the displacement (upward rounding is
      // in effect; round_down works in any mode).
      const double q_lo = d.inf() > 0.0 ? d.inf() : 0.0;
      const double dist_lo = round_down(round_down(std::sqrt(q_lo)) - delta);
      const double dist_hi = std::sqrt(d.sup() > 0.0 ? d.sup() : 0.0) + delta;
      const double lo = dist_lo > 0.0 ? round_down(dist_lo * dist_lo) : 0.0;
      return {lo > 0.0 ? lo : 0.0, dist_hi * dist_hi};
    }
  } catch (const CGAL::Uncertain_conversion_exception&) {
    // Undecided comparison (a degenerate or touching configuration): decide it exactly.
  }
  return exact_triangle_squared_distance(f, s, m, j, upper);
}

struct Candidate {
  std::size_t m = 0, j = 0;
  bool upper = false;
  SquaredDistance d;
};

// Outward slack for the float-only pruning geometry below: every quantity there has magnitude at
// most ~4e7 (input domain), so rounding errors are below 1e-8 m; 1e-6 m + 1e-9 relative covers
// them with a wide margin (pruning is only ever made more conservative by it).
constexpr double kPruneSlackAbs_m = 1e-6;
constexpr double kPruneSlackRel = 1e-9;

inline double slack(double r) {
  return r + kPruneSlackAbs_m + kPruneSlackRel * std::fabs(r);
}

}  // namespace

Expected<Interval> surface_distance(const FpEnvironmentGuard& guard, const HeightField& field,
                                    const Segment3& segment) {
  constexpr const char* source = "surface_distance";
  const auto vertical = vertical_clearance(guard, field, segment);
  if (!vertical) {
    Error e = vertical.error();
    e.source = source;
    return Unexpected(std::move(e));
  }
  const auto surface_a = seabed_elevation(guard, field, segment.a.x, segment.a.y);
  const auto surface_b = seabed_elevation(guard, field, segment.b.x, segment.b.y);
  if (!surface_a || !surface_b) {
    return fail(ErrorCode::internal, "end point outside the grid after the segment was accepted", source);
  }
  const Interval vc = vertical->min_clearance_m;
  const Interval clearance_a = Interval(segment.a.z) - *surface_a;
  const Interval clearance_b = Interval(segment.b.z) - *surface_b;
  // The clearance is continuous along the segment: a point at or below and a point at or above the
  // surface mean the segment meets it (intermediate value theorem).
  if (vc.hi() <= 0.0 && (clearance_a.lo() >= 0.0 || clearance_b.lo() >= 0.0)) return Interval(0.0);
  // Upper bound of the distance: |c(t)| at some point is a vertical path to the surface.
  double upper = std::min(abs(clearance_a).hi(), abs(clearance_b).hi());
  if (vc.lo() >= 0.0) upper = std::min(upper, vc.hi());

  const bool degenerate = segment.a == segment.b;
  const double hx = field.spacing_x_m(), hy = field.spacing_y_m();
  const double ox = field.origin_x_m(), oy = field.origin_y_m();
  const auto last_m = static_cast<std::int64_t>(field.nx()) - 2;
  const auto last_j = static_cast<std::int64_t>(field.ny()) - 2;
  const double dx = segment.b.x - segment.a.x, dy = segment.b.y - segment.a.y, dz = segment.b.z - segment.a.z;

  double best_lo = std::numeric_limits<double>::infinity();
  double best_hi = upper * upper * (1.0 + 1e-12) + 1e-300;  // squared, rounded up generously
  bool any = false;
  std::vector<Candidate> candidates;
  {
    const CGAL::Protect_FPU_rounding<true> rounding;  // Interval_nt<false> needs upward rounding
    // Clamped to [0, last]: q in (-1, 0) must give 0, not floor(q) = -1 (found by UBSan: a read
    // before the first node).
    auto to_index = [](double q, std::int64_t last) {
      if (!(q > 0.0)) return std::int64_t{0};
      if (q > static_cast<double>(last)) return last;
      return static_cast<std::int64_t>(std::floor(q));
    };
    const double r0 = slack(upper);
    const std::int64_t m_first = to_index((std::min(segment.a.x, segment.b.x) - r0 - ox) / hx - 1.0, last_m);
    const std::int64_t m_last = to_index((std::max(segment.a.x, segment.b.x) + r0 - ox) / hx + 1.0, last_m);
    for (std::int64_t m = m_first; m <= m_last; ++m) {
      const double r = slack(std::sqrt(best_hi));
      // t-range where the segment's x is within r of the column [X_m, X_m+1].
      const double x_lo = ox + static_cast<double>(m) * hx - r;
      const double x_hi = ox + static_cast<double>(m + 1) * hx + r;
      double t0 = 0.0, t1 = 1.0;
      if (dx != 0.0) {
        const double ta = (x_lo - segment.a.x) / dx, tb = (x_hi - segment.a.x) / dx;
        t0 = std::max(0.0, std::min(ta, tb) - 1e-9);
        t1 = std::min(1.0, std::max(ta, tb) + 1e-9);
        if (t0 > t1) continue;
      } else if (segment.a.x < x_lo || segment.a.x > x_hi) {
        continue;
      }
      const double ya = segment.a.y + t0 * dy, yb = segment.a.y + t1 * dy;
      const double za = segment.a.z + t0 * dz, zb = segment.a.z + t1 * dz;
      const double seg_zmin = std::min(za, zb), seg_zmax = std::max(za, zb);
      const std::int64_t j_first = to_index((std::min(ya, yb) - r - oy) / hy - 1.0, last_j);
      const std::int64_t j_last = to_index((std::max(ya, yb) + r - oy) / hy + 1.0, last_j);
      for (std::int64_t j = j_first; j <= j_last; ++j) {
        const auto mi = static_cast<std::size_t>(m), ji = static_cast<std::size_t>(j);
        const double h00 = field.node_elevation_m(mi, ji), h10 = field.node_elevation_m(mi + 1, ji);
        const double h01 = field.node_elevation_m(mi, ji + 1), h11 = field.node_elevation_m(mi + 1, ji + 1);
        const double cell_zmin = std::min(std::min(h00, h10), std::min(h01, h11));
        const double cell_zmax = std::max(std::max(h00, h10), std::max(h01, h11));
        const double reach = slack(std::sqrt(best_hi));
        // Prune: the cell's vertical extent is farther than the best distance from the segment's.
        if (cell_zmin > seg_zmax + reach || cell_zmax < seg_zmin - reach) continue;
        // Prune by the horizontal gap between the column part of the segment and this row.
        const double y_row_lo = oy + static_cast<double>(j) * hy - reach;
        const double y_row_hi = oy + static_cast<double>(j + 1) * hy + reach;
        if (std::max(ya, yb) < y_row_lo || std::min(ya, yb) > y_row_hi) continue;
        for (int upper_half = 0; upper_half < 2; ++upper_half) {
          SquaredDistance d;
          try {
            d = triangle_squared_distance(field, segment, mi, ji, upper_half == 1, degenerate);
          } catch (const std::exception& e) {
            return fail(ErrorCode::internal,
                        std::string("CGAL failed in segment-triangle distance: ") + e.what(), source);
          }
          any = true;
          best_lo = std::min(best_lo, d.lo);
          best_hi = std::min(best_hi, d.hi);
          if (d.lo <= best_hi) candidates.push_back({mi, ji, upper_half == 1, d});
          if (best_lo <= 0.0 && best_hi <= 0.0) break;
        }
      }
    }
    // Near contact the squared distance's interval can be [0, tiny], whose square root is much
    // wider: the few triangles that can still attain the minimum and are loosely enclosed are
    // recomputed in exact rationals.
    if (any && best_hi > 0.0 && !(best_lo > 0.0 && best_hi - best_lo <= 1e-9 * best_hi)) {
      double lo = std::numeric_limits<double>::infinity(), hi = best_hi;
      for (const Candidate& c : candidates) {
        if (c.d.lo > best_hi) continue;
        SquaredDistance d = c.d;
        if (!(d.lo > 0.0 && d.hi - d.lo <= 1e-9 * d.hi)) {
          try {
            d = exact_triangle_squared_distance(field, segment, c.m, c.j, c.upper);
          } catch (const std::exception& e) {
            return fail(ErrorCode::internal,
                        std::string("CGAL failed in exact segment-triangle distance: ") + e.what(), source);
          }
        }
        lo = std::min(lo, d.lo);
        hi = std::min(hi, d.hi);
      }
      // Triangles not in the list had lo > best_hi >= D^2 when they were visited.
      if (std::isfinite(lo)) {
        best_lo = std::max(best_lo, lo);
        best_hi = hi;
      }
    }
  }
  if (!any) return fail(ErrorCode::internal, "no surface triangle within the distance bound", source);
  // Every triangle that can attain the minimum was visited (pruning only removed triangles
  // farther than the running upper bound), so min lo <= D^2 <= min hi.
  const Interval squared(best_lo < 0.0 ? 0.0 : best_lo, best_hi);
  return sqrt_of_nonnegative_part(squared).value;
}

Expected<Interval> surface_distance(const HeightField& field, const Segment3& segment) {
  const FpEnvironmentGuard guard;
  return surface_distance(guard, field, segment);
}

}  // namespace auvplan
