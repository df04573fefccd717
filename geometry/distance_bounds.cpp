// Rigorous point-segment, polyline and ball distance bounds (docs/design/algorithms.md#sec-6).
//
// Two implementations (docs/numerics-intervals.md, "Point-segment distance", has the proofs):
//  - fast path: the same double computation as a plain implementation (differences, dot products,
//    cross product, one sqrt), plus an a-priori forward error bound in the style of Higham,
//    Accuracy and Stability of Numerical Algorithms (2002), section 3.1 (gamma_n = n u / (1 - n u)).
//    The bound decides which piece of the distance function applies; when it cannot, or when an
//    intermediate could underflow badly (segment shorter than 2^-50 m) or overflow, it gives up;
//  - interval path: Interval arithmetic on the same pieces, valid for every finite input.
//
// Everything here runs under a held FpEnvironmentGuard: round-to-nearest, no FTZ/DAZ (the error
// bounds assume unit roundoff u = 2^-53 with gradual underflow).
#include "auvplan/geometry/distance_bounds.hpp"

#include <cmath>
#include <limits>

namespace auvplan {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// ---- fast path constants (docs/numerics-intervals.md, section 5.2) ------------------------------
// Squared comparisons decide a sign: |fl(d.e) - D.E| <= gamma_5 |D||E| + 4 eta, and
// (gamma_5 |D||E| + 4 eta)^2 <= 2^-96 * fl(sd * se) + 2^-1000 with a margin of about 20 (eta =
// 2^-1075 is the underflow unit of a product); for D.F computed as fl(ae - sd) the bound is
// gamma_5 (|D||E| + |D|^2) + 8 eta + u |af|, covered by 2^-96 fl(sd (se + sd)) + 2^-1000 (margin 10).
constexpr double kSignToleranceScale = 0x1p-96;
constexpr double kSignToleranceFloor = 0x1p-1000;
// Segments with fl(|b - a|^2) below this take the interval path (keeps underflow terms negligible).
constexpr double kMinSquaredLength = 0x1p-100;
// Intermediates stay below 2^102 when every squared length is at most 2^100: no overflow.
constexpr double kMaxSquaredLength = 0x1p100;
// Relative factor 16 u on the one computed distance (the proven relative error is below 6 u).
constexpr double kRelativeLow = 1.0 - 0x1p-49;
constexpr double kRelativeHigh = 1.0 + 0x1p-49;
// Absolute floor covering every underflow term (each is below 2^-486).
constexpr double kAbsoluteFloor = 0x1p-480;
// Cross-product error: ||fl(d x e) - D x E|| <= sqrt(2) gamma_4 |D||E| <= 2^-49 |D| max|e_i|; the
// constant is doubled (2^-48) so that its rounded sum with the floor stays an upper bound.
constexpr double kCrossErrorScale = 0x1p-48;

struct Diff {
  double x, y, z;
};
inline Diff diff(const Vec3& p, const Vec3& q) noexcept { return {p.x - q.x, p.y - q.y, p.z - q.z}; }
inline double dot3(const Diff& a, const Diff& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
// max |a_i| (inputs are finite here; plain comparisons avoid fmax's NaN handling).
inline double max_abs(const Diff& a) noexcept {
  const double x = std::fabs(a.x), y = std::fabs(a.y), z = std::fabs(a.z);
  const double xy = x > y ? x : y;
  return xy > z ? xy : z;
}

// Interval [lo, hi] around the computed distance r with the endpoint/interior error bound err.
inline Interval widen(double r, double err) noexcept {
  const double lo = r * kRelativeLow - err;
  const double hi = r * kRelativeHigh + err;
  return {lo > 0.0 ? lo : 0.0, hi};
}

// The fast path on precomputed differences d = b - a, e = p - a and their computed squared norms;
// squared_f() returns fl(|fl(p - b)|^2) and is only called when the nearest point is b. Returns false
// when it cannot decide (the caller then uses the interval path).
template <class SquaredF>
inline bool fast_distance(const Diff& d, double sd, const Diff& e, double se, SquaredF&& squared_f,
                          Interval& out) noexcept {
  // NaN fails every comparison, so non-finite inputs fall through to the interval path too.
  // sd, se <= 2^100 bound every |d_i|, |e_i|, |f_i| by 2^51: no intermediate below can overflow.
  if (!(sd >= kMinSquaredLength && sd <= kMaxSquaredLength && se <= kMaxSquaredLength)) return false;
  const double ae = dot3(d, e);  // D.E up to gamma_5 |D||E| + 4 eta
  if (ae <= 0.0) {
    // Before a: certain only if |ae| exceeds the error bound (squared form, no sqrt).
    if (!(ae * ae > (sd * se) * kSignToleranceScale + kSignToleranceFloor)) return false;
    out = widen(std::sqrt(se), kAbsoluteFloor);
    return true;
  }
  // D.F = D.E - |D|^2, up to gamma_5 (|D||E| + |D|^2) + 8 eta + u |af|.
  const double af = ae - sd;
  if (!(af * af > (sd * (se + sd)) * kSignToleranceScale + kSignToleranceFloor)) return false;
  if (af > 0.0) {
    out = widen(std::sqrt(squared_f()), kAbsoluteFloor);
    return true;
  }
  // Interior: 0 < D.E < |D|^2, both signs certain.
  if (!(ae * ae > (sd * se) * kSignToleranceScale + kSignToleranceFloor)) return false;
  const double cx = d.y * e.z - d.z * e.y;
  const double cy = d.z * e.x - d.x * e.z;
  const double cz = d.x * e.y - d.y * e.x;
  const double r = std::sqrt((cx * cx + cy * cy + cz * cz) / sd);
  const double e_max = max_abs(e);
  out = widen(r, e_max * kCrossErrorScale + kAbsoluteFloor);
  return true;
}

// ---- interval path --------------------------------------------------------------------------

IntervalVec3 interval_diff(const Vec3& p, const Vec3& q) noexcept { return to_interval(p) - to_interval(q); }

Interval interval_distance(const Vec3& p, const Vec3& a, const Vec3& b) noexcept {
  if (!is_finite(p) || !is_finite(a) || !is_finite(b)) return {0.0, kInfinity};
  const IntervalVec3 e = interval_diff(p, a);
  const Interval dist_a = sqrt_of_nonnegative_part(squared_norm(e)).value;
  if (a == b) return dist_a;
  const IntervalVec3 d = interval_diff(b, a);
  const IntervalVec3 f = interval_diff(p, b);
  const Interval dist_b = sqrt_of_nonnegative_part(squared_norm(f)).value;
  const Interval along_a = dot(d, e);  // D.E: <= 0 means the nearest point is a
  if (along_a.hi() <= 0.0) return dist_a;
  const Interval along_b = dot(d, f);  // D.F = D.E - |D|^2: >= 0 means the nearest point is b
  if (along_b.lo() >= 0.0) return dist_b;
  // Undecided or interior. Always valid: rho <= min(|E|, |F|) and rho >= distance to the line.
  double upper = std::fmin(dist_a.hi(), dist_b.hi());
  double lower = 0.0;
  const Interval dd = squared_norm(d);
  if (dd.lo() > 0.0) {
    const Interval line = sqrt_of_nonnegative_part(squared_norm(cross(d, e)) / dd).value;
    lower = line.lo();
    if (along_a.lo() > 0.0 && along_b.hi() < 0.0) upper = std::fmin(upper, line.hi());
  } else {
    // Segment too short for |D|^2 to be resolved: rho >= max(|E|, |F|) - |D| (triangle inequality).
    const Interval length = sqrt_of_nonnegative_part(dd).value;
    const double below = round_down(std::fmax(dist_a.lo(), dist_b.lo()) - length.hi());
    lower = below > 0.0 ? below : 0.0;
  }
  return {lower, upper};
}

inline bool fast_one(const Vec3& p, const Vec3& a, const Vec3& b, Interval& out) noexcept {
  const Diff d = diff(b, a);
  const Diff e = diff(p, a);
  return fast_distance(d, dot3(d, d), e, dot3(e, e), [&] {
    const Diff f = diff(p, b);
    return dot3(f, f);
  }, out);
}

inline Interval distance_one(const Vec3& p, const Vec3& a, const Vec3& b) noexcept {
  Interval out;
  if (fast_one(p, a, b, out)) return out;
  return interval_distance(p, a, b);
}

// Ball step for a distance enclosure with 0 <= lo <= hi (docs/numerics-intervals.md, section 5.3):
// in round-to-nearest, fl(fl(hi + r) (1 + 2^-51)) >= hi + r and, when t = fl(lo - r) > 0,
// fl(t (1 - 2^-51)) <= lo - r (a subnormal t is exact and the product cannot round past it).
constexpr double kBallUp = 1.0 + 0x1p-51;
constexpr double kBallDown = 1.0 - 0x1p-51;
inline Interval ball_range_nonnegative(const Interval& rho, double radius_m) noexcept {
  if (!(radius_m >= 0.0)) return {0.0, kInfinity};
  const double t = rho.lo() - radius_m;
  return {t > 0.0 ? t * kBallDown : 0.0, (rho.hi() + radius_m) * kBallUp};
}

inline Interval ball_range(const Interval& rho, double radius_m) noexcept {
  if (!(radius_m >= 0.0) || !(rho.hi() >= 0.0)) return {0.0, kInfinity};
  const double nearest = round_down(rho.lo() - radius_m);
  return {nearest < 0.0 ? 0.0 : nearest, round_up(rho.hi() + radius_m)};
}

// min over legs; e of leg i+1 is f of leg i, so each vertex difference is computed once.
Interval polyline_distance(std::span<const Vec3> v, const Vec3& p) noexcept {
  if (v.empty()) return {kInfinity, kInfinity};
  Diff e = diff(p, v[0]);
  double se = dot3(e, e);
  if (v.size() == 1) return distance_one(p, v[0], v[0]);
  double best_lo = kInfinity;
  double best_hi = kInfinity;
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const Diff f = diff(p, v[i + 1]);
    const double sf = dot3(f, f);
    const Diff d = diff(v[i + 1], v[i]);
    Interval leg;
    if (!fast_distance(d, dot3(d, d), e, se, [sf] { return sf; }, leg)) leg = interval_distance(p, v[i], v[i + 1]);
    best_lo = std::fmin(best_lo, leg.lo());
    best_hi = std::fmin(best_hi, leg.hi());
    e = f;
    se = sf;
  }
  return {best_lo, best_hi};
}

}  // namespace

