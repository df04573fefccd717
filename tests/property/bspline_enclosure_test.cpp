// Enclosure properties of the B-spline kernel against the exact-rational oracle
// (tests/support/bspline_oracle.hpp): random curves (route splines S,S,S,F..,E,E,E, general clamped
// knot vectors with repeated interior knots, UTM-sized offsets of 1e6 m, nearly coincident control
// points), exact points and derivatives at rational parameters of every span, checked against
// every enclosure that claims to contain them. Widths and decay are printed for docs.
#include <gtest/gtest.h>
#include <mpfr.h>
#include <rapidcheck/gtest.h>
#include <xmmintrin.h>

#include <algorithm>
#include <cfenv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "auvplan/geometry/bspline_enclosure.hpp"
#include "support/bspline_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using testing::box_contains_exact;
using testing::ExactSpline;
using testing::exact_jet;

// One random curve of the kinds the issue names (UTM offsets, nearly coincident and repeated
// control points, general knots, subnormal-range coordinates).
CubicBSpline random_curve(RandomStream& rng) {
  const std::uint64_t kind = rng.uniform_index(4);
  const double offsets[] = {0.0, 1e6, -1e6, 3.7e5};
  const double scales[] = {1e-3, 1.0, 1e3, 1e5, 1e-310};
  const std::uint64_t scale_choice = rng.uniform_index(5);
  double scale = scales[scale_choice];
  // Subnormal-range curves sit at the origin (an offset would swallow them).
  const bool subnormal = scale_choice == 4;
  const Vec3 offset = subnormal ? Vec3{}
                                : Vec3{offsets[rng.uniform_index(4)], offsets[rng.uniform_index(4)],
                                       -rng.uniform(0.0, 5000.0)};
  if (kind == 2) scale = 1e-9 * (1.0 + 1e3 * rng.uniform01());  // nearly coincident: a few ulps at 1e6
  auto point = [&] {
    return Vec3{offset.x + scale * rng.uniform(-1.0, 1.0), offset.y + scale * rng.uniform(-1.0, 1.0),
                offset.z + scale * rng.uniform(-1.0, 1.0)};
  };
  if (kind == 0 || kind == 2) {
    // The route of docs/design/algorithms.md#sec-4 with 1..6 free points (default 4).
    std::vector<Vec3> free(1 + rng.uniform_index(6));
    for (auto& f : free) f = point();
    // Sometimes repeat a free point exactly (a coincident pair inside the polygon).
    if (free.size() > 1 && rng.uniform_index(3) == 0) free[1] = free[0];
    return route_spline(point(), free, point()).value();
  }
  // General clamped spline: 4..12 control points, random interior knots with multiplicities up to 3,
  // domain [0, 1], [3, 10] or a shifted one.
  const std::size_t count = 4 + rng.uniform_index(9);
  std::vector<Vec3> points(count);
  for (auto& p : points) p = point();
  if (kind == 3 && count > 5) points[2] = points[3] = points[4];  // tripled interior point
  const double lo_choices[] = {0.0, 3.0, 1000.0};
  const double lo = lo_choices[rng.uniform_index(3)];
  const double hi = lo + (lo == 3.0 ? 7.0 : 1.0);
  std::vector<double> interior;
  while (interior.size() + 4 < count) {
    const double k = lo + (hi - lo) * (0.02 + 0.96 * rng.uniform01());
    const std::size_t repeat = 1 + rng.uniform_index(3);
    for (std::size_t r = 0; r < repeat && interior.size() + 4 < count; ++r) interior.push_back(k);
  }
  std::sort(interior.begin(), interior.end());
  // Keep every interior multiplicity <= 3 after sorting (equal draws are practically impossible).
  std::vector<double> knots(4, lo);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), 4, hi);
  return CubicBSpline::create(points, knots).value();
}

struct Tally {
  std::uint64_t checks = 0;
  std::uint64_t violations = 0;
  void check(bool ok) {
    ++checks;
    if (!ok) ++violations;
  }
};

