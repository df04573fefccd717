// Rigorous cubic B-spline machinery (docs/design/algorithms.md#sec-4; proofs in docs/numerics-bspline.md).
//
// Everything is computed from the exact double control points and knots with the outward-rounded
// Interval arithmetic of interval.hpp, so every box contains the value the exact real
// computation would give. Bezier control points of a span are blossom values (Ramshaw 1987):
// b_k = f(u_s^{(3-k)}, u_{s+1}^{(k)}), computed by the de Boor recursion with one argument per
// level, which is Boehm knot insertion of u_s and u_{s+1} until each has multiplicity 3
// (Piegl & Tiller, The NURBS Book, 2nd ed., sections 5.2 and 5.4). Derivatives are taken on the
// B-spline coefficients first (Q_i = 3 (P_{i+1} - P_i) / (u_{i+4} - u_{i+1}), NURBS Book Eq. 3.4),
// where the differences of nearby double control points are almost exact, and then extracted.
#include "auvplan/geometry/bspline_enclosure.hpp"

#include <cmath>
#include <string>

#include "auvplan/geometry/interval_math.hpp"
#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {

constexpr std::size_t kP = kBSplineDegree;
constexpr const char* kSource = "CubicBSpline";

// Exact zeros. Outward rounding turns 0 - 0 into [-DBL_MIN, DBL_MIN]; but the difference of two
// equal exact values, a product with an exact zero and a sum with an exact zero are exact. Keeping
// them exact lets the hodograph of a clamped end (S, S, S: C'(0) = 0) carry an exactly zero
// Bezier point, which pitch_enclosure_rad can then set aside (see there).
bool is_exact_zero(const Interval& x) noexcept { return x.lo() == 0.0 && x.hi() == 0.0; }
bool is_exact_zero(const IntervalVec3& v) noexcept {
  return is_exact_zero(v.x) && is_exact_zero(v.y) && is_exact_zero(v.z);
}
Interval exact_aware_difference(const Interval& a, const Interval& b) noexcept {
  if (a.is_point() && b.is_point() && a.lo() == b.lo()) return Interval(0.0);  // v - v = 0 exactly
  return a - b;
}
IntervalVec3 difference(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return {exact_aware_difference(a.x, b.x), exact_aware_difference(a.y, b.y), exact_aware_difference(a.z, b.z)};
}
Interval exact_aware_sum(const Interval& a, const Interval& b) noexcept {
  if (is_exact_zero(a)) return b;
  if (is_exact_zero(b)) return a;
  return a + b;
}
IntervalVec3 sum(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return {exact_aware_sum(a.x, b.x), exact_aware_sum(a.y, b.y), exact_aware_sum(a.z, b.z)};
}

// x * s for a scalar s with s.lo() >= 0 (the affine weights alpha, 1 - alpha, t, 1 - t): the extreme
// products are known from the signs of x's bounds, two multiplications instead of four. Falls
// back to the general product if a bound is not finite.
Interval times_nonnegative(const Interval& x, const Interval& s) noexcept {
  if (is_exact_zero(x) || is_exact_zero(s)) return Interval(0.0);  // 0 times any real is 0
  const double lo = x.lo() >= 0.0 ? x.lo() * s.lo() : x.lo() * s.hi();
  const double hi = x.hi() >= 0.0 ? x.hi() * s.hi() : x.hi() * s.lo();
  if (!std::isfinite(lo) || !std::isfinite(hi)) return x * s;
  return {round_down(lo), round_up(hi)};
}
IntervalVec3 scale_nonnegative(const IntervalVec3& a, const Interval& s) noexcept {
  return {times_nonnegative(a.x, s), times_nonnegative(a.y, s), times_nonnegative(a.z, s)};
}

Interval intersect_or_keep(const Interval& a, const Interval& b) noexcept {
  const auto common = intersection(a, b);
  return common ? *common : a;  // both contain the exact value, so they are never disjoint
}
IntervalVec3 intersect_or_keep(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return {intersect_or_keep(a.x, b.x), intersect_or_keep(a.y, b.y), intersect_or_keep(a.z, b.z)};
}

// The affine ratio alpha = (x - a) / (b - a) for a <= x <= b, a < b: in [0, 1] exactly, so the
// computed interval is intersected with [0, 1]; the end cases are exact. Precondition (every
// caller guarantees it from the span structure): a <= x <= b. Knots closer than DBL_MIN give the
// sound [0, 1].
Interval affine_ratio(double x, double a, double b) noexcept {
  if (x == a) return Interval(0.0);
  if (x == b) return Interval(1.0);
  // Both differences are positive; the quotient's extremes are num_lo / den_hi and num_hi / den_lo
  // (the positive-operand case of interval division, two divisions instead of four).
  const double num_lo = std::max(round_down(x - a), 0.0);
  const double num_hi = round_up(x - a);
  const double den_lo = round_down(b - a);
  const double den_hi = round_up(b - a);
  if (!(den_lo > 0.0)) return {0.0, 1.0};
  const double lo = round_down(num_lo / den_hi);
  const double hi = round_up(num_hi / den_lo);
  return {lo < 0.0 ? 0.0 : lo, hi > 1.0 ? 1.0 : hi};
}

