// Certified segment-to-triangle-mesh distance (docs/numerics-mesh.md).
//
// 1. Seed: FCL's BVHModel<OBBRSS> over the non-degenerate triangles, queried mesh-mesh against
//    the segment widened into a thin sliver triangle (triangle-triangle distance, never GJK), picks
//    a candidate nearest triangle. FCL's number is never used: only the triangle index, and only
//    for speed.
// 2. Per triangle, exact contact first (CGAL Epick do_intersect: exact predicates), then the
//    distance as the minimum of point-triangle and segment-segment distances (valid because the
//    two sets are disjoint: the minimum of a convex quadratic over segment x triangle is attained
//    with one point on the boundary of its set, docs/design/conventions.md#certified-mesh-distance), evaluated on
//    CGAL::Simple_cartesian<CGAL::Interval_nt<false>> under CGAL::Protect_FPU_rounding; if an
//    interval comparison is undecided, CGAL throws Uncertain_conversion_exception and the same
//    formulas are evaluated exactly on Epeck.
// 3. The seed's certified upper bound U prunes our own bounding-volume tree: a node whose rigorous
//    lower bound exceeds U cannot hold the minimum. The result is [min lo_i, min hi_i] over the
//    triangles certified, which encloses the true minimum.
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Uncertain.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/intersections.h>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/bvh/detail/BV_splitter.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/narrowphase/distance_request.h>
#include <fcl/narrowphase/distance_result.h>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/triangle_mesh.hpp"
#include "triangle_mesh_data.hpp"

namespace auvplan {

namespace mesh_detail {

// Only OBBRSS: OBB/AABB models return DBL_MAX for distance queries (docs/design/conventions.md#fcl-obb-aabb).
using FclModel = fcl::BVHModel<fcl::OBBRSSd>;

struct FclSeedModel {
  std::shared_ptr<FclModel> model;
  std::vector<std::uint32_t> mesh_triangle;  // FCL triangle id -> mesh triangle index
  Vec3 origin;                               // FCL works in coordinates relative to this point
  // Built once: constructing a CollisionObject walks every vertex (computeLocalAABB).
  std::unique_ptr<fcl::CollisionObjectd> object;
};

namespace {

// FCL's bounding-volume fitting normalises cross products; a triangle whose sine of angle is
// below this is kept away from FCL (it is still certified by CGAL like every other triangle).
constexpr double kFclSineFloor = 1e-10;

bool safe_for_fcl(const Vec3& p, const Vec3& q, const Vec3& r) noexcept {
  const Vec3 e1 = q - p;
  const Vec3 e2 = r - p;
  const double l1 = dot(e1, e1);
  const double l2 = dot(e2, e2);
  const Vec3 c = cross(e1, e2);
  const double c2 = dot(c, c);
  return l1 > 0.0 && l2 > 0.0 && std::isfinite(c2) && c2 > kFclSineFloor * kFclSineFloor * l1 * l2;
}

}  // namespace

std::shared_ptr<const FclSeedModel> build_fcl_seed_model(const TriangleMeshData& data) noexcept {
  try {
    auto seed = std::make_shared<FclSeedModel>();
    seed->origin = 0.5 * data.bounds_min + 0.5 * data.bounds_max;
    std::vector<fcl::Vector3d> points;
    points.reserve(data.vertices.size());
    for (const Vec3& v : data.vertices) {
      const Vec3 local = v - seed->origin;  // libccd/FCL tolerances are absolute: work near 0
      points.emplace_back(local.x, local.y, local.z);
    }
    std::vector<fcl::Triangle> triangles;
    for (std::size_t t = 0; t < data.triangles.size(); ++t) {
      const auto& tri = data.triangles[t];
      if (data.degenerate[t] != 0) continue;
      if (!safe_for_fcl(data.vertices[tri[0]], data.vertices[tri[1]], data.vertices[tri[2]])) continue;
      triangles.emplace_back(tri[0], tri[1], tri[2]);
      seed->mesh_triangle.push_back(static_cast<std::uint32_t>(t));
    }
    if (triangles.empty()) return nullptr;
    seed->model = std::make_shared<FclModel>();
    // FCL builds and traverses its tree recursively; the default mean split can make the tree as
    // deep as the triangle count on skewed input (stack overflow). The median split bounds the
    // depth by log2 of the triangle count.
    seed->model->bv_splitter =
        std::make_shared<fcl::detail::BVSplitter<fcl::OBBRSSd>>(fcl::detail::SPLIT_METHOD_MEDIAN);
    if (seed->model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size())) != fcl::BVH_OK) {
      return nullptr;
    }
    if (seed->model->addSubModel(points, triangles) != fcl::BVH_OK) return nullptr;
    if (seed->model->endModel() != fcl::BVH_OK) return nullptr;
    seed->object = std::make_unique<fcl::CollisionObjectd>(seed->model, fcl::Transform3d::Identity());
    return seed;
  } catch (...) {
    return nullptr;  // the certification does not need the seed, only runs slower without it
  }
}

}  // namespace mesh_detail

