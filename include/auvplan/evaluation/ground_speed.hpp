// Rigorous extremes of the ground speed along a leg over a current box (docs/design/algorithms.md#sec-5-2,
// Lemmas 1 and 2), and the same computation in plain doubles for the benchmark twin.
//
// The box of one cell: magnitude m in [m-, m+] (m- >= 0) and direction alpha in [alpha-, alpha+]
// (towards, counter-clockwise from east). Ground speed along the unit track e, with AUV water speed
// V: g = m cos(psi) + sqrt(V^2 - m^2 sin^2(psi)), cos(psi) = cos(alpha) e_x + sin(alpha) e_y.
// The proofs that the bounds below enclose {g} are in docs/evaluator.md ("Ground speed").
#pragma once

#include <cstdint>

#include "auvplan/config.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan {

// Ground speeds at or below this count as "cannot pass" (docs/design/algorithms.md#sec-5-2, eps_s).
inline constexpr double kMinimumGroundSpeed_mps = 1e-9;

enum class DirectionArc : std::uint8_t {
  narrow = 0,  // width certainly below pi
  wide = 1,    // width possibly >= pi, certainly below 2 pi
  full = 2,    // width possibly >= 2 pi: every direction
};

// The box of one cell with the cosines and sines of its direction bounds enclosed once at set-up.
// Layout: everything the fast path of ground_speed_bounds reads (speeds, midpoints, flags) lies in
// the first 64-byte cache line, the enclosures of the general path in the second; a route touches
// ~170 cells scattered over a grid larger than L2, so one line per cell instead of two matters
// (docs/evaluator.md section 10).
struct alignas(64) CurrentBoxTrig {
  double speed_lo_mps = 0.0;
  double speed_hi_mps = 0.0;
  // Midpoints of the four enclosures below, and whether all four are narrower than 1e-15 (then the
  // fast path of ground_speed_bounds may use them with a fixed error margin; docs/evaluator.md).
  double cos_lo_mid = 1.0, sin_lo_mid = 0.0, cos_hi_mid = 1.0, sin_hi_mid = 0.0;
  DirectionArc arc = DirectionArc::narrow;
  bool valid = false;
  bool narrow_trig = false;
  Interval cos_lo, sin_lo;  // cos, sin of direction lower bound
  Interval cos_hi, sin_hi;  // cos, sin of direction upper bound
};
// speed must be finite with lo >= 0 (a negative lower bound is raised to 0: magnitudes are >= 0);
// direction finite.
CurrentBoxTrig make_current_box_trig(const Interval& speed_mps, const Interval& direction_rad, bool valid) noexcept;

// The geometry of a leg p -> q (p != q) that the ground-speed bounds need.
struct LegFrame {
  Interval dx, dy, dz;           // enclose the exact differences q - p
  Interval length_m;             // encloses |q - p|
  Interval horizontal_m;         // encloses |(q - p)_h|
  Interval ex, ey;                      // enclose the horizontal components of the unit direction
  Interval horizontal_fraction;         // encloses k = |e_h| = cos(climb angle), within [0, 1]
  double ex_mid = 0.0, ey_mid = 0.0;    // midpoints of ex, ey
  bool narrow_direction = false;        // ex and ey narrower than 1e-14 (fast path allowed)
  double fast_margin = 0.0;             // error bound of the fast path's two-term sums
};
// Encloses the exact direction of p -> q: the differences are taken as intervals, so the frame is
// rigorous even when q - p is not exactly representable.
LegFrame make_leg_frame(const Vec3& p, const Vec3& q) noexcept;

struct GroundSpeedBounds {
  double max_upper_mps = 0.0;  // >= every feasible g over the box; <= eps: no realisation passes
  double min_lower_mps = 0.0;  // <= every g over the box when all_passable
  bool all_passable = false;   // proven: every realisation in the box passes with g > eps
};

// Rigorous bounds (docs/evaluator.md, Lemmas 1-2 evaluated in Interval arithmetic, critical
// directions 2 pi n and pi + 2 pi n included whenever they cannot be excluded).
GroundSpeedBounds ground_speed_bounds(const LegFrame& leg, const CurrentBoxTrig& box, double auv_speed_mps) noexcept;

// Convenience for tests: the bounds of a direction vector (non-zero) over a box given directly.
GroundSpeedBounds ground_speed_bounds(const Vec3& direction, const Interval& speed_mps, const Interval& direction_rad,
                                      double auv_speed_mps) noexcept;

// Exact ground speed of one realisation: current (east, north) along the unit track e; returns 0
// when the leg cannot be flown (cross current stronger than V, or no positive solution).
double realised_ground_speed(double current_east_mps, double current_north_mps, double ex, double ey,
                             double auv_speed_mps) noexcept;

// Plain-double twin (no rounding control, same formulas; benchmark baseline).
struct PlainCurrentBox {
  double speed_lo_mps = 0.0, speed_hi_mps = 0.0;
  double cos_lo = 1.0, sin_lo = 0.0, cos_hi = 1.0, sin_hi = 0.0;
  double width_rad = 0.0;
  bool valid = false;
};
struct PlainGroundSpeed {
  double max_mps = 0.0;
  double min_mps = 0.0;
  bool all_passable = false;
};
PlainGroundSpeed plain_ground_speed_extremes(double ex, double ey, double horizontal_fraction,
                                             const PlainCurrentBox& box, double auv_speed_mps) noexcept;

}  // namespace auvplan