// The exact speed |C'|, curvature |C' x C''| / |C'|^3 and pitch atan2(z', |(x', y')|) at the
// oracle's jet lie in the piece's derived enclosures: speed and curvature compared exactly through
// their squares (rational), pitch through MPFR at 256 bits.
void check_derived_bounds(const FpEnvironmentGuard& guard, const SpanBezier& piece, const testing::ExactJet& jet,
                          Tally& tally) {
  const auto& v = jet.first;
  const auto& a = jet.second;
  const mpq_class speed2 = v.x * v.x + v.y * v.y + v.z * v.z;
  const Interval speed = speed_enclosure(guard, piece.first_derivative);
  tally.check(cmp(mpq_class(speed.lo()) * mpq_class(speed.lo()), speed2) <= 0 &&
              cmp(mpq_class(speed.hi()) * mpq_class(speed.hi()), speed2) >= 0);
  if (sgn(speed2) == 0) return;  // curvature and pitch are undefined where C' = 0
  const mpq_class cx = v.y * a.z - v.z * a.y, cy = v.z * a.x - v.x * a.z, cz = v.x * a.y - v.y * a.x;
  const mpq_class cross2 = cx * cx + cy * cy + cz * cz;
  const mpq_class curvature2 = cross2 / (speed2 * speed2 * speed2);
  const Interval curvature = curvature_enclosure(guard, piece.first_derivative, piece.second_derivative);
  const bool upper_ok = std::isinf(curvature.hi()) || cmp(mpq_class(curvature.hi()) * mpq_class(curvature.hi()), curvature2) >= 0;
  tally.check(cmp(mpq_class(curvature.lo()) * mpq_class(curvature.lo()), curvature2) <= 0 && upper_ok);
  const Interval pitch = pitch_enclosure_rad(guard, piece.first_derivative);
  mpfr_t z, h, t, angle;
  mpfr_inits2(256, z, h, t, angle, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(z, v.z.get_mpq_t(), MPFR_RNDN);
  const mpq_class horizontal2 = v.x * v.x + v.y * v.y;
  mpfr_set_q(t, horizontal2.get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(h, t, MPFR_RNDN);
  mpfr_atan2(angle, z, h, MPFR_RNDN);
  tally.check(mpfr_cmp_d(angle, pitch.lo()) >= 0 && mpfr_cmp_d(angle, pitch.hi()) <= 0);
  mpfr_clears(z, h, t, angle, static_cast<mpfr_ptr>(nullptr));
}

TEST(BSplineEnclosureProperty, ExactPointsAndDerivativesLieInEveryEnclosureThatCoversThem) {
  const std::uint64_t seed = testing::test_seed("BSplineEnclosureProperty.ExactPointsAndDerivatives");
  RandomStream rng(seed);
  const std::uint64_t curves = testing::scaled_cases(8000);
  constexpr unsigned kDepth = 4;
  Tally together_mismatch, derived;
  Tally span_box, piece_box, first_box, second_box, first_piece, second_piece, point_eval, deriv_eval;
  std::uint64_t sampled_points = 0;
  std::uint64_t plain_misses = 0;
  std::vector<double> point_widths;
  const auto start = std::chrono::steady_clock::now();
  const FpEnvironmentGuard guard;
  for (std::uint64_t c = 0; c < curves; ++c) {
    const CubicBSpline spline = random_curve(rng);
    const ExactSpline exact_spline(spline);
    const auto beziers = all_span_beziers(guard, spline);
    for (std::size_t span = 0; span < spline.span_count(); ++span) {
      const SpanBezier& b = beziers[span];
      const std::size_t s = spline.span_knot_index(span);
      // Pieces at every depth 0..kDepth, by repeated midpoint splits of all three Bezier pieces.
      std::vector<std::vector<SpanBezier>> levels{{b}};
      for (unsigned d = 1; d <= kDepth; ++d) {
        std::vector<SpanBezier> next;
        for (const auto& piece : levels.back()) {
          const auto halves = split_midpoint(guard, piece).value();
          next.push_back(halves.first);
          next.push_back(halves.second);
        }
        levels.push_back(std::move(next));
      }
      // subdivide() of the separate pieces gives the same boxes over the same ranges.
      const auto pieces = subdivide(guard, b.curve, kDepth).value();
      const auto firsts = subdivide(guard, b.first_derivative, kDepth).value();
      const auto seconds = subdivide(guard, b.second_derivative, kDepth).value();
      const auto& deepest = levels.back();
      for (std::size_t i = 0; i < pieces.size(); ++i) {
        together_mismatch.check(deepest[i].curve.u_lo == pieces[i].u_lo && deepest[i].curve.u_hi == pieces[i].u_hi &&
                                deepest[i].first_derivative.u_lo == firsts[i].u_lo &&
                                deepest[i].second_derivative.u_hi == seconds[i].u_hi &&
                                box_contains(hull_box(deepest[i].curve), hull_box(pieces[i])) &&
                                box_contains(hull_box(pieces[i]), hull_box(deepest[i].curve)) &&
                                box_contains(hull_box(deepest[i].first_derivative), hull_box(firsts[i])) &&
                                box_contains(hull_box(seconds[i]), hull_box(deepest[i].second_derivative)));
      }
      const mpq_class lo(spline.span_u_lo(span));
      const mpq_class hi(spline.span_u_hi(span));
      // Three rational parameters per span: one of the end points, a non-dyadic rational, and a
      // double (also used for the point evaluation).
      const double u_double = spline.span_u_lo(span) +
                              rng.uniform01() * (spline.span_u_hi(span) - spline.span_u_lo(span));
      const double u_checked = std::clamp(u_double, spline.span_u_lo(span), spline.span_u_hi(span));
      const mpq_class params[3] = {rng.uniform_index(2) == 0 ? lo : hi,
                                   lo + (hi - lo) * testing::rational(static_cast<long>(rng.uniform_index(1000)), 999L),
                                   mpq_class(u_checked)};
      for (int k = 0; k < 3; ++k) {
        const mpq_class& u = params[k];
        const auto jet = exact_jet(exact_spline, s, u);
        ++sampled_points;
        for (unsigned d = 0; d <= kDepth; ++d) {
          for (const SpanBezier& piece : levels[d]) {
            if (cmp(u, piece.curve.u_lo) < 0 || cmp(u, piece.curve.u_hi) > 0) continue;
            Tally& curve_tally = d == 0 ? span_box : piece_box;
            curve_tally.check(box_contains_exact(hull_box(piece.curve), jet.value));
            (d == 0 ? first_box : first_piece).check(box_contains_exact(hull_box(piece.first_derivative), jet.first));
            (d == 0 ? second_box : second_piece)
                .check(box_contains_exact(hull_box(piece.second_derivative), jet.second));
            // (one parameter per span: the derived checks cost more than the box checks)
            if (k == 1 && (d == 0 || d == kDepth)) check_derived_bounds(guard, piece, jet, derived);
          }
        }
        if (k == 2) {
          // The point evaluation picks the span of u itself (half-open spans): compare with it.
          const std::size_t own = spline.find_span(u_checked).value();
          const auto own_jet = own == span ? jet : exact_jet(exact_spline, spline.span_knot_index(own), u);
          const IntervalVec3 point_box = evaluate_enclosure(guard, spline, u_checked, 0).value();
          point_eval.check(box_contains_exact(point_box, own_jet.value));
          point_widths.push_back(max_width(point_box));
          // Negative control: the plain double value is usually not the exact point, so the
          // oracle's comparison is not vacuous.
          if (!box_contains_exact(to_interval(evaluate_plain(spline, u_checked)), own_jet.value)) ++plain_misses;
          deriv_eval.check(box_contains_exact(evaluate_enclosure(guard, spline, u_checked, 1).value(), own_jet.first));
          deriv_eval.check(
              box_contains_exact(evaluate_enclosure(guard, spline, u_checked, 2).value(), own_jet.second));
        }
      }
    }
  }
  const double seconds_taken =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ result   ] %llu curves, %llu exact sample points in %.1f s\n",
              static_cast<unsigned long long>(curves), static_cast<unsigned long long>(sampled_points),
              seconds_taken);
  auto report = [](const char* name, const Tally& t) {
    std::printf("[ result   ] %-32s %10llu checks %llu violations\n", name,
                static_cast<unsigned long long>(t.checks), static_cast<unsigned long long>(t.violations));
  };
  report("subdivide(SpanBezier) = separate", together_mismatch);
  report("span box (curve)", span_box);
  report("depth 1-4 piece boxes (curve)", piece_box);
  report("span box (C')", first_box);
  report("depth 1-4 piece boxes (C')", first_piece);
  report("span box (C'')", second_box);
  report("depth 1-4 piece boxes (C'')", second_piece);
  report("interval de Boor C(u)", point_eval);
  report("speed/pitch/curvature (depth 0, 4)", derived);
  report("interval de Boor C'(u), C''(u)", deriv_eval);
  std::sort(point_widths.begin(), point_widths.end());
  std::printf("[ result   ] interval de Boor box width (m): median %.3g, 99%% %.3g, max %.3g\n",
              point_widths[point_widths.size() / 2], point_widths[point_widths.size() * 99 / 100],
              point_widths.back());
  std::printf("[ result   ] negative control: plain double value misses the exact point in %llu of %llu cases\n",
              static_cast<unsigned long long>(plain_misses), static_cast<unsigned long long>(point_eval.checks));
  EXPECT_GT(plain_misses, point_eval.checks / 10);
  EXPECT_GE(sampled_points, testing::scaled_cases(100000));
  EXPECT_EQ(together_mismatch.violations, 0U);
  EXPECT_EQ(span_box.violations, 0U);
  EXPECT_EQ(piece_box.violations, 0U);
  EXPECT_EQ(first_box.violations, 0U);
  EXPECT_EQ(first_piece.violations, 0U);
  EXPECT_EQ(second_box.violations, 0U);
  EXPECT_EQ(second_piece.violations, 0U);
  EXPECT_EQ(point_eval.violations, 0U);
  EXPECT_EQ(derived.violations, 0U);
  EXPECT_EQ(deriv_eval.violations, 0U);
}