namespace {

using mesh_detail::BvhNode;
using mesh_detail::TriangleMeshData;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using IntervalKernel = CGAL::Simple_cartesian<CGAL::Interval_nt<false>>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// ---- the FCL seed -------------------------------------------------------------------------------

// The segment as a thin sliver triangle (a zero-length segment as a tiny triangle at the point):
// FCL's mesh-mesh path then uses its triangle-triangle distance, not libccd's GJK, and no
// degenerate triangle reaches its bounding-volume fitting. The widening only moves the seed.
std::array<fcl::Vector3d, 3> sliver(const Vec3& a, const Vec3& b) noexcept {
  const Vec3 d = b - a;
  const double length = norm(d);
  if (!(length > 1e-9)) {
    constexpr double size = 1e-3;
    return {fcl::Vector3d(a.x, a.y, a.z), fcl::Vector3d(a.x + size, a.y, a.z), fcl::Vector3d(a.x, a.y + size, a.z)};
  }
  // A unit vector far from parallel to d: cross with the axis of d's smallest component.
  Vec3 axis{1.0, 0.0, 0.0};
  if (std::fabs(d.y) <= std::fabs(d.x) && std::fabs(d.y) <= std::fabs(d.z)) axis = {0.0, 1.0, 0.0};
  if (std::fabs(d.z) < std::fabs(d.x) && std::fabs(d.z) < std::fabs(d.y)) axis = {0.0, 0.0, 1.0};
  const Vec3 n = cross(d, axis);
  const double width = std::max(1e-3 * length, 1e-6);
  const Vec3 c = 0.5 * (a + b) + (width / norm(n)) * n;
  return {fcl::Vector3d(a.x, a.y, a.z), fcl::Vector3d(b.x, b.y, b.z), fcl::Vector3d(c.x, c.y, c.z)};
}

std::optional<std::uint32_t> fcl_seed_triangle(const mesh_detail::FclSeedModel& seed, const Segment3& segment) noexcept {
  try {
    const auto corners = sliver(segment.a - seed.origin, segment.b - seed.origin);
    auto query = std::make_shared<mesh_detail::FclModel>();
    const std::vector<fcl::Vector3d> points(corners.begin(), corners.end());
    const std::vector<fcl::Triangle> triangles{fcl::Triangle(0, 1, 2)};
    if (query->beginModel(1, 3) != fcl::BVH_OK || query->addSubModel(points, triangles) != fcl::BVH_OK ||
        query->endModel() != fcl::BVH_OK) {
      return std::nullopt;
    }
    const fcl::CollisionObjectd query_object(query, fcl::Transform3d::Identity());
    fcl::DistanceRequestd request;
    request.enable_nearest_points = false;
    request.enable_signed_distance = false;
    fcl::DistanceResultd result;
    fcl::distance(seed.object.get(), &query_object, request, result);
    // Only the index is used; a non-finite or absurd distance means the answer is not a seed.
    if (!std::isfinite(result.min_distance) || result.min_distance >= 1e300) return std::nullopt;
    if (result.b1 < 0 || static_cast<std::size_t>(result.b1) >= seed.mesh_triangle.size()) return std::nullopt;
    return seed.mesh_triangle[static_cast<std::size_t>(result.b1)];
  } catch (...) {
    return std::nullopt;
  }
}

// ---- per-triangle certification -------------------------------------------------------------------

struct TriangleDistance {
  Interval distance_m;
  bool contact = false;
  bool exact = false;  // needed the Epeck evaluation
};

Interval to_auvplan(const CGAL::Interval_nt<false>& x) noexcept { return {x.inf(), x.sup()}; }

template <class K>
typename K::Point_3 point(const Vec3& v) {
  return typename K::Point_3(v.x, v.y, v.z);
}

// Calls emit(squared distance) for each piece whose minimum is the squared segment-triangle
// distance, for a segment (or point) disjoint from the triangle: point-triangle for both
// endpoints and segment-segment for the three edges; a degenerate (collinear) triangle is the
// union of its edges. CGAL's segment-segment distance handles zero-length segments.
template <class K, class Emit>
void distance_pieces(const Segment3& segment, bool point_query, const std::array<Vec3, 3>& v, bool degenerate,
                     Emit&& emit) {
  using Segment = typename K::Segment_3;
  const auto a = point<K>(segment.a);
  const auto b = point<K>(segment.b);
  const auto t0 = point<K>(v[0]);
  const auto t1 = point<K>(v[1]);
  const auto t2 = point<K>(v[2]);
  if (degenerate) {
    const Segment query(a, b);
    emit(CGAL::squared_distance(query, Segment(t0, t1)));
    emit(CGAL::squared_distance(query, Segment(t1, t2)));
    emit(CGAL::squared_distance(query, Segment(t2, t0)));
    return;
  }
  const typename K::Triangle_3 triangle(t0, t1, t2);
  emit(CGAL::squared_distance(a, triangle));
  if (point_query) return;
  emit(CGAL::squared_distance(b, triangle));
  const Segment query(a, b);
  emit(CGAL::squared_distance(query, Segment(t0, t1)));
  emit(CGAL::squared_distance(query, Segment(t1, t2)));
  emit(CGAL::squared_distance(query, Segment(t2, t0)));
}

// Exact contact test for a non-degenerate triangle (Epick predicates are exact).
bool touches_exactly(const Segment3& segment, bool point_query, const std::array<Vec3, 3>& v) {
  const Epick::Triangle_3 triangle(point<Epick>(v[0]), point<Epick>(v[1]), point<Epick>(v[2]));
  if (point_query) return CGAL::do_intersect(point<Epick>(segment.a), triangle);
  return CGAL::do_intersect(Epick::Segment_3(point<Epick>(segment.a), point<Epick>(segment.b)), triangle);
}

TriangleDistance exact_distance(const Segment3& segment, bool point_query, const std::array<Vec3, 3>& v,
                                bool degenerate) {
  bool have = false;
  bool contact = false;
  Interval squared;
  distance_pieces<Epeck>(segment, point_query, v, degenerate, [&](const Epeck::FT& value) {
    if (CGAL::is_zero(value)) contact = true;  // exact comparison
    const auto enclosure = CGAL::to_interval(CGAL::exact(value));
    const Interval piece(enclosure.first, enclosure.second);
    squared = have ? min(squared, piece) : piece;
    have = true;
  });
  if (contact) return {Interval(0.0), true, true};
  return {sqrt_of_nonnegative_part(squared).value, false, true};
}

// A rigorous lower/upper pair assembled from pieces (distance intervals). Every piece is the
// distance between a subset of the segment and a subset of the triangle, hence an upper bound of
// the distance when it is proven applicable; the true distance equals one of the pieces that are
// not proven inapplicable. So: lower = min lo over pieces not refuted, upper = min hi over proven.
struct PieceBounds {
  double lower = kInfinity;
  double upper = kInfinity;
  void add(const Interval& piece, Verdict applicable) noexcept {
    if (applicable == Verdict::Refuted) return;
    lower = std::min(lower, piece.lo());
    if (applicable == Verdict::Proven) upper = std::min(upper, piece.hi());
  }
};

IntervalVec3 box(const Vec3& v) noexcept { return to_interval(v); }

// The plane data of a non-degenerate triangle, in outward-rounded interval arithmetic.
struct PlaneFrame {
  IntervalVec3 t0;
  IntervalVec3 normal;  // (t1 - t0) x (t2 - t0)
  Interval normal_length;
  std::array<IntervalVec3, 3> inward;  // edge_i x normal: points into the triangle from edge i
  std::array<IntervalVec3, 3> corner;
};

PlaneFrame plane_frame(const std::array<Vec3, 3>& v) noexcept {
  PlaneFrame f;
  f.corner = {box(v[0]), box(v[1]), box(v[2])};
  f.t0 = f.corner[0];
  f.normal = cross(f.corner[1] - f.corner[0], f.corner[2] - f.corner[0]);
  f.normal_length = sqrt_of_nonnegative_part(squared_norm(f.normal)).value;
  for (std::size_t i = 0; i < 3; ++i) {
    f.inward[i] = cross(f.normal, f.corner[(i + 1) % 3] - f.corner[i]);
  }
  return f;
}

// Signed distance numerator n . (p - t0) (the distance to the plane is |it| / |n|).
Interval plane_offset(const PlaneFrame& f, const Vec3& p) noexcept { return dot(f.normal, box(p) - f.t0); }

// Proven if the orthogonal projection of p onto the plane lies in the closed triangle, Refuted if
// it lies outside, Unknown if rounding cannot tell (then it is within rounding of an edge line).
Verdict projects_inside(const PlaneFrame& f, const Vec3& p) noexcept {
  Verdict all = Verdict::Proven;
  for (std::size_t i = 0; i < 3; ++i) {
    const Interval side = dot(f.inward[i], box(p) - f.corner[i]);
    all = verdict_and(all, side.lo() >= 0.0 ? Verdict::Proven : (side.hi() < 0.0 ? Verdict::Refuted : Verdict::Unknown));
  }
  return all;
}

// Lower bound of the segment-triangle distance by the distance to the triangle's plane: if both
// endpoints are strictly on one side, every point of the segment is at least min(|na|, |nb|)/|n|
// from the plane (the offset is affine along the segment); otherwise 0.
double plane_lower_bound(const PlaneFrame& f, const Segment3& segment) noexcept {
  const Interval na = plane_offset(f, segment.a);
  const Interval nb = plane_offset(f, segment.b);
  Interval nearer;
  if (na.lo() > 0.0 && nb.lo() > 0.0) {
    nearer = min(na, nb);
  } else if (na.hi() < 0.0 && nb.hi() < 0.0) {
    nearer = min(-na, -nb);
  } else {
    return 0.0;
  }
  const double lb = (nearer / f.normal_length).lo();
  return lb > 0.0 ? lb : 0.0;
}

// Interval evaluation of a triangle known to be disjoint from the segment (or a degenerate one),
// under one rounding guard; nullopt when a comparison inside CGAL's segment-segment formula could
// not be decided or the enclosure is not tight enough to be useful.
std::optional<Interval> interval_distance(const FpEnvironmentGuard& guard, const Segment3& segment, bool point_query,
                                          const std::array<Vec3, 3>& v, bool degenerate, const PlaneFrame* frame) {
  PieceBounds bounds;
  const std::array<Segment3, 3> edges{{{v[0], v[1]}, {v[1], v[2]}, {v[2], v[0]}}};
  if (point_query) {
    // Our own point-segment enclosure (distance_bounds.hpp): never throws, handles a zero-length edge.
    for (const Segment3& e : edges) bounds.add(point_segment_distance(guard, segment.a, e), Verdict::Proven);
  } else {
    try {
      const CGAL::Protect_FPU_rounding<true> upward;  // Interval_nt<false> needs rounding upward
      using NT = CGAL::Interval_nt<false>;
      using P = IntervalKernel::Point_3;
      using S = IntervalKernel::Segment_3;
      // Distances are translation invariant: work relative to the first vertex (the translated
      // coordinates are enclosed by interval subtraction), so that the closest points CGAL
      // constructs carry absolute errors of the local size, not of UTM-sized coordinates.
      const Vec3& o = v[0];
      auto local = [&o](const Vec3& p) { return P(NT(p.x) - NT(o.x), NT(p.y) - NT(o.y), NT(p.z) - NT(o.z)); };
      const S query(local(segment.a), local(segment.b));
      for (const Segment3& e : edges) {
        const S edge(local(e.a), local(e.b));
        const Interval squared = to_auvplan(CGAL::squared_distance(query, edge));
        if (std::isnan(squared.lo()) || std::isnan(squared.hi())) return std::nullopt;
        bounds.add(sqrt_of_nonnegative_part(squared).value, Verdict::Proven);
      }
    } catch (const CGAL::Uncertain_conversion_exception&) {
      return std::nullopt;
    }
  }
  if (!degenerate) {
    // An endpoint whose projection falls in the triangle: its distance to the plane.
    for (const Vec3* end : {&segment.a, &segment.b}) {
      if (point_query && end == &segment.b) break;
      const Interval piece = abs(plane_offset(*frame, *end)) / frame->normal_length;
      bounds.add(piece.nonnegative_by_construction(), projects_inside(*frame, *end));
    }
  }
  const double lower = bounds.lower < 0.0 ? 0.0 : bounds.lower;
  const double upper = bounds.upper;
  if (!(upper < kInfinity) || !(lower <= upper)) return std::nullopt;
  // Sound either way; a loose pair (a nearly degenerate triangle) is worth the exact evaluation.
  if (upper - lower > 0x1p-26 * std::max(1.0, upper)) return std::nullopt;
  return Interval(lower, upper);
}

// Certifies one triangle, or returns nullopt if a rigorous lower bound shows it cannot be nearer
// than `upper` (pruned).
std::optional<TriangleDistance> certify_triangle(const FpEnvironmentGuard& guard, const TriangleMeshData& data,
                                                 std::uint32_t t, const Segment3& segment, bool point_query,
                                                 double box_lower_bound, double upper) {
  const auto& tri = data.triangles[t];
  const std::array<Vec3, 3> v{data.vertices[tri[0]], data.vertices[tri[1]], data.vertices[tri[2]]};
  const bool degenerate = data.degenerate[t] != 0;
  if (degenerate) {
    const std::optional<Interval> d = interval_distance(guard, segment, point_query, v, true, nullptr);
    // A degenerate triangle's contact is decided by its exact distance being zero.
    if (!d || d->lo() <= 0.0) return exact_distance(segment, point_query, v, true);
    return TriangleDistance{*d, false, false};
  }
  const PlaneFrame frame = plane_frame(v);
  const double plane_bound = plane_lower_bound(frame, segment);
  if (plane_bound > upper) return std::nullopt;
  // A positive rigorous lower bound excludes contact; otherwise decide it exactly.
  if (box_lower_bound <= 0.0 && plane_bound <= 0.0 && touches_exactly(segment, point_query, v)) {
    return TriangleDistance{Interval(0.0), true, false};
  }
  const std::optional<Interval> d = interval_distance(guard, segment, point_query, v, false, &frame);
  if (!d) return exact_distance(segment, point_query, v, false);
  return TriangleDistance{*d, false, false};
}

// ---- rigorous lower bounds for pruning ------------------------------------------------------------

// Lower bound of the distance between the segment's box [smin, smax] and a box: per axis the gap
// max(0, bmin - smax, smin - bmax), each difference rounded down, combined with downward-rounded
// squares, sums and square root. The segment lies in its box, so this bounds dist(S, box).
double box_gap_lower_bound(const Vec3& smin, const Vec3& smax, const Vec3& bmin, const Vec3& bmax) noexcept {
  auto gap = [](double seg_lo, double seg_hi, double box_lo, double box_hi) {
    const double g = std::max(round_down(box_lo - seg_hi), round_down(seg_lo - box_hi));
    return g > 0.0 ? g : 0.0;
  };
  const double gx = gap(smin.x, smax.x, bmin.x, bmax.x);
  const double gy = gap(smin.y, smax.y, bmin.y, bmax.y);
  const double gz = gap(smin.z, smax.z, bmin.z, bmax.z);
  if (gx == 0.0 && gy == 0.0 && gz == 0.0) return 0.0;
  const double sum = round_down(round_down(round_down(gx * gx) + round_down(gy * gy)) + round_down(gz * gz));
  if (!(sum > 0.0)) return 0.0;
  const double lb = round_down(std::sqrt(sum));
  return lb > 0.0 ? lb : 0.0;
}

double node_lower_bound(const FpEnvironmentGuard& guard, const BvhNode& node, const Segment3& segment,
                        const Vec3& smin, const Vec3& smax) noexcept {
  const double gap = box_gap_lower_bound(smin, smax, node.box_min, node.box_max);
  // Every point x of the node's box satisfies |x - centre| <= radius, hence
  // dist(S, x) >= dist(S, centre) - radius (triangle inequality).
  const double through_centre = round_down(point_segment_distance(guard, node.centre, segment).lo() - node.radius_up_m);
  return std::max(gap, through_centre);
}

Vec3 segment_min(const Segment3& s) noexcept {
  return {std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y), std::min(s.a.z, s.b.z)};
}
Vec3 segment_max(const Segment3& s) noexcept {
  return {std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y), std::max(s.a.z, s.b.z)};
}