// Blossom f(x_1, ..., x_Q) of the degree-Q piece of a spline on span s (knot index), from its
// local coefficients d[0..Q] (coefficients of the basis functions N_{s-Q..s, Q}) and the original
// knot vector: de Boor's recursion with argument x_r at level r (docs/design/algorithms.md#sec-4 for
// x_r = u; the derivative splines of degree Q < 3 use the same knots, shifted, which gives the
// same index formula). Each x_r lies in [u_s, u_{s+1}] and, for r <= j <= Q,
// u_{s-Q+j} <= u_s < u_{s+1} <= u_{s+1+j-r}, so every alpha is in [0, 1].
//
// blossom_level: one level r of the recursion with argument x, in place on d[r..Q].
template <std::size_t Q>
void blossom_level(const std::vector<double>& u, std::size_t s, std::array<IntervalVec3, Q + 1>& d, std::size_t r,
                   double x) noexcept {
  for (std::size_t j = Q; j >= r; --j) {
    const Interval alpha = affine_ratio(x, u[s - Q + j], u[s + 1 + j - r]);
    // alpha exactly 0 or 1 (arguments at knots, as in Bezier extraction) selects a point exactly.
    if (alpha.hi() == 0.0) {
      d[j] = d[j - 1];
    } else if (alpha.lo() != 1.0) {
      d[j] = sum(d[j - 1], scale_nonnegative(difference(d[j], d[j - 1]), alpha));
    }
  }
}

template <std::size_t Q>
IntervalVec3 blossom(const std::vector<double>& u, std::size_t s, std::array<IntervalVec3, Q + 1> d,
                     const std::array<double, Q>& x) noexcept {
  for (std::size_t r = 1; r <= Q; ++r) blossom_level<Q>(u, s, d, r, x[r - 1]);
  return d[Q];
}

// numerator / (b - a) for knots b > a, as an interval of positive numbers (the general division,
// which may give the whole line, only for knots closer than DBL_MIN; scale_nonnegative then falls
// back to the general product because the bounds are not finite).
Interval positive_reciprocal_times(double numerator, double a, double b) noexcept {
  const double den_lo = round_down(b - a);
  const double den_hi = round_up(b - a);
  if (!(den_lo > 0.0)) return Interval(numerator) / (Interval(b) - Interval(a));
  return {round_down(numerator / den_hi), round_up(numerator / den_lo)};
}

// Local coefficients of C, C' and C'' on span s.
struct LocalCoefficients {
  Vec3 origin;                         // curve coefficients are relative to this point
  std::array<IntervalVec3, 4> curve;
  std::array<IntervalVec3, 3> first;
  std::array<IntervalVec3, 2> second;
};

LocalCoefficients local_coefficients(const CubicBSpline& spline, std::size_t s, int highest_order = 2) noexcept {
  const auto& p = spline.control_points();
  const auto& u = spline.knots();
  LocalCoefficients c;
  // The curve's coefficients relative to a local origin (the span's first coefficient): the
  // differences are small, so their outward rounding is small even at UTM offsets of 1e6 m, and
  // the origin is added back once per Bezier point (extract()).
  c.origin = p[s - 3];
  for (std::size_t j = 0; j <= 3; ++j) c.curve[j] = to_interval(p[s - 3 + j]) - to_interval(c.origin);
  if (highest_order < 1) return c;
  // Q_{s-3+j} = 3 (P_{s-2+j} - P_{s-3+j}) / (u_{s+1+j} - u_{s-2+j}); the denominator spans
  // [u_s, u_{s+1}], so it is positive.
  for (std::size_t j = 0; j <= 2; ++j) {
    const Interval factor = positive_reciprocal_times(3.0, u[s - 2 + j], u[s + 1 + j]);
    c.first[j] = scale_nonnegative(difference(to_interval(p[s - 2 + j]), to_interval(p[s - 3 + j])), factor);
  }
  if (highest_order < 2) return c;
  // R_{s-3+j} = 2 (Q_{s-2+j} - Q_{s-3+j}) / (u_{s+1+j} - u_{s-1+j}).
  for (std::size_t j = 0; j <= 1; ++j) {
    const Interval factor = positive_reciprocal_times(2.0, u[s - 1 + j], u[s + 1 + j]);
    c.second[j] = scale_nonnegative(difference(c.first[j + 1], c.first[j]), factor);
  }
  return c;
}

