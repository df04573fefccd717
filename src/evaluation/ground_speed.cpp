// Ground-speed extremes over a current box (algorithms.md section 5.2; proofs in
// docs/evaluator.md "Ground speed").
#include "auvplan/evaluation/ground_speed.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/geometry/interval_math.hpp"

namespace auvplan {

CurrentBoxTrig make_current_box_trig(const Interval& speed_mps, const Interval& direction_rad, bool valid) noexcept {
  CurrentBoxTrig box;
  box.valid = valid;
  box.speed_lo_mps = speed_mps.lo() < 0.0 ? 0.0 : speed_mps.lo();
  box.speed_hi_mps = speed_mps.hi() < box.speed_lo_mps ? box.speed_lo_mps : speed_mps.hi();
  box.cos_lo = cos(Interval(direction_rad.lo()));
  box.sin_lo = sin(Interval(direction_rad.lo()));
  box.cos_hi = cos(Interval(direction_rad.hi()));
  box.sin_hi = sin(Interval(direction_rad.hi()));
  const Interval width = Interval(direction_rad.hi()) - Interval(direction_rad.lo());
  const Interval pi = interval_pi();
  const Interval two_pi = Interval(2.0) * pi;
  if (!width.is_finite() || width.hi() >= two_pi.lo()) {
    box.arc = DirectionArc::full;
  } else if (width.hi() < pi.lo()) {
    box.arc = DirectionArc::narrow;
  } else {
    box.arc = DirectionArc::wide;
  }
  return box;
}

LegFrame make_leg_frame(const Vec3& p, const Vec3& q) noexcept {
  LegFrame leg;
  leg.dx = Interval(q.x) - Interval(p.x);
  leg.dy = Interval(q.y) - Interval(p.y);
  leg.dz = Interval(q.z) - Interval(p.z);
  const Interval horizontal_sq = (square(leg.dx) + square(leg.dy)).nonnegative_by_construction();
  const Interval length_sq = (horizontal_sq + square(leg.dz)).nonnegative_by_construction();
  leg.length_m = sqrt_of_nonnegative_part(length_sq).value;
  leg.ex = leg.dx / leg.length_m;
  leg.ey = leg.dy / leg.length_m;
  const Interval k = sqrt_of_nonnegative_part(horizontal_sq).value / leg.length_m;
  // k = |e_h| / |e| lies in [0, 1] mathematically; intersect the enclosure with that range.
  leg.horizontal_fraction = Interval(std::max(0.0, std::min(1.0, k.lo())), std::max(0.0, std::min(1.0, k.hi())));
  return leg;
}

namespace {

struct GValue {
  Interval value;      // encloses g over the non-negative part of the discriminant
  Verdict discriminant_nonnegative = Verdict::Unknown;
};

// g(m, c) = m c + sqrt(V^2 - m^2 (1 - c^2)) for point m and c (algorithms.md section 5.1).
inline GValue g_at(double m, const Interval& c, const Interval& one_minus_c_sq, const Interval& v_sq) noexcept {
  const Interval mi(m);
  const Interval disc = v_sq - square(mi) * one_minus_c_sq;
  const SqrtOfNonnegativePart root = sqrt_of_nonnegative_part(disc);
  return {mi * c + root.value, root.argument_nonnegative};
}

}  // namespace

GroundSpeedBounds ground_speed_bounds(const LegFrame& leg, const CurrentBoxTrig& box, double auv_speed_mps) noexcept {
  GroundSpeedBounds out;
  if (!box.valid) return out;
  // cos(psi) at the two direction bounds (the corners of the box in direction).
  const Interval c_at_lo = box.cos_lo * leg.ex + box.sin_lo * leg.ey;
  const Interval c_at_hi = box.cos_hi * leg.ex + box.sin_hi * leg.ey;
  // Does the direction arc contain the track azimuth (u_max = 1) or its opposite (u_min = -1)?
  // Sign tests on cross products, answering "yes" whenever rounding leaves a doubt.
  bool along = true;
  bool against = true;
  if (box.arc != DirectionArc::full) {
    const Interval cross_lo = box.cos_lo * leg.dy - box.sin_lo * leg.dx;  // cross(a-, b)
    const Interval cross_hi = leg.dx * box.sin_hi - leg.dy * box.cos_hi;  // cross(b, a+)
    if (box.arc == DirectionArc::narrow) {
      along = cross_lo.hi() >= 0.0 && cross_hi.hi() >= 0.0;
      against = cross_lo.lo() <= 0.0 && cross_hi.lo() <= 0.0;
    } else {
      along = cross_lo.hi() >= 0.0 || cross_hi.hi() >= 0.0;
      against = cross_lo.lo() <= 0.0 || cross_hi.lo() <= 0.0;
    }
  }
  const double k_hi = leg.horizontal_fraction.hi();
  double c_up = along ? k_hi : std::max(c_at_lo.hi(), c_at_hi.hi());
  double c_dn = against ? -k_hi : std::min(c_at_lo.lo(), c_at_hi.lo());
  c_up = std::min(c_up, 1.0);
  c_dn = std::max(c_dn, -1.0);
  if (c_dn > c_up) c_dn = c_up;  // only possible through rounding of unrelated enclosures

  const Interval v_sq = square(Interval(auv_speed_mps));
  const double m_lo = box.speed_lo_mps;
  const double m_hi = box.speed_hi_mps;

  // ---- upper bound on the maximum: at c_up (Lemma 1), over m by concavity (Lemma 2) ----
  {
    const Interval c(c_up);
    const Interval s2 = (Interval(1.0) - square(c)).nonnegative_by_construction();
    double up = 0.0;
    if (c_up <= 0.0) {
      // g is non-increasing in m when cos(psi) <= 0: the maximum sits at m-.
      const GValue g = g_at(m_lo, c, s2, v_sq);
      up = g.discriminant_nonnegative == Verdict::Refuted ? 0.0 : g.value.hi();
    } else {
      // Always valid: g <= m c + V.
      const double crude = (Interval(m_hi) * c + Interval(auv_speed_mps)).hi();
      if (s2.lo() <= 0.0) {
        up = crude;
      } else {
        const Interval sin_psi = sqrt_of_nonnegative_part(s2).value;
        const Interval m_star = Interval(auv_speed_mps) * c / sin_psi;  // V cot(psi)
        if (m_star.hi() < m_lo) {
          const GValue g = g_at(m_lo, c, s2, v_sq);
          up = g.discriminant_nonnegative == Verdict::Refuted ? 0.0 : g.value.hi();
        } else if (m_star.lo() > m_hi) {
          const GValue g = g_at(m_hi, c, s2, v_sq);
          up = g.discriminant_nonnegative == Verdict::Refuted ? 0.0 : g.value.hi();
        } else {
          up = (Interval(auv_speed_mps) / sin_psi).hi();  // the global maximum V / sin(psi)
        }
        up = std::min(up, crude);
      }
    }
    out.max_upper_mps = up > 0.0 ? up : 0.0;  // g <= 0 everywhere: nothing passes
  }

  // ---- lower bound on the minimum: at c_dn, at both ends of the m-range (concavity) ----
  {
    const Interval c(c_dn);
    const Interval s2 = (Interval(1.0) - square(c)).nonnegative_by_construction();
    const GValue g_hi = g_at(m_hi, c, s2, v_sq);
    const GValue g_lo = g_at(m_lo, c, s2, v_sq);
    const double low = std::min(g_hi.value.lo(), g_lo.value.lo());
    out.all_passable = g_hi.discriminant_nonnegative == Verdict::Proven &&
                       g_lo.discriminant_nonnegative == Verdict::Proven && low > kMinimumGroundSpeed_mps;
    out.min_lower_mps = out.all_passable ? low : 0.0;
  }
  return out;
}

GroundSpeedBounds ground_speed_bounds(const Vec3& direction, const Interval& speed_mps, const Interval& direction_rad,
                                      double auv_speed_mps) noexcept {
  const LegFrame leg = make_leg_frame(Vec3{0.0, 0.0, 0.0}, direction);
  return ground_speed_bounds(leg, make_current_box_trig(speed_mps, direction_rad, true), auv_speed_mps);
}

double realised_ground_speed(double current_east_mps, double current_north_mps, double ex, double ey,
                             double auv_speed_mps) noexcept {
  const double along = current_east_mps * ex + current_north_mps * ey;
  const double cross_sq = current_east_mps * current_east_mps + current_north_mps * current_north_mps - along * along;
  const double disc = auv_speed_mps * auv_speed_mps - (cross_sq > 0.0 ? cross_sq : 0.0);
  if (disc < 0.0) return 0.0;
  const double s = along + std::sqrt(disc);
  return s > kMinimumGroundSpeed_mps ? s : 0.0;
}

PlainGroundSpeed plain_ground_speed_extremes(double ex, double ey, double horizontal_fraction,
                                             const PlainCurrentBox& box, double auv_speed_mps) noexcept {
  PlainGroundSpeed out;
  if (!box.valid) return out;
  constexpr double kPi = 3.14159265358979323846;
  const double c_at_lo = box.cos_lo * ex + box.sin_lo * ey;
  const double c_at_hi = box.cos_hi * ex + box.sin_hi * ey;
  bool along = true;
  bool against = true;
  if (box.width_rad < 2.0 * kPi) {
    const double cross_lo = box.cos_lo * ey - box.sin_lo * ex;
    const double cross_hi = ex * box.sin_hi - ey * box.cos_hi;
    if (box.width_rad < kPi) {
      along = cross_lo >= 0.0 && cross_hi >= 0.0;
      against = cross_lo <= 0.0 && cross_hi <= 0.0;
    } else {
      along = cross_lo >= 0.0 || cross_hi >= 0.0;
      against = cross_lo <= 0.0 || cross_hi <= 0.0;
    }
  }
  const double k = horizontal_fraction;
  const double c_up = std::min(1.0, along ? k : std::max(c_at_lo, c_at_hi));
  const double c_dn = std::max(-1.0, against ? -k : std::min(c_at_lo, c_at_hi));
  const double v_sq = auv_speed_mps * auv_speed_mps;
  auto g = [&](double m, double c, double s2, bool& ok) {
    const double disc = v_sq - m * m * s2;
    ok = disc >= 0.0;
    return m * c + std::sqrt(disc > 0.0 ? disc : 0.0);
  };
  {
    const double s2 = 1.0 - c_up * c_up;
    bool ok = true;
    double m_opt = box.speed_lo_mps;
    if (c_up > 0.0) {
      if (s2 <= 0.0) {
        m_opt = box.speed_hi_mps;
      } else {
        m_opt = std::clamp(auv_speed_mps * c_up / std::sqrt(s2), box.speed_lo_mps, box.speed_hi_mps);
      }
    }
    const double value = g(m_opt, c_up, s2, ok);
    out.max_mps = ok ? value : 0.0;
  }
  {
    const double s2 = 1.0 - c_dn * c_dn;
    bool ok_hi = true;
    bool ok_lo = true;
    const double low = std::min(g(box.speed_hi_mps, c_dn, s2, ok_hi), g(box.speed_lo_mps, c_dn, s2, ok_lo));
    out.all_passable = ok_hi && ok_lo && low > kMinimumGroundSpeed_mps;
    out.min_mps = out.all_passable ? low : 0.0;
  }
  return out;
}

}  // namespace auvplan
