// The plain-double fast paths of the ground-speed bounds against exact arithmetic (GMP rationals
// and 256-bit MPFR with directed rounding): the a-priori error bounds of
// src/evaluation/ground_speed_fast.hpp and of make_leg_frame's fast path must enclose the exact
// values, including the regimes where rounding is worst (c near +-1, strong currents, speeds from
// 2^-100 to 2^100, UTM-sized coordinates with small differences, nearly vertical legs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "auvplan/evaluation/ground_speed.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "evaluation/ground_speed_fast.hpp"
#include "property/exact_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using oracle::BigFloat;
using oracle::Rational;

// Certified [lo, hi] of sqrt of a non-negative rational at 256 bits.
void sqrt_bounds(const Rational& x, BigFloat& lo, BigFloat& hi) {
  mpfr_set_q(lo.get(), x.get(), MPFR_RNDD);
  mpfr_set_q(hi.get(), x.get(), MPFR_RNDU);
  if (mpfr_sgn(lo.get()) < 0) mpfr_set_zero(lo.get(), 1);
  mpfr_sqrt(lo.get(), lo.get(), MPFR_RNDD);
  mpfr_sqrt(hi.get(), hi.get(), MPFR_RNDU);
}

double draw_cosine(RandomStream& rs) {
  switch (rs.uniform_index(6)) {
    case 0: return rs.uniform(-1.0, 1.0);
    case 1: return 1.0 - std::ldexp(rs.uniform01(), -static_cast<int>(rs.uniform_index(52)));  // near 1
    case 2: return -1.0 + std::ldexp(rs.uniform01(), -static_cast<int>(rs.uniform_index(52)));  // near -1
    case 3: return rs.uniform01() < 0.5 ? 1.0 : -1.0;
    case 4: return 0.0;
    default: return std::ldexp(rs.uniform(-1.0, 1.0), -static_cast<int>(rs.uniform_index(200)));  // tiny
  }
}

TEST(GroundSpeedFast, EnclosesTheExactGroundSpeedWheneverItAnswers) {
  const FpEnvironmentGuard guard;
  RandomStream rs(auvplan::testing::test_seed("GroundSpeedFast.Exact"));
  const std::uint64_t cases = auvplan::testing::scaled_cases(200000);
  std::uint64_t answered = 0, declined = 0, declined_far_from_zero = 0;
  double worst_relative_width = 0.0;
  for (std::uint64_t n = 0; n < cases; ++n) {
    // V: the AUV speeds of the scenarios, or anywhere in the fast domain.
    double V = 0.9;
    if (rs.uniform01() < 0.3) V = std::ldexp(rs.uniform(1.0, 2.0), static_cast<int>(rs.uniform_index(200)) - 100);
    const double ratio_kind = rs.uniform01();
    double m = 0.0;
    if (ratio_kind < 0.1) {
      m = 0.0;
    } else if (ratio_kind < 0.3) {
      m = V * (1.0 + rs.uniform(-1e-6, 1e-6));  // nearly as fast as the vehicle
    } else if (ratio_kind < 0.4) {
      m = V * std::ldexp(rs.uniform01(), -static_cast<int>(rs.uniform_index(300)));  // negligible
    } else {
      m = V * rs.uniform(0.0, 2.0);
    }
    if (m > evaluation_detail::kFastSpeedMax_mps) m = evaluation_detail::kFastSpeedMax_mps;
    const double c = draw_cosine(rs);
    const auto fast = evaluation_detail::fast_ground_speed(m, c, V, V * V);

    // Exact discriminant D = V^2 - m^2 (1 - c^2) and S = V^2 + m^2, as rationals.
    const Rational rv(V), rm(m), rc(c), one(1.0);
    Rational v2, m2, c2, s2, p, d, s;
    oracle::mul(v2, rv, rv);
    oracle::mul(m2, rm, rm);
    oracle::mul(c2, rc, rc);
    oracle::sub(s2, one, c2);
    oracle::mul(p, m2, s2);
    oracle::sub(d, v2, p);
    oracle::add(s, v2, m2);
    if (!fast.ok) {
      ++declined;
      // It may only decline near a zero discriminant: D < S / 32 (the threshold is S / 64 on the
      // rounded values).
      Rational limit, thirty_second(1.0 / 32.0);
      oracle::mul(limit, s, thirty_second);
      if (mpq_cmp(d.get(), limit.get()) >= 0) ++declined_far_from_zero;
      continue;
    }
    ++answered;
    ASSERT_GT(mpq_sgn(d.get()), 0) << "a positive discriminant claimed where it is not: m=" << m << " c=" << c
                                   << " V=" << V;
    BigFloat root_lo, root_hi, g_lo, g_hi, mc_lo, mc_hi;
    sqrt_bounds(d, root_lo, root_hi);
    Rational mc;
    oracle::mul(mc, rm, rc);
    mpfr_set_q(mc_lo.get(), mc.get(), MPFR_RNDD);
    mpfr_set_q(mc_hi.get(), mc.get(), MPFR_RNDU);
    mpfr_add(g_lo.get(), mc_lo.get(), root_lo.get(), MPFR_RNDD);
    mpfr_add(g_hi.get(), mc_hi.get(), root_hi.get(), MPFR_RNDU);
    ASSERT_TRUE(oracle::bound_at_most(fast.lo, g_lo)) << "lower bound above g: m=" << m << " c=" << c << " V=" << V;
    ASSERT_TRUE(oracle::bound_at_least(fast.hi, g_hi)) << "upper bound below g: m=" << m << " c=" << c << " V=" << V;
    worst_relative_width = std::max(worst_relative_width, (fast.hi - fast.lo) / (V + m));
  }
  std::printf("[ fast g   ] %llu answered, %llu declined (near-zero discriminant), worst width / (V + m) %.3e\n",
              static_cast<unsigned long long>(answered), static_cast<unsigned long long>(declined),
              worst_relative_width);
  EXPECT_EQ(declined_far_from_zero, 0u) << "the fast path declined cases it is meant to answer";
  EXPECT_GT(answered, cases / 2);
  EXPECT_GT(declined, cases / 50);  // the strong-current cases are exercised
  EXPECT_LT(worst_relative_width, 1e-13);
}

