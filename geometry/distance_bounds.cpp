// Rigorous point-segment and segment-ball distance bounds (algorithms.md section 6).
#include "auvplan/geometry/distance_bounds.hpp"

namespace auvplan {

namespace {

Interval squared_distance_enclosure(const Vec3& p, const Segment3& s) noexcept {
  const IntervalVec3 ap = to_interval(p) - to_interval(s.a);
  if (s.a == s.b) return squared_norm(ap);
  const IntervalVec3 d = to_interval(s.b) - to_interval(s.a);
  const Interval dd = squared_norm(d);
  const Interval along = dot(ap, d);  // t* = along / dd before clamping
  const Interval beyond_end = along - dd;
  // Which piece of the distance function applies: before a, after b, or the interior. Where the
  // sign is not decided, every possible piece is included (the function is continuous, so the
  // hull of the possible pieces' enclosures contains the true value).
  const bool maybe_before = along.lo() <= 0.0;
  const bool maybe_after = beyond_end.hi() >= 0.0;
  const bool maybe_inside = along.hi() > 0.0 && beyond_end.lo() < 0.0;
  bool have = false;
  Interval result;
  auto include = [&](const Interval& piece) {
    result = have ? hull(result, piece) : piece;
    have = true;
  };
  if (maybe_before) include(squared_norm(ap));
  if (maybe_after) include(squared_norm(to_interval(p) - to_interval(s.b)));
  if (maybe_inside) include((squared_norm(cross(d, ap)) / dd).nonnegative_by_construction());
  return result;
}

}  // namespace

Interval point_segment_distance(const FpEnvironmentGuard& /*guard*/, const Vec3& p, const Segment3& s) noexcept {
  return sqrt_of_nonnegative_part(squared_distance_enclosure(p, s)).value;
}

Interval point_segment_distance(const Vec3& p, const Segment3& s) noexcept {
  const FpEnvironmentGuard guard;
  return point_segment_distance(guard, p, s);
}

Interval segment_ball_distance_range(const FpEnvironmentGuard& guard, const Segment3& s, const Ball& ball) noexcept {
  const Interval rho = point_segment_distance(guard, ball.centre, s);
  const double nearest = round_down(rho.lo() - ball.radius_m);
  return {nearest < 0.0 ? 0.0 : nearest, round_up(rho.hi() + ball.radius_m)};
}

Interval segment_ball_distance_range(const Segment3& s, const Ball& ball) noexcept {
  const FpEnvironmentGuard guard;
  return segment_ball_distance_range(guard, s, ball);
}

}  // namespace auvplan