// Bezier control points of the degree-Q piece over [a, b] inside span s: f(a^{(Q-k)}, b^{(k)}).
// (d holds coefficients relative to `origin`, which is added back to every control point.)
template <std::size_t Q>
BezierBoxes<Q> extract(const std::vector<double>& u, std::size_t s, const std::array<IntervalVec3, Q + 1>& d,
                       double a, double b, const Vec3& origin) noexcept {
  BezierBoxes<Q> piece;
  piece.u_lo = a;
  piece.u_hi = b;
  // The blossom is symmetric, so the arguments can be ordered to share work: b_0 = f(a..a, a) and
  // b_1 = f(a..a, b) share their first Q - 1 levels; b_Q = f(b..b, b) and, for Q = 3,
  // b_2 = f(b, b, a) share theirs (14 affine steps for Q = 3 instead of 24).
  std::array<IntervalVec3, Q + 1> with_a = d;
  for (std::size_t r = 1; r < Q; ++r) blossom_level<Q>(u, s, with_a, r, a);
  std::array<IntervalVec3, Q + 1> last = with_a;
  blossom_level<Q>(u, s, last, Q, a);
  piece.control[0] = last[Q];
  last = with_a;
  blossom_level<Q>(u, s, last, Q, b);
  piece.control[1] = last[Q];
  if constexpr (Q >= 2) {
    std::array<IntervalVec3, Q + 1> with_b = d;
    for (std::size_t r = 1; r < Q; ++r) blossom_level<Q>(u, s, with_b, r, b);
    last = with_b;
    blossom_level<Q>(u, s, last, Q, b);
    piece.control[Q] = last[Q];
    if constexpr (Q == 3) {
      last = with_b;
      blossom_level<Q>(u, s, last, Q, a);
      piece.control[2] = last[Q];
    }
  }
  static_assert(Q >= 1 && Q <= 3, "the shared-prefix extraction covers degrees 1 to 3");
  if (origin.x != 0.0 || origin.y != 0.0 || origin.z != 0.0) {
    for (auto& point : piece.control) point = point + to_interval(origin);
  }
  return piece;
}

SpanBezier extract_all(const CubicBSpline& spline, std::size_t s, double a, double b) noexcept {
  const LocalCoefficients c = local_coefficients(spline, s);
  const auto& u = spline.knots();
  const Vec3 none{};
  return {extract<3>(u, s, c.curve, a, b, c.origin), extract<2>(u, s, c.first, a, b, none),
          extract<1>(u, s, c.second, a, b, none)};
}

CurvePiece extract_all_curve(const CubicBSpline& spline, std::size_t s, double a, double b) noexcept {
  const LocalCoefficients c = local_coefficients(spline, s, 0);
  return extract<3>(spline.knots(), s, c.curve, a, b, c.origin);
}

Expected<void> check_span(const CubicBSpline& spline, std::size_t span, const char* function) {
  if (span >= spline.span_count()) {
    return fail(ErrorCode::invalid_argument,
                "span index " + std::to_string(span) + " is not below the span count " +
                    std::to_string(spline.span_count()),
                function, "span");
  }
  return {};
}

Interval distance_between(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return sqrt_of_nonnegative_part(squared_norm(b - a)).value;
}

}  // namespace

// ---- construction ------------------------------------------------------------------------------

Expected<CubicBSpline> CubicBSpline::create(std::vector<Vec3> control_points, std::vector<double> knots) {
  const std::size_t count = control_points.size();
  if (count < kMinBSplineControlPoints) {
    return fail(ErrorCode::invalid_argument,
                "a cubic B-spline needs at least 4 control points, got " + std::to_string(count), kSource,
                "control_points");
  }
  // (The field name is built only on failure: construction sits in the optimiser's hot path.)
  auto point_field = [](std::size_t i) { return "control_points[" + std::to_string(i) + "]"; };
  for (std::size_t i = 0; i < count; ++i) {
    if (!is_finite(control_points[i])) {
      return fail(ErrorCode::non_finite_input, "control point coordinates must be finite", kSource, point_field(i));
    }
    if (!in_input_domain(control_points[i])) {
      return fail(ErrorCode::out_of_domain, "control point coordinates must satisfy |x| <= 1e7 m", kSource,
                  point_field(i));
    }
  }
  const std::size_t n = count - 1;
  if (knots.size() != count + kP + 1) {
    return fail(ErrorCode::invalid_argument,
                "expected " + std::to_string(count + kP + 1) + " knots (control points + 4), got " +
                    std::to_string(knots.size()),
                kSource, "knots");
  }
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) {
      return fail(ErrorCode::non_finite_input, "knots must be finite", kSource, "knots[" + std::to_string(i) + "]");
    }
    if (i > 0 && knots[i] < knots[i - 1]) {
      return fail(ErrorCode::invalid_argument, "knots must be non-decreasing", kSource,
                  "knots[" + std::to_string(i) + "]");
    }
  }
  // Clamped: end multiplicity exactly p + 1 = 4 at both ends.
  if (knots[0] != knots[kP] || knots[kP] == knots[kP + 1]) {
    return fail(ErrorCode::invalid_argument, "the first 4 knots must be equal and the fifth larger (clamped start)",
                kSource, "knots");
  }
  if (knots[n + 1] != knots[n + 1 + kP] || knots[n] == knots[n + 1]) {
    return fail(ErrorCode::invalid_argument,
                "the last 4 knots must be equal and the one before them smaller (clamped end)", kSource, "knots");
  }
  // Interior multiplicity at most p = 3 (the curve stays continuous).
  std::size_t run = 1;
  for (std::size_t i = kP + 2; i <= n; ++i) {
    run = knots[i] == knots[i - 1] ? run + 1 : 1;
    if (run > kP) {
      return fail(ErrorCode::invalid_argument, "an interior knot has multiplicity above 3", kSource,
                  "knots[" + std::to_string(i) + "]");
    }
  }
  std::vector<std::size_t> spans;
  for (std::size_t s = kP; s <= n; ++s) {
    if (knots[s] < knots[s + 1]) spans.push_back(s);
  }
  return CubicBSpline(std::move(control_points), std::move(knots), std::move(spans));
}

