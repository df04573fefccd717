// Rigorous enclosures of a cubic B-spline route (docs/design/algorithms.md#sec-4) and of its first two
// derivatives: Bezier extraction of each span in interval arithmetic, span boxes from the convex
// hull property, subdivision by interval de Casteljau, and length bounds. Implemented in
// geometry/bspline_enclosure.cpp; the proofs and measured widths are in docs/numerics-bspline.md.
//
// Guarantee of every function returning boxes: the exact real curve defined by the given double
// control points and double knots (no rounding anywhere) lies inside them. Functions taking a
// FpEnvironmentGuard& expect the caller to hold one (batch use); the overloads without it take
// their own.
#pragma once

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan {

inline constexpr std::size_t kBSplineDegree = 3;
inline constexpr std::size_t kMinBSplineControlPoints = kBSplineDegree + 1;

// A clamped cubic B-spline C(u) = sum_i N_{i,3}(u) P_i (docs/design/algorithms.md#sec-4), validated at
// construction: at least 4 control points, each finite with |x| <= 1e7 m; n + 5 knots (n + 1 control
// points), finite, non-decreasing, the first 4 and the last 4 equal (end multiplicity exactly 4),
// interior multiplicity at most 3. Immutable value type.
class CubicBSpline {
 public:
  // Control points and knots as given (errors name the offending field).
  static Expected<CubicBSpline> create(std::vector<Vec3> control_points, std::vector<double> knots);
  // Control points with the clamped quasi-uniform knot vector of clamped_uniform_knots().
  static Expected<CubicBSpline> clamped_uniform(std::vector<Vec3> control_points);

  [[nodiscard]] const std::vector<Vec3>& control_points() const noexcept { return control_points_; }
  [[nodiscard]] const std::vector<double>& knots() const noexcept { return knots_; }
  // Parameter domain [u_3, u_{n+1}].
  [[nodiscard]] double u_min() const noexcept { return knots_[kBSplineDegree]; }
  [[nodiscard]] double u_max() const noexcept { return knots_[control_points_.size()]; }

  // Number of non-empty knot spans (u_s < u_{s+1}); spans are numbered 0 .. span_count() - 1.
  [[nodiscard]] std::size_t span_count() const noexcept { return span_knots_.size(); }
  // Knot index s of a span (3 <= s <= n). Precondition: span < span_count().
  [[nodiscard]] std::size_t span_knot_index(std::size_t span) const noexcept { return span_knots_[span]; }
  [[nodiscard]] double span_u_lo(std::size_t span) const noexcept { return knots_[span_knots_[span]]; }
  [[nodiscard]] double span_u_hi(std::size_t span) const noexcept { return knots_[span_knots_[span] + 1]; }
  // The span with u_lo <= u < u_hi (the last span also holds u_max); out_of_domain outside
  // [u_min, u_max], non_finite_input for NaN.
  [[nodiscard]] Expected<std::size_t> find_span(double u) const;

 private:
  CubicBSpline(std::vector<Vec3> control_points, std::vector<double> knots, std::vector<std::size_t> span_knots)
      : control_points_(std::move(control_points)), knots_(std::move(knots)), span_knots_(std::move(span_knots)) {}
  std::vector<Vec3> control_points_;
  std::vector<double> knots_;
  std::vector<std::size_t> span_knots_;
};

// The clamped quasi-uniform knot vector for n + 1 control points (docs/design/algorithms.md#sec-4):
// 0 four times, j / (n - 2) for j = 1 .. n - 3 (each rounded to the nearest double), 1 four times.
// For 10 control points: [0,0,0,0, 1/7, ..., 6/7, 1,1,1,1]. invalid_argument below 4 points.
Expected<std::vector<double>> clamped_uniform_knots(std::size_t control_point_count);

// The route's spline of docs/design/algorithms.md#sec-4: control points S,S,S, free points..., E,E,E with
// clamped_uniform_knots (10 control points for 4 free points). At least one free point.
Expected<CubicBSpline> route_spline(const Vec3& start, const std::vector<Vec3>& free_points, const Vec3& end);

// Plain double de Boor evaluation (docs/design/algorithms.md#sec-4), u clamped into the domain (NaN gives
// NaN coordinates). Not an enclosure: for sampling, heuristics and as the baseline of benchmarks.
Vec3 evaluate_plain(const CubicBSpline& spline, double u) noexcept;

// ---- rigorous point values -------------------------------------------------------------------

// Box containing C(u) (interval de Boor), C'(u) or C''(u) (derivative_order 0, 1 or 2; at a knot
// of reduced continuity the one-sided derivative of the span find_span(u) picks).
Expected<IntervalVec3> evaluate_enclosure(const FpEnvironmentGuard& guard, const CubicBSpline& spline, double u,
                                          int derivative_order = 0);
Expected<IntervalVec3> evaluate_enclosure(const CubicBSpline& spline, double u, int derivative_order = 0);

// ---- Bezier pieces ---------------------------------------------------------------------------

// A polynomial piece of degree Degree over [u_lo, u_hi] in Bezier form whose control points are
// known only as boxes: each box contains the corresponding exact Bezier control point. By the
// convex hull property the exact piece lies in the hull of the exact control points, so in
// hull_box().
template <std::size_t Degree>
struct BezierBoxes {
  double u_lo = 0.0;
  double u_hi = 0.0;
  std::array<IntervalVec3, Degree + 1> control{};
};
using CurvePiece = BezierBoxes<3>;             // C on [u_lo, u_hi]
using FirstDerivativePiece = BezierBoxes<2>;   // C' (the hodograph), in metres per unit of u
using SecondDerivativePiece = BezierBoxes<1>;  // C'', in metres per unit of u squared

// All three pieces of one span or sub-span.
struct SpanBezier {
  CurvePiece curve;
  FirstDerivativePiece first_derivative;
  SecondDerivativePiece second_derivative;
};

// Bezier extraction of span `span` (knot insertion in blossom form, interval arithmetic), or of
// the sub-span [u0, u1] of it (span_u_lo <= u0 < u1 <= span_u_hi). invalid_argument for a span
// out of range or a sub-span outside the span.
Expected<SpanBezier> span_bezier(const FpEnvironmentGuard& guard, const CubicBSpline& spline, std::size_t span);
Expected<SpanBezier> span_bezier(const CubicBSpline& spline, std::size_t span);
Expected<SpanBezier> span_bezier(const FpEnvironmentGuard& guard, const CubicBSpline& spline, std::size_t span,
                                 double u0, double u1);
Expected<SpanBezier> span_bezier(const CubicBSpline& spline, std::size_t span, double u0, double u1);
// Every span, in order.
std::vector<SpanBezier> all_span_beziers(const FpEnvironmentGuard& guard, const CubicBSpline& spline);
std::vector<SpanBezier> all_span_beziers(const CubicBSpline& spline);

// The box containing every point of the piece: the hull of its control boxes.
template <std::size_t Degree>
IntervalVec3 hull_box(const BezierBoxes<Degree>& piece) noexcept;

// Interval de Casteljau split at u_split (u_lo < u_split < u_hi, else invalid_argument): the
// pieces over [u_lo, u_split] and [u_split, u_hi]. Each child control box is intersected with the
// parent's hull box (sound: the exact child control points are convex combinations of the
// parent's), so children never grow beyond their parent.
template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split(const FpEnvironmentGuard& guard,
                                                                    const BezierBoxes<Degree>& piece,
                                                                    double u_split);
template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split(const BezierBoxes<Degree>& piece, double u_split);
// Split at the double nearest the middle of [u_lo, u_hi].
template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split_midpoint(const FpEnvironmentGuard& guard,
                                                                             const BezierBoxes<Degree>& piece);
template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split_midpoint(const BezierBoxes<Degree>& piece);
// 2^depth pieces covering [u_lo, u_hi] in order, by repeated midpoint splits. depth <= 20;
// invalid_argument if a piece becomes too short to split (adjacent doubles).
inline constexpr unsigned kMaxSubdivisionDepth = 20;
template <std::size_t Degree>
Expected<std::vector<BezierBoxes<Degree>>> subdivide(const FpEnvironmentGuard& guard,
                                                      const BezierBoxes<Degree>& piece, unsigned depth);
template <std::size_t Degree>
Expected<std::vector<BezierBoxes<Degree>>> subdivide(const BezierBoxes<Degree>& piece, unsigned depth);

// The same for all three pieces of a span at once (the curve and both derivatives split at the
// same parameter, so that the k-th pieces of each cover the same [u_lo, u_hi]).
Expected<std::pair<SpanBezier, SpanBezier>> split(const FpEnvironmentGuard& guard, const SpanBezier& piece,
                                                  double u_split);
Expected<std::pair<SpanBezier, SpanBezier>> split(const SpanBezier& piece, double u_split);
Expected<std::pair<SpanBezier, SpanBezier>> split_midpoint(const FpEnvironmentGuard& guard, const SpanBezier& piece);
Expected<std::pair<SpanBezier, SpanBezier>> split_midpoint(const SpanBezier& piece);
Expected<std::vector<SpanBezier>> subdivide(const FpEnvironmentGuard& guard, const SpanBezier& piece,
                                            unsigned depth);
Expected<std::vector<SpanBezier>> subdivide(const SpanBezier& piece, unsigned depth);

// Boxes of the 2^depth sub-spans of span `span` at depth `depth` (depth 0: the span's box).
Expected<std::vector<IntervalVec3>> span_enclosures(const FpEnvironmentGuard& guard, const CubicBSpline& spline,
                                                    std::size_t span, unsigned depth);
Expected<std::vector<IntervalVec3>> span_enclosures(const CubicBSpline& spline, std::size_t span, unsigned depth);

// A box containing C(u) for every u in [u0, u1] (u_min <= u0 <= u1 <= u_max), which may cross
// knots: the hull of the sub-span Bezier boxes of every span it meets (depth 0; split the range
// for tighter boxes). out_of_domain / non_finite_input / invalid_argument for bad ranges.
Expected<IntervalVec3> range_enclosure(const FpEnvironmentGuard& guard, const CubicBSpline& spline, double u0,
                                       double u1);
Expected<IntervalVec3> range_enclosure(const CubicBSpline& spline, double u0, double u1);

// ---- length ----------------------------------------------------------------------------------

// Encloses the arc length of the piece: lower bound the chord |b_3 - b_0| (the straight line is
// the shortest path), upper bound the control polygon length sum |b_{k+1} - b_k| (de Casteljau
// corner cutting never lengthens the polygon, and the polygons converge to the curve).
Interval length_enclosure(const FpEnvironmentGuard& guard, const CurvePiece& piece) noexcept;
Interval length_enclosure(const CurvePiece& piece) noexcept;
// Arc length of span `span` or of the whole curve from 2^depth pieces per span (sum of the
// pieces' enclosures; the width shrinks about 4x per level of depth).
Expected<Interval> span_length_enclosure(const FpEnvironmentGuard& guard, const CubicBSpline& spline,
                                         std::size_t span, unsigned depth);
Expected<Interval> span_length_enclosure(const CubicBSpline& spline, std::size_t span, unsigned depth);
Expected<Interval> curve_length_enclosure(const FpEnvironmentGuard& guard, const CubicBSpline& spline,
                                          unsigned depth);
Expected<Interval> curve_length_enclosure(const CubicBSpline& spline, unsigned depth);

// ---- quantities from derivative boxes --------------------------------------------------------
// Each uses the hull box of the derivative piece(s), so it holds at every u of the piece.

// |C'(u)| (metres per unit of u). Its product with (u_hi - u_lo) also bounds the piece's length.
Interval speed_enclosure(const FpEnvironmentGuard& guard, const FirstDerivativePiece& first) noexcept;
Interval speed_enclosure(const FirstDerivativePiece& first) noexcept;
// Pitch angle atan2(z', sqrt(x'^2 + y'^2)) in radians, z up (positive = climbing), wherever
// C' != 0, as a subset of [-pi/2, pi/2]. Control boxes that are exactly zero are left out (pitch
// is scale invariant), so the pieces at the clamped ends of a route (C'(0) = 0) get the
// direction of F1 - S (resp. E - F4); a piece whose other boxes touch the origin gets a wide
// result.
Interval pitch_enclosure_rad(const FpEnvironmentGuard& guard, const FirstDerivativePiece& first) noexcept;
Interval pitch_enclosure_rad(const FirstDerivativePiece& first) noexcept;
// Curvature |C' x C''| / |C'|^3 (1/m); its reciprocal bounds the turning radius. [lo, +inf) when
// the speed may vanish on the piece.
Interval curvature_enclosure(const FpEnvironmentGuard& guard, const FirstDerivativePiece& first,
                             const SecondDerivativePiece& second) noexcept;
Interval curvature_enclosure(const FirstDerivativePiece& first, const SecondDerivativePiece& second) noexcept;

// ---- small box helpers -----------------------------------------------------------------------

// The smallest box containing a and b.
IntervalVec3 hull(const IntervalVec3& a, const IntervalVec3& b) noexcept;
// Largest coordinate width of a box (rounded up).
double max_width(const IntervalVec3& box) noexcept;
// True if every coordinate of inner lies within outer.
bool box_contains(const IntervalVec3& outer, const IntervalVec3& inner) noexcept;
bool box_contains(const IntervalVec3& box, const Vec3& point) noexcept;

}  // namespace auvplan