TEST(BSplineEnclosureProperty, SubSpanBlossomPiecesContainTheExactSubSpan) {
  const std::uint64_t seed = testing::test_seed("BSplineEnclosureProperty.SubSpanBlossomPieces");
  RandomStream rng(seed);
  const std::uint64_t curves = testing::scaled_cases(3000);
  Tally tally;
  const FpEnvironmentGuard guard;
  for (std::uint64_t c = 0; c < curves; ++c) {
    const CubicBSpline spline = random_curve(rng);
    const ExactSpline exact_spline(spline);
    const std::size_t span = rng.uniform_index(spline.span_count());
    const double a = spline.span_u_lo(span);
    const double b = spline.span_u_hi(span);
    double u0 = a + (b - a) * rng.uniform01();
    double u1 = a + (b - a) * rng.uniform01();
    if (u0 > u1) std::swap(u0, u1);
    u0 = std::clamp(u0, a, b);
    u1 = std::clamp(u1, a, b);
    if (!(u0 < u1)) continue;
    const SpanBezier sub = span_bezier(guard, spline, span, u0, u1).value();
    for (int k = 0; k <= 10; ++k) {
      const mpq_class u = mpq_class(u0) + (mpq_class(u1) - mpq_class(u0)) * testing::rational(k, 10);
      const auto jet = exact_jet(exact_spline, spline.span_knot_index(span), u);
      tally.check(box_contains_exact(hull_box(sub.curve), jet.value));
      tally.check(box_contains_exact(hull_box(sub.first_derivative), jet.first));
      tally.check(box_contains_exact(hull_box(sub.second_derivative), jet.second));
    }
  }
  std::printf("[ result   ] sub-span blossom pieces: %llu checks, %llu violations\n",
              static_cast<unsigned long long>(tally.checks), static_cast<unsigned long long>(tally.violations));
  EXPECT_EQ(tally.violations, 0U);
}