Expected<CubicBSpline> CubicBSpline::clamped_uniform(std::vector<Vec3> control_points) {
  if (control_points.size() < kMinBSplineControlPoints) {
    return fail(ErrorCode::invalid_argument,
                "a cubic B-spline needs at least 4 control points, got " + std::to_string(control_points.size()),
                kSource, "control_points");
  }
  auto knots = clamped_uniform_knots(control_points.size());
  if (!knots) return Unexpected(knots.error());
  return create(std::move(control_points), std::move(*knots));
}

Expected<std::size_t> CubicBSpline::find_span(double u) const {
  if (std::isnan(u)) return fail(ErrorCode::non_finite_input, "parameter is NaN", kSource, "u");
  if (u < u_min() || u > u_max()) {
    return fail(ErrorCode::out_of_domain,
                "parameter " + std::to_string(u) + " is outside the domain [" + std::to_string(u_min()) + ", " +
                    std::to_string(u_max()) + "]",
                kSource, "u");
  }
  // Largest span whose lower knot is <= u (binary search over the non-empty spans).
  std::size_t lo = 0;
  std::size_t hi = span_knots_.size();
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (knots_[span_knots_[mid]] <= u) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

Expected<std::vector<double>> clamped_uniform_knots(std::size_t control_point_count) {
  if (control_point_count < kMinBSplineControlPoints) {
    return fail(ErrorCode::invalid_argument,
                "a cubic B-spline needs at least 4 control points, got " + std::to_string(control_point_count),
                "clamped_uniform_knots", "control_point_count");
  }
  const std::size_t n = control_point_count - 1;
  const std::size_t spans = n - kP + 1;  // n - p + 1 non-empty spans, n - p interior knots
  // The knots define the certified curve, so they must not depend on the caller's rounding mode:
  // j / spans is rounded to nearest here whatever the caller left (found by fuzz/certifier: an
  // upward-rounding caller got a different curve and certificate, docs/fuzzing.md C1).
  const FpEnvironmentGuard guard;
  std::vector<double> knots(control_point_count + kP + 1, 0.0);
  for (std::size_t j = 1; j < spans; ++j) {
    knots[kP + j] = static_cast<double>(j) / static_cast<double>(spans);
  }
  for (std::size_t i = n + 1; i < knots.size(); ++i) knots[i] = 1.0;
  return knots;
}

Expected<CubicBSpline> route_spline(const Vec3& start, const std::vector<Vec3>& free_points, const Vec3& end) {
  if (free_points.empty()) {
    return fail(ErrorCode::invalid_argument, "a route needs at least one free control point", "route_spline",
                "free_points");
  }
  std::vector<Vec3> points;
  points.reserve(free_points.size() + 6);
  for (int i = 0; i < 3; ++i) points.push_back(start);
  points.insert(points.end(), free_points.begin(), free_points.end());
  for (int i = 0; i < 3; ++i) points.push_back(end);
  return CubicBSpline::clamped_uniform(std::move(points));
}

Vec3 evaluate_plain(const CubicBSpline& spline, double u) noexcept {
  const FpEnvironmentGuard guard;
  const double clamped = u < spline.u_min() ? spline.u_min() : (u > spline.u_max() ? spline.u_max() : u);
  const std::size_t span = spline.find_span(std::isnan(clamped) ? spline.u_min() : clamped).value_or(0);
  const std::size_t s = spline.span_knot_index(span);
  const auto& knots = spline.knots();
  std::array<Vec3, 4> d{};
  for (std::size_t j = 0; j <= 3; ++j) d[j] = spline.control_points()[s - 3 + j];
  for (std::size_t r = 1; r <= 3; ++r) {
    for (std::size_t j = 3; j >= r; --j) {
      const double a = knots[s - 3 + j];
      const double alpha = (clamped - a) / (knots[s + 1 + j - r] - a);
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[3];
}

// ---- rigorous point values ---------------------------------------------------------------------

Expected<IntervalVec3> evaluate_enclosure(const FpEnvironmentGuard& /*guard*/, const CubicBSpline& spline, double u,
                                          int derivative_order) {
  if (derivative_order < 0 || derivative_order > 2) {
    return fail(ErrorCode::invalid_argument, "derivative order must be 0, 1 or 2", "evaluate_enclosure",
                "derivative_order");
  }
  const auto span = spline.find_span(u);
  if (!span) return Unexpected(span.error());
  const std::size_t s = spline.span_knot_index(*span);
  const LocalCoefficients c = local_coefficients(spline, s, derivative_order);
  const auto& knots = spline.knots();
  switch (derivative_order) {
    case 0: return blossom<3>(knots, s, c.curve, {u, u, u}) + to_interval(c.origin);
    case 1: return blossom<2>(knots, s, c.first, {u, u});
    default: return blossom<1>(knots, s, c.second, {u});
  }
}

Expected<IntervalVec3> evaluate_enclosure(const CubicBSpline& spline, double u, int derivative_order) {
  const FpEnvironmentGuard guard;
  return evaluate_enclosure(guard, spline, u, derivative_order);
}

// ---- Bezier extraction -------------------------------------------------------------------------

Expected<SpanBezier> span_bezier(const FpEnvironmentGuard& /*guard*/, const CubicBSpline& spline, std::size_t span) {
  if (auto ok = check_span(spline, span, "span_bezier"); !ok) return Unexpected(ok.error());
  return extract_all(spline, spline.span_knot_index(span), spline.span_u_lo(span), spline.span_u_hi(span));
}

Expected<SpanBezier> span_bezier(const CubicBSpline& spline, std::size_t span) {
  const FpEnvironmentGuard guard;
  return span_bezier(guard, spline, span);
}

Expected<SpanBezier> span_bezier(const FpEnvironmentGuard& /*guard*/, const CubicBSpline& spline, std::size_t span,
                                 double u0, double u1) {
  if (auto ok = check_span(spline, span, "span_bezier"); !ok) return Unexpected(ok.error());
  if (!(spline.span_u_lo(span) <= u0 && u0 < u1 && u1 <= spline.span_u_hi(span))) {
    return fail(ErrorCode::invalid_argument, "sub-span [u0, u1] must satisfy span_u_lo <= u0 < u1 <= span_u_hi",
                "span_bezier", "u0, u1");
  }
  return extract_all(spline, spline.span_knot_index(span), u0, u1);
}

Expected<SpanBezier> span_bezier(const CubicBSpline& spline, std::size_t span, double u0, double u1) {
  const FpEnvironmentGuard guard;
  return span_bezier(guard, spline, span, u0, u1);
}

std::vector<SpanBezier> all_span_beziers(const FpEnvironmentGuard& /*guard*/, const CubicBSpline& spline) {
  std::vector<SpanBezier> result;
  result.reserve(spline.span_count());
  for (std::size_t span = 0; span < spline.span_count(); ++span) {
    result.push_back(
        extract_all(spline, spline.span_knot_index(span), spline.span_u_lo(span), spline.span_u_hi(span)));
  }
  return result;
}

std::vector<SpanBezier> all_span_beziers(const CubicBSpline& spline) {
  const FpEnvironmentGuard guard;
  return all_span_beziers(guard, spline);
}

// ---- hull, split, subdivide --------------------------------------------------------------------

IntervalVec3 hull(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return {auvplan::hull(a.x, b.x), auvplan::hull(a.y, b.y), auvplan::hull(a.z, b.z)};
}

double max_width(const IntervalVec3& box) noexcept {
  return std::max(box.x.width(), std::max(box.y.width(), box.z.width()));
}

bool box_contains(const IntervalVec3& outer, const IntervalVec3& inner) noexcept {
  return outer.x.contains(inner.x) && outer.y.contains(inner.y) && outer.z.contains(inner.z);
}

bool box_contains(const IntervalVec3& box, const Vec3& point) noexcept {
  return box.x.contains(point.x) && box.y.contains(point.y) && box.z.contains(point.z);
}

template <std::size_t Degree>
IntervalVec3 hull_box(const BezierBoxes<Degree>& piece) noexcept {
  IntervalVec3 box = piece.control[0];
  for (std::size_t k = 1; k <= Degree; ++k) box = hull(box, piece.control[k]);
  return box;
}

template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split(const FpEnvironmentGuard& /*guard*/,
                                                                    const BezierBoxes<Degree>& piece,
                                                                    double u_split) {
  if (!(piece.u_lo < u_split && u_split < piece.u_hi)) {
    return fail(ErrorCode::invalid_argument, "split parameter must lie strictly inside the piece", "split",
                "u_split");
  }
  // Local parameter t* = (u_split - u_lo) / (u_hi - u_lo), known as an interval inside [0, 1];
  // de Casteljau's recursion with any t in T encloses the exact children for t*.
  const Interval t = affine_ratio(u_split, piece.u_lo, piece.u_hi);
  const Interval one_minus_t = (Interval(1.0) - t).nonnegative_by_construction();  // 1 - t* >= 0
  const IntervalVec3 parent = hull_box(piece);
  // Work relative to the middle of the parent box (small numbers, small rounding), and in the
  // convex form (1 - t) a + t b, whose width is the weighted mean of the input widths (the form
  // a + t (b - a) would double the widths of boxes at every level).
  const Vec3 origin{parent.x.midpoint(), parent.y.midpoint(), parent.z.midpoint()};
  const IntervalVec3 origin_box = to_interval(origin);
  std::array<IntervalVec3, Degree + 1> level{};
  for (std::size_t k = 0; k <= Degree; ++k) level[k] = piece.control[k] - origin_box;
  BezierBoxes<Degree> left;
  BezierBoxes<Degree> right;
  left.u_lo = piece.u_lo;
  left.u_hi = u_split;
  right.u_lo = u_split;
  right.u_hi = piece.u_hi;
  left.control[0] = piece.control[0];
  right.control[Degree] = piece.control[Degree];
  // Exactly zero control points (C'(0) = 0 at a clamped end) stay exactly zero in the children
  // where every point they combine is zero; the translation would otherwise blur them.
  std::array<bool, Degree + 1> zero{};
  for (std::size_t k = 0; k <= Degree; ++k) zero[k] = is_exact_zero(piece.control[k]);
  const IntervalVec3 exact_zero{};
  for (std::size_t r = 1; r <= Degree; ++r) {
    for (std::size_t j = 0; j + r <= Degree; ++j) {
      level[j] = scale_nonnegative(level[j], one_minus_t) + scale_nonnegative(level[j + 1], t);
      zero[j] = zero[j] && zero[j + 1];
    }
    left.control[r] = zero[0] ? exact_zero : intersect_or_keep(level[0] + origin_box, parent);
    right.control[Degree - r] =
        zero[Degree - r] ? exact_zero : intersect_or_keep(level[Degree - r] + origin_box, parent);
  }
  return std::pair{left, right};
}

template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split_midpoint(const FpEnvironmentGuard& guard,
                                                                             const BezierBoxes<Degree>& piece) {
  const double middle = piece.u_lo + 0.5 * (piece.u_hi - piece.u_lo);
  return split(guard, piece, middle);
}

template <std::size_t Degree>
Expected<std::vector<BezierBoxes<Degree>>> subdivide(const FpEnvironmentGuard& guard,
                                                      const BezierBoxes<Degree>& piece, unsigned depth) {
  if (depth > kMaxSubdivisionDepth) {
    return fail(ErrorCode::invalid_argument, "subdivision depth must be at most 20", "subdivide", "depth");
  }
  std::vector<BezierBoxes<Degree>> current{piece};
  current.reserve(std::size_t{1} << depth);
  std::vector<BezierBoxes<Degree>> next;
  next.reserve(std::size_t{1} << depth);
  for (unsigned level = 0; level < depth; ++level) {
    next.clear();
    for (const auto& p : current) {
      auto halves = split_midpoint(guard, p);
      if (!halves) return Unexpected(halves.error());
      next.push_back(halves->first);
      next.push_back(halves->second);
    }
    current.swap(next);
  }
  return current;
}

#define AUVPLAN_INSTANTIATE_BEZIER(D)                                                                             \
  template IntervalVec3 hull_box<D>(const BezierBoxes<D>&) noexcept;                                             \
  template Expected<std::pair<BezierBoxes<D>, BezierBoxes<D>>> split<D>(const FpEnvironmentGuard&,               \
                                                                        const BezierBoxes<D>&, double);          \
  template Expected<std::pair<BezierBoxes<D>, BezierBoxes<D>>> split_midpoint<D>(const FpEnvironmentGuard&,      \
                                                                                 const BezierBoxes<D>&);         \
  template Expected<std::vector<BezierBoxes<D>>> subdivide<D>(const FpEnvironmentGuard&, const BezierBoxes<D>&, \
                                                              unsigned);
AUVPLAN_INSTANTIATE_BEZIER(1)
AUVPLAN_INSTANTIATE_BEZIER(2)
AUVPLAN_INSTANTIATE_BEZIER(3)
#undef AUVPLAN_INSTANTIATE_BEZIER

Expected<std::pair<SpanBezier, SpanBezier>> split(const FpEnvironmentGuard& guard, const SpanBezier& piece,
                                                  double u_split) {
  auto curve = split(guard, piece.curve, u_split);
  if (!curve) return Unexpected(curve.error());
  auto first = split(guard, piece.first_derivative, u_split);
  if (!first) return Unexpected(first.error());
  auto second = split(guard, piece.second_derivative, u_split);
  if (!second) return Unexpected(second.error());
  return std::pair{SpanBezier{curve->first, first->first, second->first},
                   SpanBezier{curve->second, first->second, second->second}};
}

Expected<std::pair<SpanBezier, SpanBezier>> split_midpoint(const FpEnvironmentGuard& guard, const SpanBezier& piece) {
  const double middle = piece.curve.u_lo + 0.5 * (piece.curve.u_hi - piece.curve.u_lo);
  return split(guard, piece, middle);
}

Expected<std::vector<SpanBezier>> subdivide(const FpEnvironmentGuard& guard, const SpanBezier& piece,
                                            unsigned depth) {
  if (depth > kMaxSubdivisionDepth) {
    return fail(ErrorCode::invalid_argument, "subdivision depth must be at most 20", "subdivide", "depth");
  }
  std::vector<SpanBezier> current{piece};
  std::vector<SpanBezier> next;
  for (unsigned level = 0; level < depth; ++level) {
    next.clear();
    next.reserve(current.size() * 2);
    for (const auto& p : current) {
      auto halves = split_midpoint(guard, p);
      if (!halves) return Unexpected(halves.error());
      next.push_back(halves->first);
      next.push_back(halves->second);
    }
    current.swap(next);
  }
  return current;
}

Expected<std::vector<IntervalVec3>> span_enclosures(const FpEnvironmentGuard& guard, const CubicBSpline& spline,
                                                    std::size_t span, unsigned depth) {
  const auto bezier = span_bezier(guard, spline, span);
  if (!bezier) return Unexpected(bezier.error());
  const auto pieces = subdivide(guard, bezier->curve, depth);
  if (!pieces) return Unexpected(pieces.error());
  std::vector<IntervalVec3> boxes;
  boxes.reserve(pieces->size());
  for (const auto& piece : *pieces) boxes.push_back(hull_box(piece));
  return boxes;
}

Expected<std::vector<IntervalVec3>> span_enclosures(const CubicBSpline& spline, std::size_t span, unsigned depth) {
  const FpEnvironmentGuard guard;
  return span_enclosures(guard, spline, span, depth);
}

Expected<IntervalVec3> range_enclosure(const FpEnvironmentGuard& /*guard*/, const CubicBSpline& spline, double u0,
                                       double u1) {
  const auto first = spline.find_span(u0);
  if (!first) return Unexpected(first.error());
  const auto last = spline.find_span(u1);
  if (!last) return Unexpected(last.error());
  if (u1 < u0) {
    return fail(ErrorCode::invalid_argument, "range must satisfy u0 <= u1", "range_enclosure", "u0, u1");
  }
  bool have = false;
  IntervalVec3 box;
  for (std::size_t span = *first; span <= *last; ++span) {
    const double a = std::max(u0, spline.span_u_lo(span));
    const double b = std::min(u1, spline.span_u_hi(span));
    IntervalVec3 piece_box;
    if (a < b) {
      piece_box = hull_box(extract_all_curve(spline, spline.span_knot_index(span), a, b));
    } else {
      // A single parameter (u0 == u1, or the range touches this span only at its lower knot).
      const std::size_t s = spline.span_knot_index(span);
      const LocalCoefficients c = local_coefficients(spline, s, 0);
      piece_box = blossom<3>(spline.knots(), s, c.curve, {a, a, a}) + to_interval(c.origin);
    }
    box = have ? hull(box, piece_box) : piece_box;
    have = true;
  }
  return box;
}

Expected<IntervalVec3> range_enclosure(const CubicBSpline& spline, double u0, double u1) {
  const FpEnvironmentGuard guard;
  return range_enclosure(guard, spline, u0, u1);
}

// ---- length ------------------------------------------------------------------------------------

Interval length_enclosure(const FpEnvironmentGuard& /*guard*/, const CurvePiece& piece) noexcept {
  const Interval chord = distance_between(piece.control[0], piece.control[3]);
  Interval polygon(0.0);
  for (std::size_t k = 0; k < 3; ++k) polygon += distance_between(piece.control[k], piece.control[k + 1]);
  return {chord.lo(), polygon.hi()};
}

Expected<Interval> span_length_enclosure(const FpEnvironmentGuard& guard, const CubicBSpline& spline,
                                         std::size_t span, unsigned depth) {
  const auto bezier = span_bezier(guard, spline, span);
  if (!bezier) return Unexpected(bezier.error());
  const auto pieces = subdivide(guard, bezier->curve, depth);
  if (!pieces) return Unexpected(pieces.error());
  Interval lower(0.0);
  Interval upper(0.0);
  for (const auto& piece : *pieces) {
    const Interval l = length_enclosure(guard, piece);
    lower += Interval(l.lo());
    upper += Interval(l.hi());
  }
  return Interval(lower.lo(), upper.hi()).nonnegative_by_construction();  // a length is >= 0
}

Expected<Interval> curve_length_enclosure(const FpEnvironmentGuard& guard, const CubicBSpline& spline,
                                          unsigned depth) {
  Interval lower(0.0);
  Interval upper(0.0);
  for (std::size_t span = 0; span < spline.span_count(); ++span) {
    const auto l = span_length_enclosure(guard, spline, span, depth);
    if (!l) return Unexpected(l.error());
    lower += Interval(l->lo());
    upper += Interval(l->hi());
  }
  return Interval(lower.lo(), upper.hi()).nonnegative_by_construction();  // a length is >= 0
}

Expected<Interval> curve_length_enclosure(const CubicBSpline& spline, unsigned depth) {
  const FpEnvironmentGuard guard;
  return curve_length_enclosure(guard, spline, depth);
}

// ---- quantities from derivative boxes ----------------------------------------------------------

Interval speed_enclosure(const FpEnvironmentGuard& /*guard*/, const FirstDerivativePiece& first) noexcept {
  return sqrt_of_nonnegative_part(squared_norm(hull_box(first))).value;
}

Interval pitch_enclosure_rad(const FpEnvironmentGuard& /*guard*/, const FirstDerivativePiece& first) noexcept {
  // Pitch is invariant under positive scaling. C'(u) = sum_k B_k(t) q_k; leaving out the exactly
  // zero q_k, C'(u) = W * (a convex combination of the others) with W = sum of their weights, and
  // W > 0 wherever C'(u) != 0 (where C'(u) = 0 the pitch is undefined). So the hull of the
  // non-zero control boxes bounds the pitch: at a clamped end this removes C'(0) = 0 and leaves
  // the direction F1 - S of the straight first span (docs/design/algorithms.md#sec-4).
  const Interval half_pi = interval_pi() / Interval(2.0);
  const Interval all{-half_pi.hi(), half_pi.hi()};  // atan2(z, h >= 0) lies in [-pi/2, pi/2]
  bool have = false;
  IntervalVec3 v;
  for (const auto& q : first.control) {
    if (is_exact_zero(q)) continue;
    v = have ? hull(v, q) : q;
    have = true;
  }
  if (!have) return all;  // C' vanishes on the whole piece
  const Interval horizontal =
      sqrt_of_nonnegative_part((square(v.x) + square(v.y)).nonnegative_by_construction()).value;
  return intersect_or_keep(atan2(v.z, horizontal), all);
}

Interval curvature_enclosure(const FpEnvironmentGuard& /*guard*/, const FirstDerivativePiece& first,
                             const SecondDerivativePiece& second) noexcept {
  const IntervalVec3 v = hull_box(first);
  const IntervalVec3 a = hull_box(second);
  const Interval numerator = sqrt_of_nonnegative_part(squared_norm(cross(v, a))).value;
  const Interval speed = sqrt_of_nonnegative_part(squared_norm(v)).value;
  const Interval cubed = speed * speed * speed;
  if (cubed.lo() <= 0.0) {
    // The speed may vanish: only the lower bound |C' x C''|_lo / |C'|_hi^3 survives.
    if (cubed.hi() <= 0.0) return {0.0, interval_detail::infinity};
    const double lower = (Interval(numerator.lo()) / Interval(cubed.hi())).lo();
    return {lower < 0.0 ? 0.0 : lower, interval_detail::infinity};
  }
  return (numerator / cubed).nonnegative_by_construction();
}

// ---- self-guarding overloads -------------------------------------------------------------------

Interval length_enclosure(const CurvePiece& piece) noexcept {
  const FpEnvironmentGuard guard;
  return length_enclosure(guard, piece);
}

Expected<Interval> span_length_enclosure(const CubicBSpline& spline, std::size_t span, unsigned depth) {
  const FpEnvironmentGuard guard;
  return span_length_enclosure(guard, spline, span, depth);
}

Interval speed_enclosure(const FirstDerivativePiece& first) noexcept {
  const FpEnvironmentGuard guard;
  return speed_enclosure(guard, first);
}

Interval pitch_enclosure_rad(const FirstDerivativePiece& first) noexcept {
  const FpEnvironmentGuard guard;
  return pitch_enclosure_rad(guard, first);
}

Interval curvature_enclosure(const FirstDerivativePiece& first, const SecondDerivativePiece& second) noexcept {
  const FpEnvironmentGuard guard;
  return curvature_enclosure(guard, first, second);
}

template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split(const BezierBoxes<Degree>& piece, double u_split) {
  const FpEnvironmentGuard guard;
  return split(guard, piece, u_split);
}

template <std::size_t Degree>
Expected<std::pair<BezierBoxes<Degree>, BezierBoxes<Degree>>> split_midpoint(const BezierBoxes<Degree>& piece) {
  const FpEnvironmentGuard guard;
  return split_midpoint(guard, piece);
}

template <std::size_t Degree>
Expected<std::vector<BezierBoxes<Degree>>> subdivide(const BezierBoxes<Degree>& piece, unsigned depth) {
  const FpEnvironmentGuard guard;
  return subdivide(guard, piece, depth);
}

#define AUVPLAN_INSTANTIATE_SELF_GUARDED(D)                                                                        \
  template Expected<std::pair<BezierBoxes<D>, BezierBoxes<D>>> split<D>(const BezierBoxes<D>&, double);          \
  template Expected<std::pair<BezierBoxes<D>, BezierBoxes<D>>> split_midpoint<D>(const BezierBoxes<D>&);         \
  template Expected<std::vector<BezierBoxes<D>>> subdivide<D>(const BezierBoxes<D>&, unsigned);
AUVPLAN_INSTANTIATE_SELF_GUARDED(1)
AUVPLAN_INSTANTIATE_SELF_GUARDED(2)
AUVPLAN_INSTANTIATE_SELF_GUARDED(3)
#undef AUVPLAN_INSTANTIATE_SELF_GUARDED

Expected<std::pair<SpanBezier, SpanBezier>> split(const SpanBezier& piece, double u_split) {
  const FpEnvironmentGuard guard;
  return split(guard, piece, u_split);
}

Expected<std::pair<SpanBezier, SpanBezier>> split_midpoint(const SpanBezier& piece) {
  const FpEnvironmentGuard guard;
  return split_midpoint(guard, piece);
}

Expected<std::vector<SpanBezier>> subdivide(const SpanBezier& piece, unsigned depth) {
  const FpEnvironmentGuard guard;
  return subdivide(guard, piece, depth);
}

}  // namespace auvplan