Expected<void> validate_segment(const Segment3& segment) {
  constexpr const char* source = "segment_mesh_distance";
  const std::array<std::pair<const Vec3*, const char*>, 2> ends{{{&segment.a, "segment.a"}, {&segment.b, "segment.b"}}};
  for (const auto& [end, name] : ends) {
    if (!is_finite(*end)) {
      return fail(ErrorCode::non_finite_input, "segment endpoint has a non-finite coordinate", source, name);
    }
    if (!in_input_domain(*end)) {
      return fail(ErrorCode::out_of_domain, "segment endpoint is outside the input domain |x| <= 1e7 m", source, name);
    }
  }
  return {};
}

Expected<MeshDistance> certified_distance(const FpEnvironmentGuard& guard, const TriangleMeshData& data,
                                          const Segment3& segment, MeshSeed seed_source) {
  const bool point_query = segment.a == segment.b;
  const Vec3 smin = segment_min(segment);
  const Vec3 smax = segment_max(segment);
  double lower = kInfinity;  // min over certified triangles of lo_i
  double upper = kInfinity;  // min over certified triangles of hi_i
  std::size_t nearest = 0;
  std::optional<std::uint32_t> contact;

  std::size_t certified = 0;
  std::size_t exact_fallbacks = 0;
  auto certify = [&](std::uint32_t t, double box_lower_bound) {
    const std::optional<TriangleDistance> certified_triangle =
        certify_triangle(guard, data, t, segment, point_query, box_lower_bound, upper);
    if (!certified_triangle) return;  // pruned by the plane bound
    const TriangleDistance& d = *certified_triangle;
    ++certified;
    if (d.exact) ++exact_fallbacks;
    if (d.contact) {
      contact = t;
      return;
    }
    lower = std::min(lower, d.distance_m.lo());
    if (d.distance_m.hi() < upper) {
      upper = d.distance_m.hi();
      nearest = t;
    }
  };

  std::optional<std::uint32_t> seed;
  if (data.fcl_seed && seed_source == MeshSeed::fcl) seed = fcl_seed_triangle(*data.fcl_seed, segment);
  if (seed) certify(*seed, 0.0);

  struct Entry {
    std::uint32_t node;
    double lower_bound;
  };
  std::array<Entry, 2 * mesh_detail::kMaxBvhDepth + 4> stack{};
  std::size_t depth = 0;
  stack[depth++] = {0, node_lower_bound(guard, data.nodes[0], segment, smin, smax)};
  while (depth > 0 && !contact) {
    const Entry entry = stack[--depth];
    // Pruning: every triangle below has distance >= lower_bound > upper >= the minimum.
    if (entry.lower_bound > upper) continue;
    const BvhNode& node = data.nodes[entry.node];
    if (node.count > 0) {
      for (std::uint32_t k = node.first; k < node.first + node.count && !contact; ++k) {
        const std::uint32_t t = data.order[k];
        if (seed && t == *seed) continue;
        const double box_bound = box_gap_lower_bound(smin, smax, data.triangle_min[t], data.triangle_max[t]);
        if (box_bound > upper) continue;
        certify(t, box_bound);
      }
      continue;
    }
    if (depth + 2 > stack.size()) {
      return fail(ErrorCode::internal, "bounding-volume tree deeper than its traversal stack", "segment_mesh_distance");
    }
    const double left = node_lower_bound(guard, data.nodes[node.first], segment, smin, smax);
    const double right = node_lower_bound(guard, data.nodes[node.right], segment, smin, smax);
    // Nearer child on top, so that the upper bound tightens early.
    if (left <= right) {
      if (right <= upper) stack[depth++] = {node.right, right};
      if (left <= upper) stack[depth++] = {node.first, left};
    } else {
      if (left <= upper) stack[depth++] = {node.first, left};
      if (right <= upper) stack[depth++] = {node.right, right};
    }
  }

  MeshDistance result;
  result.triangles_certified = certified;
  result.exact_fallbacks = exact_fallbacks;
  result.seeded_by_fcl = seed.has_value();
  if (contact) {
    result.distance_m = Interval(0.0);
    result.nearest_triangle = *contact;
    result.in_contact = Verdict::Proven;
    return result;
  }
  if (!(upper < kInfinity) || !(lower <= upper)) {
    return fail(ErrorCode::internal, "mesh distance certification produced no finite bound", "segment_mesh_distance");
  }
  result.distance_m = Interval(lower < 0.0 ? 0.0 : lower, upper);
  result.nearest_triangle = nearest;
  // Every triangle was either certified not to touch (exact test) or pruned with a positive
  // lower bound, so the segment is proven disjoint from the surface.
  result.in_contact = Verdict::Refuted;
  return result;
}

}  // namespace