std::optional<Interval> point_segment_distance_fast_path(const FpEnvironmentGuard& /*guard*/, const Vec3& p,
                                                         const Segment3& s) noexcept {
  Interval out;
  if (fast_one(p, s.a, s.b, out)) return out;
  return std::nullopt;
}

Interval point_segment_distance_interval_path(const FpEnvironmentGuard& /*guard*/, const Vec3& p,
                                              const Segment3& s) noexcept {
  return interval_distance(p, s.a, s.b);
}

Interval point_segment_distance(const FpEnvironmentGuard& /*guard*/, const Vec3& p, const Segment3& s) noexcept {
  return distance_one(p, s.a, s.b);
}

Interval point_segment_distance(const Vec3& p, const Segment3& s) noexcept {
  const FpEnvironmentGuard guard;
  return point_segment_distance(guard, p, s);
}

Interval segment_ball_distance_range(const FpEnvironmentGuard& /*guard*/, const Segment3& s,
                                     const Ball& ball) noexcept {
  Interval rho;
  if (fast_one(ball.centre, s.a, s.b, rho)) return ball_range_nonnegative(rho, ball.radius_m);
  return ball_range(interval_distance(ball.centre, s.a, s.b), ball.radius_m);
}

Interval segment_ball_distance_range(const Segment3& s, const Ball& ball) noexcept {
  const FpEnvironmentGuard guard;
  return segment_ball_distance_range(guard, s, ball);
}