double hostile_coordinate(RandomStream& rs) {
  switch (rs.uniform_index(3)) {
    case 0: return rs.uniform(-1e7, 1e7);
    case 1: return rs.uniform(-1e6, 1e6);
    default: return rs.uniform(-500.0, 500.0);
  }
}

TEST(GroundSpeedFast, LegFrameEnclosesTheExactDirectionLengthAndClimb) {
  const FpEnvironmentGuard guard;
  RandomStream rs(auvplan::testing::test_seed("GroundSpeedFast.LegFrame"));
  const std::uint64_t cases = auvplan::testing::scaled_cases(100000);
  std::uint64_t narrow = 0;
  for (std::uint64_t n = 0; n < cases; ++n) {
    const Vec3 p{hostile_coordinate(rs), hostile_coordinate(rs), hostile_coordinate(rs)};
    Vec3 q = p;
    // Differences from kilometres down to below 2^-500 (the fast path's floor), per axis; some 0.
    for (double* axis : {&q.x, &q.y, &q.z}) {
      const double kind = rs.uniform01();
      if (kind < 0.15) continue;  // this axis does not change
      const double scale = kind < 0.25 ? std::ldexp(1.0, -static_cast<int>(rs.uniform_index(1070)))
                                       : std::ldexp(1.0, static_cast<int>(rs.uniform_index(14)) - 2);
      *axis += rs.uniform(-1.0, 1.0) * scale;  // rounded to the coordinate's ulp: often 0 or one ulp
    }
    if (p == q) continue;
    const LegFrame leg = make_leg_frame(p, q);
    narrow += leg.narrow_direction ? 1 : 0;
    // Exact differences and squared lengths.
    Rational dx, dy, dz, dx2, dy2, dz2, h2, l2;
    oracle::sub(dx, Rational(q.x), Rational(p.x));
    oracle::sub(dy, Rational(q.y), Rational(p.y));
    oracle::sub(dz, Rational(q.z), Rational(p.z));
    oracle::mul(dx2, dx, dx);
    oracle::mul(dy2, dy, dy);
    oracle::mul(dz2, dz, dz);
    oracle::add(h2, dx2, dy2);
    oracle::add(l2, h2, dz2);
    BigFloat l_lo, l_hi, h_lo, h_hi;
    sqrt_bounds(l2, l_lo, l_hi);
    sqrt_bounds(h2, h_lo, h_hi);
    ASSERT_TRUE(oracle::bound_at_most(leg.length_m.lo(), l_lo)) << n;
    ASSERT_TRUE(oracle::bound_at_least(leg.length_m.hi(), l_hi)) << n;
    ASSERT_TRUE(oracle::bound_at_most(leg.horizontal_m.lo(), h_lo)) << n;
    ASSERT_TRUE(oracle::bound_at_least(leg.horizontal_m.hi(), h_hi)) << n;
    // e_x = dx / L, e_y = dy / L, k = h / L: certified ends from the directed sqrt bounds.
    auto check_ratio = [&](const Interval& enclosure, const Rational& numerator, const char* what) {
      BigFloat num_lo, num_hi, lo, hi;
      mpfr_set_q(num_lo.get(), numerator.get(), MPFR_RNDD);
      mpfr_set_q(num_hi.get(), numerator.get(), MPFR_RNDU);
      // The quotient's smallest value divides the smaller numerator by the denominator that
      // makes it smallest (L+ for a non-negative numerator, L- for a negative one), and so on.
      mpfr_div(lo.get(), num_lo.get(), mpfr_sgn(num_lo.get()) >= 0 ? l_hi.get() : l_lo.get(), MPFR_RNDD);
      mpfr_div(hi.get(), num_hi.get(), mpfr_sgn(num_hi.get()) >= 0 ? l_lo.get() : l_hi.get(), MPFR_RNDU);
      EXPECT_TRUE(oracle::bound_at_most(enclosure.lo(), lo)) << what << " case " << n;
      EXPECT_TRUE(oracle::bound_at_least(enclosure.hi(), hi)) << what << " case " << n;
    };
    check_ratio(leg.ex, dx, "e_x");
    check_ratio(leg.ey, dy, "e_y");
    if (mpfr_sgn(h_lo.get()) > 0) {
      BigFloat k_lo, k_hi;
      mpfr_div(k_lo.get(), h_lo.get(), l_hi.get(), MPFR_RNDD);
      mpfr_div(k_hi.get(), h_hi.get(), l_lo.get(), MPFR_RNDU);
      EXPECT_TRUE(oracle::bound_at_most(leg.horizontal_fraction.lo(), k_lo)) << "k case " << n;
      if (mpfr_cmp_d(k_hi.get(), 1.0) > 0) mpfr_set_d(k_hi.get(), 1.0, MPFR_RNDU);  // k <= 1 exactly
      EXPECT_TRUE(oracle::bound_at_least(leg.horizontal_fraction.hi(), k_hi)) << "k case " << n;
    } else {
      EXPECT_EQ(leg.horizontal_fraction.lo(), 0.0) << n;
    }
    EXPECT_TRUE(leg.ex.contains(leg.ex_mid) && leg.ey.contains(leg.ey_mid)) << n;
  }
  EXPECT_GT(narrow, cases / 2);  // the fast path is the common one
}

