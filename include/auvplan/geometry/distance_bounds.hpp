// Rigorous distance bounds between points, segments, polylines and balls
// (geometry/distance_bounds.cpp; proofs in docs/numerics-intervals.md, "Point-segment distance").
//
// Each function taking a FpEnvironmentGuard& expects the caller to hold a guard (batch use); the
// overloads without it take one themselves, so they are correct in any caller environment (FTZ/DAZ,
// directed rounding: tests/unit/fp_hostile_environment_test.cpp).
//
// Every result is a closed interval containing the exact real distance computed from the exact
// double inputs. Finite inputs of any magnitude are handled (the fast path covers the stated input
// domain |x| <= 1e7 m and more; other finite inputs take the interval path). A NaN or infinite
// coordinate, or a ball radius that is negative or NaN, gives the uninformative [0, +inf]: callers
// validate data at the boundary (in_input_domain in vec3.hpp).
#pragma once

#include <optional>
#include <span>

#include "auvplan/config.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan {

// Encloses the Euclidean distance from p to the closed segment s (a degenerate segment a == b is
// the point a).
Interval point_segment_distance(const FpEnvironmentGuard& guard, const Vec3& p, const Segment3& s) noexcept;
Interval point_segment_distance(const Vec3& p, const Segment3& s) noexcept;

// A hazard whose true position is anywhere in `ball`: encloses the set of possible distances
// between the hazard and the segment, [max(0, rho - r), rho + r] with rho the centre-segment
// distance (docs/design/algorithms.md#sec-6). lo() bounds the closest approach from below, hi() bounds the
// farthest from above.
Interval segment_ball_distance_range(const FpEnvironmentGuard& guard, const Segment3& s, const Ball& ball) noexcept;
Interval segment_ball_distance_range(const Segment3& s, const Ball& ball) noexcept;

// Batch entry points (one guard for a whole route). The polyline is vertices[0], vertices[1], ...;
// a single vertex is a point. An empty polyline has no points: the result is [+inf, +inf].
//
// Encloses min over the polyline's legs of the point-leg distance.
Interval polyline_point_distance(const FpEnvironmentGuard& guard, std::span<const Vec3> vertices,
                                 const Vec3& p) noexcept;
Interval polyline_point_distance(std::span<const Vec3> vertices, const Vec3& p) noexcept;
// Encloses [max(0, rho_min - r), rho_min + r] with rho_min the distance from the ball's centre to
// the polyline (docs/design/algorithms.md#sec-6: the closest approach drives the danger H+ and H-).
Interval polyline_ball_distance_range(const FpEnvironmentGuard& guard, std::span<const Vec3> vertices,
                                      const Ball& ball) noexcept;
Interval polyline_ball_distance_range(std::span<const Vec3> vertices, const Ball& ball) noexcept;
// The same for many balls at once: out[i] = polyline_ball_distance_range(vertices, balls[i]).
// Precondition out.size() >= balls.size() (extra entries are left untouched).
void polyline_balls_distance_ranges(const FpEnvironmentGuard& guard, std::span<const Vec3> vertices,
                                    std::span<const Ball> balls, std::span<Interval> out) noexcept;

// The two implementations behind point_segment_distance, exposed so that tests can exercise and
// compare each one (docs/numerics-intervals.md):
//  - the fast path: plain double arithmetic with an a-priori forward error bound; returns nullopt
//    when the bound cannot decide which piece of the distance function applies, when the segment
//    is shorter than 2^-50 m, or when an intermediate could overflow;
//  - the interval path: outward-rounded Interval arithmetic, valid for every finite input.
std::optional<Interval> point_segment_distance_fast_path(const FpEnvironmentGuard& guard, const Vec3& p,
                                                         const Segment3& s) noexcept;
Interval point_segment_distance_interval_path(const FpEnvironmentGuard& guard, const Vec3& p,
                                              const Segment3& s) noexcept;

}  // namespace auvplan