TEST(BSplineEnclosureProperty, RangeEnclosureAcrossKnotsContainsTheExactCurve) {
  const std::uint64_t seed = testing::test_seed("BSplineEnclosureProperty.RangeEnclosure");
  RandomStream rng(seed);
  const std::uint64_t curves = testing::scaled_cases(1000);
  Tally tally;
  const FpEnvironmentGuard guard;
  for (std::uint64_t c = 0; c < curves; ++c) {
    const CubicBSpline spline = random_curve(rng);
    const ExactSpline exact_spline(spline);
    const double width = spline.u_max() - spline.u_min();
    double u0 = spline.u_min() + width * rng.uniform01();
    double u1 = c % 10 == 0 ? u0 : spline.u_min() + width * rng.uniform01();
    if (u1 < u0) std::swap(u0, u1);
    u1 = std::min(u1, spline.u_max());
    const IntervalVec3 box = range_enclosure(guard, spline, u0, u1).value();
    for (int k = 0; k <= 20; ++k) {
      const mpq_class u = mpq_class(u0) + (mpq_class(u1) - mpq_class(u0)) * testing::rational(k, 20);
      // The span of u (closed spans: at a knot either neighbour gives the same point).
      const std::size_t span = spline.find_span(std::clamp(u.get_d(), u0, u1)).value();
      std::size_t chosen = span;
      if (cmp(u, spline.span_u_lo(span)) < 0 && span > 0) chosen = span - 1;
      if (cmp(u, spline.span_u_hi(chosen)) > 0 && chosen + 1 < spline.span_count()) chosen = chosen + 1;
      const auto jet = exact_jet(exact_spline, spline.span_knot_index(chosen), u);
      tally.check(box_contains_exact(box, jet.value));
    }
  }
  std::printf("[ result   ] range enclosures across knots: %llu checks, %llu violations\n",
              static_cast<unsigned long long>(tally.checks), static_cast<unsigned long long>(tally.violations));
  EXPECT_EQ(tally.violations, 0U);
}