Expected<MeshDistance> segment_mesh_distance(const FpEnvironmentGuard& guard, const TriangleMesh& mesh,
                                             const Segment3& segment, MeshSeed seed) {
  if (auto ok = validate_segment(segment); !ok) return Unexpected(ok.error());
  try {
    return certified_distance(guard, *mesh.data_, segment, seed);
  } catch (const std::bad_alloc&) {
    return fail(ErrorCode::internal, "out of memory in the mesh distance certification", "segment_mesh_distance");
  } catch (const std::exception& e) {
    return fail(ErrorCode::internal, std::string("CGAL/FCL failure in the mesh distance certification: ") + e.what(),
                "segment_mesh_distance");
  } catch (...) {
    return fail(ErrorCode::internal, "unknown exception in the mesh distance certification", "segment_mesh_distance");
  }
}

Expected<MeshDistance> segment_mesh_distance(const FpEnvironmentGuard& guard, const TriangleMesh& mesh,
                                             const Segment3& segment) {
  return segment_mesh_distance(guard, mesh, segment, MeshSeed::fcl);
}

Expected<MeshDistance> segment_mesh_distance(const TriangleMesh& mesh, const Segment3& segment) {
  const FpEnvironmentGuard guard;
  return segment_mesh_distance(guard, mesh, segment);
}

Verdict certainly_clear_of_mesh(const MeshDistance& distance, double hull_radius_m) noexcept {
  if (!(hull_radius_m >= 0.0)) return Verdict::Unknown;
  if (distance.in_contact == Verdict::Proven) return Verdict::Refuted;
  if (distance.distance_m.lo() > hull_radius_m) return Verdict::Proven;
  if (distance.distance_m.hi() <= hull_radius_m) return Verdict::Refuted;
  return Verdict::Unknown;
}

}  // namespace auvplan