// The evaluator's inlined, branch-free ground_speed_bounds_fast_first must return exactly what
// ground_speed_bounds returns (bit for bit: the evaluator's results and the golden archives rely
// on it), over boxes and legs that take every case: the fast path with each branch of the upper
// bound (c <= 0, m* below / above the m-range, the global maximum, the crude bound near c = 1),
// declined fast bounds (currents nearly as fast as the vehicle), invalid boxes, wide and full
// arcs, and legs or boxes outside the fast path (vertical legs, wide trigonometric enclosures).
TEST(GroundSpeedFast, InlinedBoundsAreBitIdenticalToGroundSpeedBounds) {
  const FpEnvironmentGuard guard;
  RandomStream rs(auvplan::testing::test_seed("GroundSpeedFast.Inlined"));
  const std::uint64_t cases = auvplan::testing::scaled_cases(300000);
  std::uint64_t passable = 0, impassable = 0;
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (std::uint64_t n = 0; n < cases; ++n) {
    double V = rs.uniform01() < 0.8 ? 0.9 : std::ldexp(rs.uniform(1.0, 2.0), static_cast<int>(rs.uniform_index(240)) - 120);
    const double speed_kind = rs.uniform01();
    double m_lo = 0.0;
    if (speed_kind < 0.4) {
      m_lo = V * rs.uniform(0.0, 0.8);
    } else if (speed_kind < 0.6) {
      m_lo = V * (1.0 + rs.uniform(-1e-3, 1e-3));  // nearly as fast as the vehicle
    } else if (speed_kind < 0.8) {
      m_lo = V * rs.uniform(0.8, 3.0);
    } else {
      m_lo = V * std::ldexp(rs.uniform01(), -static_cast<int>(rs.uniform_index(60)));
    }
    const double m_hi = m_lo + V * (rs.uniform01() < 0.2 ? 0.0 : rs.uniform(0.0, 0.3));
    const double centre = rs.uniform(-8.0, 8.0);
    const double arc_kind = rs.uniform01();
    const double half = arc_kind < 0.6 ? rs.uniform(0.0, 0.5) : (arc_kind < 0.85 ? rs.uniform(1.4, 3.2) : rs.uniform(3.1, 4.0));
    CurrentBoxTrig box = make_current_box_trig(Interval(m_lo, m_hi), Interval(centre - half, centre + half), true);
    if (rs.uniform01() < 0.03) box.valid = false;
    Vec3 d{rs.uniform(-1.0, 1.0), rs.uniform(-1.0, 1.0), rs.uniform(-1.0, 1.0)};
    const double leg_kind = rs.uniform01();
    if (leg_kind < 0.05) d = {0.0, 0.0, 1.0};                     // vertical
    else if (leg_kind < 0.1) d.z = 0.0;                           // level
    else if (leg_kind < 0.2) d = {std::cos(centre), std::sin(centre), 0.0};  // along the arc's centre
    else if (leg_kind < 0.25) d = {std::ldexp(d.x, -1060), std::ldexp(d.y, -1060), d.z};  // below the fast floor
    if (d.x == 0.0 && d.y == 0.0 && d.z == 0.0) continue;
    const Vec3 p{rs.uniform(-1e5, 1e5), rs.uniform(-1e5, 1e5), rs.uniform(-1e3, 0.0)};
    const LegFrame leg = make_leg_frame(p, p + rs.uniform(1.0, 5000.0) * d);
    const GroundSpeedBounds expected = ground_speed_bounds(leg, box, V);
    const GroundSpeedBounds inlined = evaluation_detail::ground_speed_bounds_fast_first(leg, box, V, V * V);
    ASSERT_TRUE(same(expected.max_upper_mps, inlined.max_upper_mps)) << "case " << n << " " << expected.max_upper_mps
                                                                     << " vs " << inlined.max_upper_mps;
    ASSERT_TRUE(same(expected.min_lower_mps, inlined.min_lower_mps)) << "case " << n;
    ASSERT_EQ(expected.all_passable, inlined.all_passable) << "case " << n;
    (expected.all_passable ? passable : impassable) += 1;
  }
  EXPECT_GT(passable, cases / 4);
  EXPECT_GT(impassable, cases / 20);
}