TEST(BSplineEnclosureProperty, EnclosuresHoldUnderUpwardRoundingAndFlushToZero) {
  // The self-guarded overloads must restore the kernel's environment whatever the caller left.
  const std::uint64_t seed = testing::test_seed("BSplineEnclosureProperty.HostileEnvironment");
  RandomStream rng(seed);
  const std::uint64_t curves = testing::scaled_cases(500);
  Tally tally;
  const int saved = std::fegetround();
  const unsigned saved_csr = _mm_getcsr();
  for (std::uint64_t c = 0; c < curves; ++c) {
    const CubicBSpline spline = random_curve(rng);
    const ExactSpline exact_spline(spline);
    const double u = spline.u_min() + rng.uniform01() * (spline.u_max() - spline.u_min());
    // What a -ffast-math library elsewhere in the process would leave: FTZ (bit 15) and DAZ
    // (bit 6) on, plus a directed rounding mode.
    std::fesetround(c % 2 == 0 ? FE_UPWARD : FE_DOWNWARD);
    _mm_setcsr(_mm_getcsr() | 0x8040U);
    const auto beziers = all_span_beziers(spline);
    const auto point = evaluate_enclosure(spline, u);
    _mm_setcsr(saved_csr);
    std::fesetround(saved);
    const std::size_t span = spline.find_span(u).value();
    const auto jet = exact_jet(exact_spline, spline.span_knot_index(span), mpq_class(u));
    tally.check(box_contains_exact(point.value(), jet.value));
    tally.check(box_contains_exact(hull_box(beziers[span].curve), jet.value));
  }
  std::fesetround(saved);
  EXPECT_EQ(tally.violations, 0U);
}

