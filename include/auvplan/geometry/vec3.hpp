// Points and vectors in auvplan's local metric frame.
//
// Frame convention (everywhere inside the library): metres, x east, y north, z UP, with z = 0 at
// the sea surface, so a point 100 m deep has z = -100 and the seabed's elevation is negative.
// Geographic input and output (lon, lat, depth positive down) are converted at the boundary
// (src/environment/, docs/data.md).
#pragma once

#include <cmath>

#include "auvplan/config.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan {

// A point or vector with double coordinates; each coordinate is an exact input value.
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend constexpr bool operator==(const Vec3&, const Vec3&) noexcept = default;
};

// Plain floating-point helpers (not enclosures): for heuristics, sampling and plain-double twins.
constexpr Vec3 operator+(const Vec3& a, const Vec3& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
constexpr double dot(const Vec3& a, const Vec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) noexcept { return std::sqrt(dot(a, a)); }
inline bool is_finite(const Vec3& a) noexcept {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// A box of points: each coordinate an Interval. Arithmetic is rigorous (outward rounded).
struct IntervalVec3 {
  Interval x;
  Interval y;
  Interval z;
};
inline IntervalVec3 to_interval(const Vec3& a) noexcept { return {Interval(a.x), Interval(a.y), Interval(a.z)}; }
inline IntervalVec3 operator+(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline IntervalVec3 operator-(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline IntervalVec3 operator*(const Interval& s, const IntervalVec3& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
inline Interval dot(const IntervalVec3& a, const IntervalVec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline IntervalVec3 cross(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Interval squared_norm(const IntervalVec3& a) noexcept {
  return (square(a.x) + square(a.y) + square(a.z)).nonnegative_by_construction();
}

// The supported input domain (docs/numerics.md): finite coordinates with |x| <= 1e7 m.
inline constexpr double kMaxCoordinateMagnitude_m = 1e7;
inline bool in_input_domain(const Vec3& a) noexcept {
  return is_finite(a) && std::fabs(a.x) <= kMaxCoordinateMagnitude_m && std::fabs(a.y) <= kMaxCoordinateMagnitude_m &&
         std::fabs(a.z) <= kMaxCoordinateMagnitude_m;
}

// A straight segment from a to b (a leg of a route, an edge).
struct Segment3 {
  Vec3 a;
  Vec3 b;
};

// A hazard source whose true position is anywhere in this closed ball.
struct Ball {
  Vec3 centre;
  double radius_m = 0.0;
};

}  // namespace auvplan
