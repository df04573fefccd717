// Plain-double evaluation of the ground speed g(m, c) = m c + sqrt(V^2 - m^2 (1 - c^2)) with an
// a-priori error bound (docs/evaluator.md, "Fast path"), used by ground_speed_bounds instead of
// the outward-rounded interval steps whenever its precondition holds. Not installed; the property
// test tests/property/ground_speed_fast_test.cpp checks it against MPFR.
#pragma once

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "auvplan/evaluation/ground_speed.hpp"

namespace auvplan::evaluation_detail {

// Domain of the fast path: V in [2^-100, 2^100] and m in [0, 2^100], so that no square overflows
// and any underflow (at most 2^-1074 per operation) is negligible against u V^2 >= 2^-253.
inline constexpr double kFastSpeedMin_mps = 0x1p-100;
inline constexpr double kFastSpeedMax_mps = 0x1p100;

struct FastGroundSpeed {
  double lo = 0.0;  // <= g(m, c)
  double hi = 0.0;  // >= g(m, c)
  bool ok = false;  // the discriminant is proven > 0 and [lo, hi] encloses g; false: use intervals
};

// Requires round-to-nearest without FTZ/DAZ (the evaluator's FpEnvironmentGuard), |c| <= 1, m and V
// in the domain above and v_sq = fl(V * V). With u = 2^-53 and S = V^2 + m^2:
//   s2 = fl(1 - fl(c c)) is within 1.01u of 1 - c^2 (and 0 <= s2 <= 1);
//   p = fl(fl(m m) s2) is within 3.02u m^2 of m^2 (1 - c^2);
//   d = fl(v_sq - p) is within E = 4.03u S of the discriminant D = V^2 - m^2 (1 - c^2).
//   If d >= 2^-6 fl(v_sq + fl(m m)) (>= 2^-6 S (1 - 2u)), then D >= d - E > 0 (proven passable)
//   and |sqrt(D) - fl(sqrt(d))| <= E / sqrt(d) + u sqrt(d) <= (32.3 + 1.01)u sqrt(S)
//   <= 33.4u (V + m). Adding fl(m c) (error <= u m) and rounding the sum (<= 1.0001u (2m + V))
//   gives |fl(fl(m c) + r) - g| <= 36.5u (V + m).
//   The margin err = fl(2^-47 fl(V + m)) >= 64u (V + m)(1 - 2u), and rounding g +- err adds at
//   most 1.01u (V + m), so [fl(g - err), fl(g + err)] encloses g with 26u (V + m) to spare
//   (about 1e-15 relative: the enclosure is as tight as the interval evaluation's).
//   Otherwise (a discriminant within 2^-6 S of zero: a current nearly as strong as the vehicle
//   across the track) ok = false and the caller evaluates with intervals.
inline FastGroundSpeed fast_ground_speed(double m, double c, double auv_speed_mps, double v_sq) noexcept {
  FastGroundSpeed out;
  const double s2 = 1.0 - c * c;
  const double m2 = m * m;
  const double d = v_sq - m2 * s2;
  if (!(d >= 0x1p-6 * (v_sq + m2))) return out;
  const double g = m * c + std::sqrt(d);
  const double err = 0x1p-47 * (auv_speed_mps + m);
  out.lo = g - err;
  out.hi = g + err;
  out.ok = true;
  return out;
}

// fast_ground_speed without the early return: the same lo, hi (and ok) whenever ok; when not ok the
// values are meaningless (the square root of a clamped discriminant) and must not be used.
inline FastGroundSpeed fast_ground_speed_branch_free(double m, double c, double auv_speed_mps, double v_sq) noexcept {
  const double s2 = 1.0 - c * c;
  const double m2 = m * m;
  const double d = v_sq - m2 * s2;
  FastGroundSpeed out;
  out.ok = d >= 0x1p-6 * (v_sq + m2);
  const double g = m * c + std::sqrt(d > 0.0 ? d : 0.0);
  const double err = 0x1p-47 * (auv_speed_mps + m);
  out.lo = g - err;
  out.hi = g + err;
  return out;
}

inline bool in_fast_domain(double auv_speed_mps, double speed_hi_mps) noexcept {
  return auv_speed_mps >= kFastSpeedMin_mps && auv_speed_mps <= kFastSpeedMax_mps && speed_hi_mps <= kFastSpeedMax_mps;
}

// The range [c_dn, c_up] of cos(psi) over the box's direction arc when the trigonometric inputs are
// known to within 1e-15 (box.narrow_trig) and the direction components to within 1e-14
// (leg.narrow_direction), all bounded by 1 (+1e-14) in magnitude: each two-term sum below is then
// within leg.fast_margin of its exact value (docs/evaluator.md, "Fast path").
inline void fast_cos_range(const LegFrame& leg, const CurrentBoxTrig& box, double& c_up, double& c_dn) noexcept {
  const double k_hi = leg.horizontal_fraction.hi();
  bool along = true;
  bool against = true;
  const double kMargin = leg.fast_margin;
  const double c_at_lo = box.cos_lo_mid * leg.ex_mid + box.sin_lo_mid * leg.ey_mid;
  const double c_at_hi = box.cos_hi_mid * leg.ex_mid + box.sin_hi_mid * leg.ey_mid;
  if (box.arc != DirectionArc::full) {
    const double cross_lo = box.cos_lo_mid * leg.ey_mid - box.sin_lo_mid * leg.ex_mid;  // cross(a-, e) / k
    const double cross_hi = leg.ex_mid * box.sin_hi_mid - leg.ey_mid * box.cos_hi_mid;  // cross(e, a+) / k
    const bool lo_may_be_nonneg = cross_lo + kMargin >= 0.0;
    const bool hi_may_be_nonneg = cross_hi + kMargin >= 0.0;
    const bool lo_may_be_nonpos = cross_lo - kMargin <= 0.0;
    const bool hi_may_be_nonpos = cross_hi - kMargin <= 0.0;
    if (box.arc == DirectionArc::narrow) {
      along = lo_may_be_nonneg && hi_may_be_nonneg;
      against = lo_may_be_nonpos && hi_may_be_nonpos;
    } else {
      along = lo_may_be_nonneg || hi_may_be_nonneg;
      against = lo_may_be_nonpos || hi_may_be_nonpos;
    }
  }
  c_up = along ? k_hi : std::max(c_at_lo, c_at_hi) + kMargin;
  c_dn = against ? -k_hi : std::min(c_at_lo, c_at_hi) - kMargin;
}

// cos(psi) lies in [-1, 1]; c_dn > c_up is only possible through rounding of unrelated enclosures.
inline void clamp_cos_range(double& c_up, double& c_dn) noexcept {
  c_up = std::min(c_up, 1.0);
  c_dn = std::max(c_dn, -1.0);
  if (c_dn > c_up) c_dn = c_up;
}

// The upper bound on the maximum and the lower bound on the minimum of g over the box (Lemmas 1
// and 2, the same case analysis as general_upper / general_lower in ground_speed.cpp) in plain
// doubles with a-priori error bounds (docs/evaluator.md "Fast path"); false when a discriminant is
// too close to zero for the bound, and the caller then uses the interval versions. Every comparison that selects a case is
// made with a relative margin of 2^-50 (8u) on each side, which exceeds the rounding of its
// operands (at most 3u), so a case is only taken when it is certain; the undecided case takes the
// global maximum V / sin(psi), valid for every m.
inline bool fast_upper(double c_up, double m_lo, double m_hi, double auv_speed_mps, double v_sq, double& upper) noexcept {
  double up = 0.0;
  if (c_up <= 0.0) {
    const auto g = fast_ground_speed(m_lo, c_up, auv_speed_mps, v_sq);
    if (!g.ok) return false;
    up = g.hi;
  } else {
    // m c + V >= g; computed within 2u (relative, all terms positive), raised by 4u.
    const double sum = m_hi * c_up + auv_speed_mps;
    const double crude = sum + sum * 0x1p-51;
    // 1 - c^2 is within 1.01u of s2; +-4u (rounding of the shift included) encloses it.
    const double s2 = 1.0 - c_up * c_up;
    const double sin2_lo = s2 - 0x1p-51;
    if (sin2_lo <= 0.0) {
      up = crude;
    } else {
      // m* = V c / sin(psi) against [m-, m+], compared squared (all sides >= 0 as c > 0), so no
      // square root: (V c)^2 is computed within 3u, m^2 sin^2 within 2.01u of m^2 times the
      // enclosing sin^2 bound.
      const double sin2_hi = s2 + 0x1p-51;
      const double vc = auv_speed_mps * c_up;
      const double vc_sq = vc * vc;
      const double lo_side = m_lo * m_lo * sin2_lo;
      const double hi_side = m_hi * m_hi * sin2_hi;
      const bool below = vc_sq + vc_sq * 0x1p-50 < lo_side - lo_side * 0x1p-50;  // m* < m- certainly
      const bool above = vc_sq - vc_sq * 0x1p-50 > hi_side + hi_side * 0x1p-50;  // m* > m+ certainly
      if (below || above) {
        const auto g = fast_ground_speed(below ? m_lo : m_hi, c_up, auv_speed_mps, v_sq);
        if (!g.ok) return false;
        up = g.hi;
      } else {
        // The global maximum V / sin(psi): sin_lo <= sin(psi)(1 + 0.01u), the quotient within
        // 2.01u of V / sin_lo.
        const double global = auv_speed_mps / std::sqrt(sin2_lo);
        up = global + global * 0x1p-50;
      }
      up = std::min(up, crude);
    }
  }
  upper = up > 0.0 ? up : 0.0;
  return true;
}

inline bool fast_lower(double c_dn, double m_lo, double m_hi, double auv_speed_mps, double v_sq,
                GroundSpeedBounds& out) noexcept {
  const auto g_hi = fast_ground_speed(m_hi, c_dn, auv_speed_mps, v_sq);
  if (!g_hi.ok) return false;
  double low = g_hi.lo;
  if (c_dn > 0.0 && m_lo < m_hi) {  // as general_lower: both ends of the m-range count
    const auto g_lo = fast_ground_speed(m_lo, c_dn, auv_speed_mps, v_sq);
    if (!g_lo.ok) return false;
    low = std::min(low, g_lo.lo);
  }
  // ok: every discriminant over the box is proven > 0 (at m+, and at m- where it matters).
  out.all_passable = low > kMinimumGroundSpeed_mps;
  out.min_lower_mps = out.all_passable ? low : 0.0;
  return true;
}


// The four ground speeds ground_speed_bounds_fast_first needs for one box: at m_end with c_up (the
// upper bound's end candidate), the global maximum V / sqrt(sin2_lo) (sin2_lo replaced by 1 when
// not positive, as the scalar code does), and at m_hi and m_lo with c_dn (the lower bound). Each is
// fast_ground_speed_branch_free's (or the quotient's) operations on the same operands; with SSE2
// they run two to a register (one sqrtpd for the two lower-bound candidates, one for the end
// candidate and the global maximum): IEEE-754 makes every lane's add, multiply, divide and square
// root the correctly rounded result, exactly as the scalar instructions give, so the values are bit
// for bit the scalar ones (GroundSpeedFast.InlinedBoundsAreBitIdenticalToGroundSpeedBounds). The
// square roots, the slowest step of a cell's bounds, then take half the divider's issue slots.
struct PairedGroundSpeeds {
  FastGroundSpeed end;
  double global = 0.0;  // V / sqrt(sin2_lo), unrounded outwards
  FastGroundSpeed at_hi;
  FastGroundSpeed at_lo;
};
inline PairedGroundSpeeds paired_ground_speeds(double m_end, double c_up, double m_hi, double m_lo, double c_dn,
                                               double sin2_lo, double auv_speed_mps, double v_sq) noexcept {
  PairedGroundSpeeds out;
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d vv = _mm_set1_pd(v_sq);
  const __m128d speed = _mm_set1_pd(auv_speed_mps);
  const __m128d one = _mm_set1_pd(1.0);
  // Lower-bound pair, lanes (m_hi, m_lo), both with c_dn.
  const __m128d m = _mm_set_pd(m_lo, m_hi);
  const __m128d c = _mm_set1_pd(c_dn);
  const __m128d s2 = _mm_sub_pd(one, _mm_mul_pd(c, c));
  const __m128d m2 = _mm_mul_pd(m, m);
  const __m128d d = _mm_sub_pd(vv, _mm_mul_pd(m2, s2));
  const int ok = _mm_movemask_pd(_mm_cmpge_pd(d, _mm_mul_pd(_mm_set1_pd(0x1p-6), _mm_add_pd(vv, m2))));
  // d > 0 ? d : 0 (a NaN d gives 0, as the scalar selection does)
  const __m128d d_pos = _mm_and_pd(_mm_cmpgt_pd(d, zero), d);
  // End candidate (lane 0) and the global maximum's radicand (lane 1).
  const double s2_end = 1.0 - c_up * c_up;
  const double m2_end = m_end * m_end;
  const double d_end = v_sq - m2_end * s2_end;
  const bool ok_end = d_end >= 0x1p-6 * (v_sq + m2_end);
  const __m128d roots_a = _mm_sqrt_pd(_mm_set_pd(sin2_lo > 0.0 ? sin2_lo : 1.0, d_end > 0.0 ? d_end : 0.0));
  const __m128d roots_b = _mm_sqrt_pd(d_pos);
  const __m128d g = _mm_add_pd(_mm_mul_pd(m, c), roots_b);
  const __m128d err = _mm_mul_pd(_mm_set1_pd(0x1p-47), _mm_add_pd(speed, m));
  alignas(16) double lo[2];
  alignas(16) double hi[2];
  _mm_store_pd(lo, _mm_sub_pd(g, err));
  _mm_store_pd(hi, _mm_add_pd(g, err));
  alignas(16) double roots[2];
  _mm_store_pd(roots, roots_a);
  const double g_end = m_end * c_up + roots[0];
  const double err_end = 0x1p-47 * (auv_speed_mps + m_end);
  out.end = {g_end - err_end, g_end + err_end, ok_end};
  out.global = auv_speed_mps / roots[1];
  out.at_hi = {lo[0], hi[0], (ok & 1) != 0};
  out.at_lo = {lo[1], hi[1], (ok & 2) != 0};
#else
  out.end = fast_ground_speed_branch_free(m_end, c_up, auv_speed_mps, v_sq);
  out.global = auv_speed_mps / std::sqrt(sin2_lo > 0.0 ? sin2_lo : 1.0);
  out.at_hi = fast_ground_speed_branch_free(m_hi, c_dn, auv_speed_mps, v_sq);
  out.at_lo = fast_ground_speed_branch_free(m_lo, c_dn, auv_speed_mps, v_sq);
#endif
  return out;
}

// ground_speed_bounds (ground_speed.cpp) for its common case, written without data-dependent
// branches: a valid box and a leg that both allow the fast path, with both fast bounds
// succeeding. The values are those of fast_cos_range, fast_upper and fast_lower (the same
// operations on the same operands, so bit-identical to ground_speed_bounds); every case is
// computed and the right one selected, which lets the evaluator's per-piece loop overlap
// consecutive pieces instead of waiting on mispredicted branches (docs/evaluator.md section 10).
// Every other case (a fast bound that fails its precondition, a box or leg outside the fast path)
// calls ground_speed_bounds.
// Always inlined: g++ kept one out-of-line copy called once per cell of the evaluator's leg walks;
// inlined there, the call and its spills go and each search or report evaluation is 2-4 % faster
// (docs/evaluator.md#what-made-it-fast). Inlining changes no operation, so no result.
__attribute__((always_inline)) inline GroundSpeedBounds ground_speed_bounds_fast_first(
    const LegFrame& leg, const CurrentBoxTrig& box, double auv_speed_mps, double v_sq) noexcept {
  const double V = auv_speed_mps;
  const double m_lo = box.speed_lo_mps;
  const double m_hi = box.speed_hi_mps;
  if (box.valid & box.narrow_trig & leg.narrow_direction & in_fast_domain(V, m_hi)) {
    // fast_cos_range
    const double k_hi = leg.horizontal_fraction.hi();
    const double margin = leg.fast_margin;
    const double c_at_lo = box.cos_lo_mid * leg.ex_mid + box.sin_lo_mid * leg.ey_mid;
    const double c_at_hi = box.cos_hi_mid * leg.ex_mid + box.sin_hi_mid * leg.ey_mid;
    const double cross_lo = box.cos_lo_mid * leg.ey_mid - box.sin_lo_mid * leg.ex_mid;
    const double cross_hi = leg.ex_mid * box.sin_hi_mid - leg.ey_mid * box.cos_hi_mid;
    const bool lo_nonneg = cross_lo + margin >= 0.0;
    const bool hi_nonneg = cross_hi + margin >= 0.0;
    const bool lo_nonpos = cross_lo - margin <= 0.0;
    const bool hi_nonpos = cross_hi - margin <= 0.0;
    const bool full = box.arc == DirectionArc::full;
    const bool narrow = box.arc == DirectionArc::narrow;
    const bool along = full | (narrow ? (lo_nonneg & hi_nonneg) : (lo_nonneg | hi_nonneg));
    const bool against = full | (narrow ? (lo_nonpos & hi_nonpos) : (lo_nonpos | hi_nonpos));
    double c_up = along ? k_hi : std::max(c_at_lo, c_at_hi) + margin;
    double c_dn = against ? -k_hi : std::min(c_at_lo, c_at_hi) - margin;
    clamp_cos_range(c_up, c_dn);

    // fast_upper: the candidate at m- (c <= 0 or m* < m-), at m+ (m* > m+), the global maximum
    // V / sin(psi) and the crude bound m c + V, all computed, one selected.
    const double sum = m_hi * c_up + V;
    const double crude = sum + sum * 0x1p-51;
    const double s2 = 1.0 - c_up * c_up;
    const double sin2_lo = s2 - 0x1p-51;
    const double sin2_hi = s2 + 0x1p-51;
    const double vc = V * c_up;
    const double vc_sq = vc * vc;
    const double lo_side = m_lo * m_lo * sin2_lo;
    const double hi_side = m_hi * m_hi * sin2_hi;
    const bool below = vc_sq + vc_sq * 0x1p-50 < lo_side - lo_side * 0x1p-50;
    const bool above = vc_sq - vc_sq * 0x1p-50 > hi_side + hi_side * 0x1p-50;
    const bool decreasing = c_up <= 0.0;
    const double m_end = (decreasing | below) ? m_lo : m_hi;
    const bool at_end = below | above;
    const bool both_ends = (c_dn > 0.0) & (m_lo < m_hi);
    const PairedGroundSpeeds p = paired_ground_speeds(m_end, c_up, m_hi, m_lo, c_dn, sin2_lo, V, v_sq);
    const double global_up = p.global + p.global * 0x1p-50;
    const double up = decreasing ? p.end.hi
                                 : (sin2_lo <= 0.0 ? crude : std::min(at_end ? p.end.hi : global_up, crude));
    const bool upper_ok = (decreasing | ((sin2_lo > 0.0) & at_end)) ? p.end.ok : true;
    const FastGroundSpeed& g_hi = p.at_hi;
    const FastGroundSpeed& g_lo = p.at_lo;
    const double low = both_ends ? std::min(g_hi.lo, g_lo.lo) : g_hi.lo;
    if (upper_ok & g_hi.ok & (!both_ends | g_lo.ok)) {
      GroundSpeedBounds out;
      out.max_upper_mps = up > 0.0 ? up : 0.0;
      out.all_passable = low > kMinimumGroundSpeed_mps;
      out.min_lower_mps = out.all_passable ? low : 0.0;
      return out;
    }
  }
  return ground_speed_bounds(leg, box, auv_speed_mps);
}

}  // namespace auvplan::evaluation_detail