// Width decay under subdivision, printed for docs/numerics-bspline.md: the max piece-box width
// (relative to depth 0) halves per level, and the overestimate of the union of the piece boxes
// over the sampled extent of the curve shrinks about 4x per level. Children never exceed their
// parent (nesting) and the max width strictly decreases.
TEST(BSplineEnclosureProperty, SubdivisionStrictlyTightensWidths) {
  const std::uint64_t seed = testing::test_seed("BSplineEnclosureProperty.SubdivisionTightens");
  RandomStream rng(seed);
  const std::uint64_t curves = testing::scaled_cases(300);
  constexpr unsigned kMaxDepth = 8;
  std::vector<double> width_ratio_sum(kMaxDepth + 1, 0.0);
  std::vector<double> excess_ratio_sum(kMaxDepth + 1, 0.0);
  std::uint64_t spans_measured = 0;
  std::uint64_t nesting_violations = 0;
  std::uint64_t not_strict = 0;
  const FpEnvironmentGuard guard;
  for (std::uint64_t c = 0; c < curves; ++c) {
    std::vector<Vec3> free(4);
    for (auto& f : free) f = {rng.uniform(-5e4, 5e4), rng.uniform(-5e4, 5e4), rng.uniform(-4000.0, 0.0)};
    const CubicBSpline spline = route_spline({-5e4, -5e4, -100.0}, free, {5e4, 5e4, -200.0}).value();
    for (std::size_t span = 0; span < spline.span_count(); ++span) {
      const CurvePiece root = span_bezier(guard, spline, span).value().curve;
      // Sampled extent of the curve piece (a lower estimate of the true extent).
      Interval ex, ey, ez;
      for (int k = 0; k <= 4096; ++k) {
        const double u = root.u_lo + (root.u_hi - root.u_lo) * k / 4096.0;
        const Vec3 p = evaluate_plain(spline, u);
        if (k == 0) {
          ex = Interval(p.x), ey = Interval(p.y), ez = Interval(p.z);
        } else {
          ex = auvplan::hull(ex, p.x), ey = auvplan::hull(ey, p.y), ez = auvplan::hull(ez, p.z);
        }
      }
      const double extent = std::max(ex.hi() - ex.lo(), std::max(ey.hi() - ey.lo(), ez.hi() - ez.lo()));
      const double width0 = max_width(hull_box(root));
      std::vector<CurvePiece> level{root};
      double previous_width = width0;
      for (unsigned d = 0; d <= kMaxDepth; ++d) {
        double width = 0.0;
        IntervalVec3 united = hull_box(level[0]);
        for (const auto& p : level) {
          width = std::max(width, max_width(hull_box(p)));
          united = hull(united, hull_box(p));
        }
        const double united_extent = std::max(
            united.x.hi() - united.x.lo(), std::max(united.y.hi() - united.y.lo(), united.z.hi() - united.z.lo()));
        width_ratio_sum[d] += width / width0;
        excess_ratio_sum[d] += (united_extent - extent) / std::max(extent, 1e-300);
        if (d > 0 && !(width < previous_width)) ++not_strict;
        previous_width = width;
        if (d == kMaxDepth) break;
        std::vector<CurvePiece> next;
        for (const auto& p : level) {
          const auto halves = split_midpoint(guard, p).value();
          if (!box_contains(hull_box(p), hull_box(halves.first)) ||
              !box_contains(hull_box(p), hull_box(halves.second))) {
            ++nesting_violations;
          }
          next.push_back(halves.first);
          next.push_back(halves.second);
        }
        level.swap(next);
      }
      ++spans_measured;
    }
  }
  std::printf("[ result   ] width decay over %llu spans (route splines, 1e5 m region)\n",
              static_cast<unsigned long long>(spans_measured));
  std::printf("[ result   ] depth  mean(max piece width / span box width)  mean(union overestimate / extent)\n");
  for (unsigned d = 0; d <= kMaxDepth; ++d) {
    std::printf("[ result   ] %5u  %12.6g  %12.6g\n", d, width_ratio_sum[d] / static_cast<double>(spans_measured),
                excess_ratio_sum[d] / static_cast<double>(spans_measured));
  }
  EXPECT_EQ(nesting_violations, 0U);
  EXPECT_EQ(not_strict, 0U);
  for (unsigned d = 1; d <= kMaxDepth; ++d) {
    EXPECT_LT(excess_ratio_sum[d], excess_ratio_sum[d - 1]) << "depth " << d;
  }
}