// The premise of the search's quiet cells (docs/evaluator.md "Infeasible routes in the search";
// Evaluator's constructor): a valid box whose speed bound is at most half the vehicle's speed, with
// V / 2 >= 1e-6, is proven passable for every leg by both the general and the inlined bounds, whatever
// the direction arc and the leg (vertical, level, tiny, far from the origin). A quiet cell then adds
// no impassable_leg record, so the search may leave its time bounds out.
TEST(GroundSpeedFast, QuietCellsAreProvenPassableForEveryLeg) {
  const FpEnvironmentGuard guard;
  RandomStream rs(auvplan::testing::test_seed("GroundSpeedFast.QuietCells"));
  const std::uint64_t cases = auvplan::testing::scaled_cases(300000);
  for (std::uint64_t n = 0; n < cases; ++n) {
    // V / 2 from the smallest quiet threshold (1e-6) to 1e6 m/s, log-uniform, often the usual 0.9.
    const double V = rs.uniform01() < 0.3 ? 0.9 : (rs.uniform01() < 0.1 ? 2e-6 : 2e-6 * std::pow(1e12, rs.uniform01()));
    const double half = 0.5 * V;
    const double m_hi = rs.uniform01() < 0.3 ? half : half * rs.uniform01();
    const double m_lo = rs.uniform01() < 0.2 ? m_hi : (rs.uniform01() < 0.2 ? 0.0 : m_hi * rs.uniform01());
    const double centre = rs.uniform(-8.0, 8.0);
    const double arc_kind = rs.uniform01();
    const double width = arc_kind < 0.5 ? rs.uniform(0.0, 0.5) : (arc_kind < 0.8 ? rs.uniform(1.4, 3.2) : rs.uniform(3.1, 4.0));
    const CurrentBoxTrig box = make_current_box_trig(Interval(m_lo, m_hi), Interval(centre - width, centre + width), true);
    Vec3 d{rs.uniform(-1.0, 1.0), rs.uniform(-1.0, 1.0), rs.uniform(-1.0, 1.0)};
    const double leg_kind = rs.uniform01();
    if (leg_kind < 0.1) d = {0.0, 0.0, rs.uniform01() < 0.5 ? 1.0 : -1.0};   // vertical
    else if (leg_kind < 0.2) d.z = 0.0;                                     // level
    else if (leg_kind < 0.3) d = {-std::cos(centre), -std::sin(centre), 0.0};  // straight against the current
    else if (leg_kind < 0.35) d = {std::ldexp(d.x, -1060), std::ldexp(d.y, -1060), d.z};  // nearly vertical
    if (d.x == 0.0 && d.y == 0.0 && d.z == 0.0) continue;
    const double scale = rs.uniform01() < 0.5 ? 1e5 : 1e7;
    const Vec3 p{rs.uniform(-scale, scale), rs.uniform(-scale, scale), rs.uniform(-6e3, 0.0)};
    const double length = rs.uniform01() < 0.2 ? rs.uniform(1e-3, 1.0) : rs.uniform(1.0, 20000.0);
    const LegFrame leg = make_leg_frame(p, p + length * d);
    ASSERT_TRUE(ground_speed_bounds(leg, box, V).all_passable) << "case " << n << " V " << V << " m " << m_hi;
    ASSERT_TRUE(evaluation_detail::ground_speed_bounds_fast_first(leg, box, V, V * V).all_passable) << "case " << n;
  }
}

}  // namespace
}  // namespace auvplan
