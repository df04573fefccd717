// Ground-speed extremes over a current box (docs/design/algorithms.md#sec-5-2; proofs in
// docs/evaluator.md "Ground speed").
#include "auvplan/evaluation/ground_speed.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/geometry/interval_math.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "evaluation/ground_speed_fast.hpp"

namespace auvplan {

namespace {

// Encloses [sqrt(lo), sqrt(hi)] for 0 <= lo <= hi with one square root when the interval is
// narrow: if hi <= lo (1 + 2^-48) then sqrt(hi) <= sqrt(lo) (1 + 2^-49), and the computed
// s = fl(sqrt(lo)) >= sqrt(lo)(1 - 2^-53), so s (1 + 2^-48), rounded up, bounds sqrt(hi).
inline void sqrt_pair(double lo, double hi, double& root_lo, double& root_hi) noexcept {
  const double s = lo > 0.0 ? std::sqrt(lo) : 0.0;
  const double lowered = round_down(s);
  root_lo = lowered < 0.0 ? 0.0 : lowered;
  if (lo > 0.0 && hi <= round_down(lo * (1.0 + 0x1p-48))) {
    root_hi = round_up(s * (1.0 + 0x1p-48));
  } else {
    root_hi = hi > 0.0 ? round_up(std::sqrt(hi)) : 0.0;
  }
}

}  // namespace

CurrentBoxTrig make_current_box_trig(const Interval& speed_mps, const Interval& direction_rad, bool valid) noexcept {
  const FpEnvironmentGuard guard;
  CurrentBoxTrig box;
  box.valid = valid;
  box.speed_lo_mps = speed_mps.lo() < 0.0 ? 0.0 : speed_mps.lo();
  box.speed_hi_mps = speed_mps.hi() < box.speed_lo_mps ? box.speed_lo_mps : speed_mps.hi();
  box.cos_lo = cos(Interval(direction_rad.lo()));
  box.sin_lo = sin(Interval(direction_rad.lo()));
  box.cos_hi = cos(Interval(direction_rad.hi()));
  box.sin_hi = sin(Interval(direction_rad.hi()));
  box.cos_lo_mid = box.cos_lo.midpoint();
  box.sin_lo_mid = box.sin_lo.midpoint();
  box.cos_hi_mid = box.cos_hi.midpoint();
  box.sin_hi_mid = box.sin_hi.midpoint();
  box.narrow_trig = box.cos_lo.width() <= 1e-15 && box.sin_lo.width() <= 1e-15 && box.cos_hi.width() <= 1e-15 &&
                    box.sin_hi.width() <= 1e-15;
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

namespace {

// The general path of make_leg_frame: outward-rounded interval steps.
LegFrame interval_leg_frame(const Vec3& p, const Vec3& q) noexcept {
  LegFrame leg;
  leg.dx = Interval(q.x) - Interval(p.x);
  leg.dy = Interval(q.y) - Interval(p.y);
  leg.dz = Interval(q.z) - Interval(p.z);
  const Interval horizontal_sq = (square(leg.dx) + square(leg.dy)).nonnegative_by_construction();
  const Interval length_sq = (horizontal_sq + square(leg.dz)).nonnegative_by_construction();
  double l_lo = 0.0, l_hi = 0.0, h_lo = 0.0, h_hi = 0.0;
  sqrt_pair(length_sq.lo(), length_sq.hi(), l_lo, l_hi);
  sqrt_pair(horizontal_sq.lo(), horizontal_sq.hi(), h_lo, h_hi);
  leg.length_m = Interval(l_lo, l_hi);
  leg.horizontal_m = Interval(h_lo, h_hi);
  Interval k = Interval(0.0, 1.0);
  if (l_lo > 0.0) {
    // 1 / |d| enclosed with two divisions, then products (cheaper than three interval divisions).
    const Interval inverse_length(round_down(1.0 / l_hi), round_up(1.0 / l_lo));
    leg.ex = leg.dx * inverse_length;
    leg.ey = leg.dy * inverse_length;
    k = Interval(round_down(h_lo * inverse_length.lo()), round_up(h_hi * inverse_length.hi()));
  } else {
    leg.ex = Interval(-1.0, 1.0);
    leg.ey = Interval(-1.0, 1.0);
  }
  // k = |e_h| / |e| lies in [0, 1] mathematically; intersect the enclosure with that range.
  leg.horizontal_fraction = Interval(std::max(0.0, std::min(1.0, k.lo())), std::max(0.0, std::min(1.0, k.hi())));
  leg.ex_mid = leg.ex.midpoint();
  leg.ey_mid = leg.ey.midpoint();
  const double we = std::max(leg.ex.width(), leg.ey.width());
  leg.narrow_direction = we <= 1e-14;
  // |cos(a) e_x + sin(a) e_y - (c~ e~_x + s~ e~_y)| <= 2 (w_trig + w_e + w_trig w_e) + 3u * 2.01 with
  // w_trig <= 1e-15 (narrow_trig) and w_e = we: 2 we + 3e-15 bounds it (docs/evaluator.md).
  leg.fast_margin = round_up(2.0 * we + 3e-15);
  return leg;
}

}  // namespace

// The fast path of make_leg_frame: plain doubles with a-priori relative error bounds
// (docs/evaluator.md, "Leg frame"). With u = 2^-53: each difference d = fl(q - p) is within u|d_e|
// of the exact one (a correctly rounded subtraction; exact when it is 0 or subnormal). If every
// non-zero |d| >= 2^-500, no square underflows and all sums are of non-negative terms, so
//   h2 = fl(dx^2 + dy^2) has relative error <= 4.01u and L2 = fl(h2 + dz^2) <= 5.01u;
//   h = fl(sqrt(h2)) <= 3.01u, L = fl(sqrt(L2)) <= 3.51u; 1/L <= 4.52u;
//   ex = fl(dx / L) and ey: <= 6.53u relative, so (|ex| <= 1) within 6.6u absolute;
//   k = fl(h (1/L)) <= 8.54u.
// Enclosures: L (1 -+ 2^-50) rounded (8u > 3.51u + the rounding u of the shift), h likewise,
// ex +- 2^-50 (8u > 6.6u + u), k (1 -+ 2^-49) (16u > 8.54u + u).
LegFrame make_leg_frame(const Vec3& p, const Vec3& q) noexcept {
  const double dx = q.x - p.x;
  const double dy = q.y - p.y;
  const double dz = q.z - p.z;
  constexpr double kTiny = 0x1p-500;
  const auto representable = [](double d) { return d == 0.0 || std::fabs(d) >= kTiny; };
  const double h2 = dx * dx + dy * dy;
  const double l2 = h2 + dz * dz;
  if (!representable(dx) || !representable(dy) || !representable(dz) || !(l2 > 0.0)) return interval_leg_frame(p, q);
  const double h = std::sqrt(h2);
  const double l = std::sqrt(l2);
  const double inverse = 1.0 / l;
  const double ex = dx * inverse;
  const double ey = dy * inverse;
  const double k = h * inverse;
  // ex, ey have half-width 2^-50 around ex_mid, ey_mid; the fast ground-speed margin from it.
  constexpr double kHalfWidth = 0x1p-50;
  // One aggregate initialisation (a default-constructed LegFrame would first zero its 176 bytes).
  // The differences are enclosed exactly as Interval(q) - Interval(p) encloses them: for finite
  // operands that operator is round_down / round_up of fl(q - p).
  return LegFrame{Interval(round_down(dx), round_up(dx)),
                  Interval(round_down(dy), round_up(dy)),
                  Interval(round_down(dz), round_up(dz)),
                  Interval(l - l * 0x1p-50, l + l * 0x1p-50),
                  Interval(h - h * 0x1p-50, h + h * 0x1p-50),
                  Interval(ex - 0x1p-50, ex + 0x1p-50),
                  Interval(ey - 0x1p-50, ey + 0x1p-50),
                  Interval(std::max(0.0, k - k * 0x1p-49), std::min(1.0, k + k * 0x1p-49)),
                  ex,
                  ey,
                  true,
                  round_up(2.0 * (2.0 * kHalfWidth) + 3e-15)};
}

namespace {

struct GValue {
  Interval value;      // encloses g over the non-negative part of the discriminant
  Verdict discriminant_nonnegative = Verdict::Unknown;
};

// 1 - c^2 for a point c in [-1, 1], enclosed (>= 0 by construction).
inline Interval one_minus_square(double c) noexcept {
  const double c2 = c * c;
  const double lo = round_down(1.0 - round_up(c2));
  return {lo < 0.0 ? 0.0 : lo, round_up(1.0 - round_down(c2))};
}

// g(m, c) = m c + sqrt(V^2 - m^2 (1 - c^2)) for point m >= 0 and c (docs/design/algorithms.md#sec-5-1),
// with the interval operations specialised to point and non-negative operands.
inline GValue g_at(double m, double c, const Interval& s2, const Interval& v_sq) noexcept {
  const double m2 = m * m;
  const double prod_lo = round_down(round_down(m2) * s2.lo());
  const double prod_hi = round_up(round_up(m2) * s2.hi());
  const double disc_lo = round_down(v_sq.lo() - prod_hi);
  const double disc_hi = round_up(v_sq.hi() - (prod_lo < 0.0 ? 0.0 : prod_lo));
  GValue out;
  out.discriminant_nonnegative = disc_lo >= 0.0 ? Verdict::Proven : (disc_hi < 0.0 ? Verdict::Refuted : Verdict::Unknown);
  double root_lo = 0.0, root_hi = 0.0;
  sqrt_pair(disc_lo > 0.0 ? disc_lo : 0.0, disc_hi > 0.0 ? disc_hi : 0.0, root_lo, root_hi);
  const double mc = m * c;
  out.value = Interval(round_down(round_down(mc) + (root_lo < 0.0 ? 0.0 : root_lo)), round_up(round_up(mc) + root_hi));
  return out;
}

// ---- upper bound on the maximum: at c_up (Lemma 1), over m by concavity (Lemma 2) ----
// Outward-rounded interval evaluation; always applicable.
double general_upper(double c_up, double m_lo, double m_hi, double auv_speed_mps, const Interval& v_sq) noexcept {
  const Interval s2 = one_minus_square(c_up);
  double up = 0.0;
  if (c_up <= 0.0) {
    // g is non-increasing in m when cos(psi) <= 0: the maximum sits at m-.
    const GValue g = g_at(m_lo, c_up, s2, v_sq);
    up = g.discriminant_nonnegative == Verdict::Refuted ? 0.0 : g.value.hi();
  } else {
    // Always valid: g <= m c + V.
    const double crude = round_up(round_up(m_hi * c_up) + auv_speed_mps);
    if (s2.lo() <= 0.0) {
      up = crude;
    } else {
      double sin_lo = 0.0, sin_hi = 0.0;
      sqrt_pair(s2.lo(), s2.hi(), sin_lo, sin_hi);
      // m* = V cot(psi) = V c / sin(psi) compared with m- and m+ without dividing:
      // m* < m- certainly if (V c)+ < (m- sin(psi)-), m* > m+ certainly if (V c)- > (m+ sin(psi)+).
      const double vc = auv_speed_mps * c_up;
      const bool below = round_up(vc) < round_down(m_lo * sin_lo);
      const bool above = round_down(vc) > round_up(m_hi * sin_hi);
      if (below) {
        const GValue g = g_at(m_lo, c_up, s2, v_sq);
        up = g.discriminant_nonnegative == Verdict::Refuted ? 0.0 : g.value.hi();
      } else if (above) {
        const GValue g = g_at(m_hi, c_up, s2, v_sq);
        up = g.discriminant_nonnegative == Verdict::Refuted ? 0.0 : g.value.hi();
      } else {
        // The global maximum V / sin(psi).
        up = sin_lo > 0.0 ? round_up(auv_speed_mps / sin_lo) : std::numeric_limits<double>::infinity();
      }
      up = std::min(up, crude);
    }
  }
  return up > 0.0 ? up : 0.0;  // g <= 0 everywhere: nothing passes
}

// ---- lower bound on the minimum: at c_dn, at the ends of the m-range (concavity) ----
void general_lower(double c_dn, double m_lo, double m_hi, const Interval& v_sq, GroundSpeedBounds& out) noexcept {
  const Interval s2 = one_minus_square(c_dn);
  const GValue g_hi = g_at(m_hi, c_dn, s2, v_sq);
  bool proven = g_hi.discriminant_nonnegative == Verdict::Proven;
  double low = g_hi.value.lo();
  // For cos(psi) <= 0, g is non-increasing in m (Lemma 2): m+ alone gives the minimum, and the
  // discriminant, decreasing in m, is non-negative at m- too. Otherwise both ends count.
  if (c_dn > 0.0 && m_lo < m_hi) {
    const GValue g_lo = g_at(m_lo, c_dn, s2, v_sq);
    proven = proven && g_lo.discriminant_nonnegative == Verdict::Proven;
    low = std::min(low, g_lo.value.lo());
  }
  out.all_passable = proven && low > kMinimumGroundSpeed_mps;
  out.min_lower_mps = out.all_passable ? low : 0.0;
}

}  // namespace

GroundSpeedBounds ground_speed_bounds(const LegFrame& leg, const CurrentBoxTrig& box, double auv_speed_mps) noexcept {
  GroundSpeedBounds out;
  if (!box.valid) return out;
  const double k_hi = leg.horizontal_fraction.hi();
  bool along = true;
  bool against = true;
  double c_up = 0.0;
  double c_dn = 0.0;
  if (box.narrow_trig && leg.narrow_direction) {
    evaluation_detail::fast_cos_range(leg, box, c_up, c_dn);
  } else {
    // cos(psi) at the two direction bounds (the corners of the box in direction).
    const Interval c_at_lo = box.cos_lo * leg.ex + box.sin_lo * leg.ey;
    const Interval c_at_hi = box.cos_hi * leg.ex + box.sin_hi * leg.ey;
    // Does the direction arc contain the track azimuth (u_max = 1) or its opposite (u_min = -1)?
    // Sign tests on cross products, answering "yes" whenever rounding leaves a doubt.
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
    c_up = along ? k_hi : std::max(c_at_lo.hi(), c_at_hi.hi());
    c_dn = against ? -k_hi : std::min(c_at_lo.lo(), c_at_hi.lo());
  }
  evaluation_detail::clamp_cos_range(c_up, c_dn);

  const double m_lo = box.speed_lo_mps;
  const double m_hi = box.speed_hi_mps;
  const bool fast_domain = evaluation_detail::in_fast_domain(auv_speed_mps, m_hi);
  const double v_sq = auv_speed_mps * auv_speed_mps;
  bool upper_done = false;
  bool lower_done = false;
  if (fast_domain) {
    upper_done = evaluation_detail::fast_upper(c_up, m_lo, m_hi, auv_speed_mps, v_sq, out.max_upper_mps);
    lower_done = evaluation_detail::fast_lower(c_dn, m_lo, m_hi, auv_speed_mps, v_sq, out);
  }
  if (!upper_done || !lower_done) {
    const Interval v_sq_enclosed = square(Interval(auv_speed_mps));
    if (!upper_done) out.max_upper_mps = general_upper(c_up, m_lo, m_hi, auv_speed_mps, v_sq_enclosed);
    if (!lower_done) general_lower(c_dn, m_lo, m_hi, v_sq_enclosed, out);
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