// The spline translated by its first control point, coordinate by coordinate where the translation
// is exact for every control point (Sterbenz: the UTM offsets), so that plain-double samples of
// tiny curves far from the origin are not drowned in rounding noise. Length is translation-invariant.
CubicBSpline translated_for_sampling(const CubicBSpline& spline) {
  const auto& p = spline.control_points();
  const Vec3 origin = p[0];
  bool exact_x = true, exact_y = true, exact_z = true;
  for (const Vec3& q : p) {
    exact_x = exact_x && mpq_class(q.x - origin.x) == mpq_class(q.x) - mpq_class(origin.x);
    exact_y = exact_y && mpq_class(q.y - origin.y) == mpq_class(q.y) - mpq_class(origin.y);
    exact_z = exact_z && mpq_class(q.z - origin.z) == mpq_class(q.z) - mpq_class(origin.z);
  }
  std::vector<Vec3> moved;
  for (const Vec3& q : p) {
    moved.push_back({exact_x ? q.x - origin.x : q.x, exact_y ? q.y - origin.y : q.y, exact_z ? q.z - origin.z : q.z});
  }
  return CubicBSpline::create(moved, spline.knots()).value();
}

double max_abs_coordinate(const CubicBSpline& spline) {
  double m = 0.0;
  for (const Vec3& q : spline.control_points()) {
    m = std::max(m, std::max(std::fabs(q.x), std::max(std::fabs(q.y), std::fabs(q.z))));
  }
  return m;
}

TEST(BSplineEnclosureProperty, LengthEnclosureContainsDensePolylineAndConverges) {
  const std::uint64_t seed = testing::test_seed("BSplineEnclosureProperty.Length");
  RandomStream rng(seed);
  const std::uint64_t curves = testing::scaled_cases(300);
  constexpr unsigned kMaxDepth = 8;
  std::uint64_t violations = 0;
  std::uint64_t not_converging = 0;
  std::vector<std::vector<double>> rel_widths(kMaxDepth + 1);
  const FpEnvironmentGuard guard;
  for (std::uint64_t c = 0; c < curves; ++c) {
    const CubicBSpline spline = random_curve(rng);
    const CubicBSpline sampled = translated_for_sampling(spline);
    // Dense polyline (long double sums of plain de Boor chords): at most the arc length, and
    // within about 1e-9 of it at this resolution for these curves.
    long double polyline = 0.0L;
    const int per_span = 4000;
    for (std::size_t span = 0; span < sampled.span_count(); ++span) {
      const double a = sampled.span_u_lo(span);
      const double b = sampled.span_u_hi(span);
      Vec3 previous = evaluate_plain(sampled, a);
      for (int k = 1; k <= per_span; ++k) {
        const double u = k == per_span ? b : a + (b - a) * k / per_span;
        const Vec3 q = evaluate_plain(sampled, u);
        const long double dx = static_cast<long double>(q.x) - previous.x;
        const long double dy = static_cast<long double>(q.y) - previous.y;
        const long double dz = static_cast<long double>(q.z) - previous.z;
        polyline += std::sqrt(dx * dx + dy * dy + dz * dz);
        previous = q;
      }
    }
    const double length_estimate = static_cast<double>(polyline);
    // Rounding of the plain samples: a few ulps of the translated coordinates per sample.
    const double noise = 1e-13 * max_abs_coordinate(sampled) * per_span * static_cast<double>(sampled.span_count()) +
                         1e-9 * length_estimate;
    // Is the geometry well above the rounding noise of the untranslated enclosure (so that the
    // width must shrink with depth)?
    const bool resolvable = length_estimate > 1e-4 * (1.0 + max_abs_coordinate(spline));
    double previous_width = 1e300;
    for (unsigned depth = 0; depth <= kMaxDepth; ++depth) {
      const Interval length = curve_length_enclosure(guard, spline, depth).value();
      if (!(length.lo() <= length_estimate + noise)) ++violations;
      if (!(length.hi() >= length_estimate - noise)) ++violations;
      if (resolvable && depth > 0 && !(length.width() < previous_width)) ++not_converging;
      previous_width = length.width();
      if (resolvable) rel_widths[depth].push_back(length.width() / length_estimate);
    }
  }
  std::printf("[ result   ] length enclosure (%zu resolvable curves): depth  median(width / length)  max\n",
              rel_widths[0].size());
  for (unsigned d = 0; d <= kMaxDepth; ++d) {
    auto& w = rel_widths[d];
    std::sort(w.begin(), w.end());
    std::printf("[ result   ] %5u  %12.4g  %12.4g\n", d, w.empty() ? 0.0 : w[w.size() / 2], w.empty() ? 0.0 : w.back());
  }
  EXPECT_EQ(violations, 0U);
  EXPECT_EQ(not_converging, 0U);
}