Interval polyline_point_distance(const FpEnvironmentGuard& /*guard*/, std::span<const Vec3> vertices,
                                 const Vec3& p) noexcept {
  return polyline_distance(vertices, p);
}

Interval polyline_point_distance(std::span<const Vec3> vertices, const Vec3& p) noexcept {
  const FpEnvironmentGuard guard;
  return polyline_distance(vertices, p);
}

Interval polyline_ball_distance_range(const FpEnvironmentGuard& /*guard*/, std::span<const Vec3> vertices,
                                      const Ball& ball) noexcept {
  if (vertices.empty()) return {kInfinity, kInfinity};
  return ball_range(polyline_distance(vertices, ball.centre), ball.radius_m);
}

Interval polyline_ball_distance_range(std::span<const Vec3> vertices, const Ball& ball) noexcept {
  const FpEnvironmentGuard guard;
  return polyline_ball_distance_range(guard, vertices, ball);
}

void polyline_balls_distance_ranges(const FpEnvironmentGuard& guard, std::span<const Vec3> vertices,
                                    std::span<const Ball> balls, std::span<Interval> out) noexcept {
  const std::size_t n = balls.size() < out.size() ? balls.size() : out.size();
  for (std::size_t i = 0; i < n; ++i) out[i] = polyline_ball_distance_range(guard, vertices, balls[i]);
}

}  // namespace auvplan
