// Rigorous distance bounds between points, segments and balls (geometry/distance_bounds.cpp).
// Each function taking a FpEnvironmentGuard& expects the caller to hold a guard (batch use);
// the overloads without it take one themselves.
#pragma once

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
// distance (algorithms.md section 6). lo() bounds the closest approach from below, hi() bounds the
// farthest from above.
Interval segment_ball_distance_range(const FpEnvironmentGuard& guard, const Segment3& s, const Ball& ball) noexcept;
Interval segment_ball_distance_range(const Segment3& s, const Ball& ball) noexcept;

}  // namespace auvplan