// RapidCheck (prints its own seed; shrinks a failure to a small curve): subdivided pieces of any
// depth contain the exact curve and derivatives at any rational parameter they cover.
RC_GTEST_PROP(BSplineEnclosureRapidCheck, SubdividedPiecesContainTheExactCurveAtRationalParameters, ()) {
  const auto count = *rc::gen::inRange<std::size_t>(4, 12);
  const auto coords = *rc::gen::container<std::vector<int>>(3 * count, rc::gen::inRange(-1000000, 1000000));
  const double offset = *rc::gen::element(0.0, 1e6, -3.3e5);
  const double step = *rc::gen::element(1e-6, 0.37, 8.9);  // |x| stays within the 1e7 m domain
  std::vector<Vec3> points(count);
  for (std::size_t i = 0; i < count; ++i) {
    points[i] = {offset + step * coords[3 * i], offset + step * coords[3 * i + 1], step * coords[3 * i + 2]};
  }
  const CubicBSpline spline = CubicBSpline::clamped_uniform(points).value();
  const std::size_t span = *rc::gen::inRange<std::size_t>(0, spline.span_count());
  const auto depth = *rc::gen::inRange(0U, 7U);
  const long numerator = *rc::gen::inRange(0L, 1001L);
  const mpq_class lo(spline.span_u_lo(span));
  const mpq_class hi(spline.span_u_hi(span));
  const mpq_class u = lo + (hi - lo) * testing::rational(numerator, 1000);
  const ExactSpline exact_spline(spline);
  const auto jet = exact_jet(exact_spline, spline.span_knot_index(span), u);
  const FpEnvironmentGuard guard;
  const auto pieces = subdivide(guard, span_bezier(guard, spline, span).value(), depth).value();
  bool covered = false;
  for (const auto& piece : pieces) {
    if (cmp(u, piece.curve.u_lo) < 0 || cmp(u, piece.curve.u_hi) > 0) continue;
    covered = true;
    RC_ASSERT(box_contains_exact(hull_box(piece.curve), jet.value));
    RC_ASSERT(box_contains_exact(hull_box(piece.first_derivative), jet.first));
    RC_ASSERT(box_contains_exact(hull_box(piece.second_derivative), jet.second));
  }
  RC_ASSERT(covered);
}

}  // namespace
}  // namespace auvplan
