// Turning-radius checks and smoothness P1, P2 of a sampled route, in plain doubles
// (docs/design/algorithms.md#sec-7; docs/evaluator.md "Vehicle limits" and "Smoothness"). Shared by the
// rigorous evaluator and its plain twin. Not enclosures: the continuous, rigorous curvature check
// belongs to certification (docs/certification.md).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <span>

#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/geometry/vec3.hpp"
#include "evaluation/smoothness_atan2.hpp"

namespace auvplan::evaluation_detail {

struct ShapeSummary {
  double p1_rad = 0.0;
  double p2_rad = 0.0;
  double smoothness = 0.0;  // S = w1 P1 + w2 P2 (set by shape_pass)
};

// Legs shorter than this have no defined heading (docs/design/algorithms.md#sec-7: 1e-9 km).
inline constexpr double kShortLeg_m = 1e-6;

inline double wrap_angle(double a) noexcept {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  while (a > std::numbers::pi) a -= two_pi;
  while (a <= -std::numbers::pi) a += two_pi;
  return a;
}

// The vehicle's turning limit (a constraint: reported through on_violation(sample, amount)).
template <class OnTurningViolation>
void check_turning(std::span<const Vec3> pts, std::span<const Vec3> d1, std::span<const Vec3> d2,
                   const EvaluatorOptions& options, OnTurningViolation&& on_violation) {
  const std::size_t ns = pts.size();
  const double radius = options.min_turning_radius_m;
  // Turning radius, polyline: an arc of radius R tangent to two consecutive legs meeting at angle
  // phi needs R tan(phi/2) <= min(L1, L2)/2, with tan(phi/2) = |a x b| / (|a||b| + a.b).
  if (radius > 0.0) {
    // Each leg's vector and length serve two vertices. Most vertices turn far less than the limit:
    // the squared test (no square root, no division) rules those out when it clears the limit by
    // a relative 1e-11, far beyond the few ulps by which the rounded expressions can differ, so
    // the decision and the amount are those of the direct formula below.
    Vec3 b = ns > 1 ? pts[1] - pts[0] : Vec3{};
    double lb = norm(b);
    for (std::size_t s = 1; s + 1 < ns; ++s) {
      const Vec3 a = b;
      const double la = lb;
      b = pts[s + 1] - pts[s];
      lb = norm(b);
      if (la < kShortLeg_m || lb < kShortLeg_m) continue;
      const double denom = la * lb + dot(a, b);
      const double half_leg = 0.5 * std::min(la, lb);
      const Vec3 axb = cross(a, b);
      if (denom > 0.0) {
        const double limit = half_leg * denom;
        if (radius * radius * dot(axb, axb) <= limit * limit * (1.0 - 1e-11)) continue;
      }
      const double tan_half = denom > 0.0 ? norm(axb) / denom : std::numeric_limits<double>::infinity();
      if (radius * tan_half > half_leg) on_violation(s, tan_half / half_leg - 1.0 / radius);
    }
    // Curvature of the B-spline at the samples: kappa = |C' x C''| / |C'|^3 <= 1 / R.
    // Compared squared (kappa R > 1  <=>  |C' x C''|^2 R^2 > |C'|^6); kappa only on a violation.
    const double radius_sq = radius * radius;
    for (std::size_t s = 0; s < ns; ++s) {
      const double speed_sq = dot(d1[s], d1[s]);
      if (speed_sq < 1e-6) continue;  // C'(0) = C'(1) = 0 at the tripled end points; the end spans are straight
      const Vec3 c = cross(d1[s], d2[s]);
      const double cross_sq = dot(c, c);
      if (cross_sq * radius_sq > speed_sq * speed_sq * speed_sq) {
        const double speed = std::sqrt(speed_sq);
        on_violation(s, std::sqrt(cross_sq) / (speed * speed * speed) - 1.0 / radius);
      }
    }
  }
}

// Smoothness P1: horizontal heading changes; P2: pitch changes (default) or the seed's y-z angle.
inline ShapeSummary route_smoothness(std::span<const Vec3> pts, const EvaluatorOptions& options) noexcept {
  ShapeSummary out;
  const std::size_t ns = pts.size();
  bool have_heading = false;
  bool have_vertical = false;
  double heading = 0.0;
  double vertical = 0.0;
  for (std::size_t s = 0; s + 1 < ns; ++s) {
    const Vec3 d = pts[s + 1] - pts[s];
    const double horizontal = std::sqrt(d.x * d.x + d.y * d.y);
    if (horizontal >= kShortLeg_m) {
      const double h = smoothness_atan2(d.y, d.x);
      if (have_heading) out.p1_rad += std::fabs(wrap_angle(h - heading));
      heading = h;
      have_heading = true;
    }
    if (options.vertical_smoothness == VerticalSmoothness::pitch) {
      if (horizontal >= kShortLeg_m || std::fabs(d.z) >= kShortLeg_m) {
        const double v = smoothness_atan2(d.z, horizontal);
        if (have_vertical) out.p2_rad += std::fabs(v - vertical);
        vertical = v;
        have_vertical = true;
      }
    } else if (d.y * d.y + d.z * d.z >= kShortLeg_m * kShortLeg_m) {
      const double v = smoothness_atan2(d.y, d.z);
      if (have_vertical) out.p2_rad += std::fabs(wrap_angle(v - vertical));
      vertical = v;
      have_vertical = true;
    }
  }
  return out;
}

// The shape pass both evaluators make: the turning limit at every sample (each violation to
// `on_turning(sample, amount)`) and, for a report evaluation, the smoothness; a search evaluation
// does not need it (docs/evaluator.md §10) and gets NaN.
template <class OnTurningViolation>
ShapeSummary shape_pass(std::span<const Vec3> pts, std::span<const Vec3> d1, std::span<const Vec3> d2,
                        const EvaluatorOptions& options, EvaluationPurpose purpose,
                        OnTurningViolation&& on_turning) {
  check_turning(pts, d1, d2, options, on_turning);
  if (purpose != EvaluationPurpose::report) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  ShapeSummary shape = route_smoothness(pts, options);
  shape.smoothness = options.w1 * shape.p1_rad + options.w2 * shape.p2_rad;
  return shape;
}

}  // namespace auvplan::evaluation_detail
