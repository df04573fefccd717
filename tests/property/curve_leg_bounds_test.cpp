// The bounds of the curve between two samples (src/evaluation/curve_checks.hpp, used by
// EvaluatorOptions::between_samples = curve) against the exact curve: GMP rationals from the same
// double control points and knots (tests/support/bspline_oracle.hpp). At 33 parameters of every
// sample interval (its ends included) the exact point, C' and C'' must satisfy every bound: the
// z range, the deviation from the chord (the leg between the two computed samples, exactly
// interpolated), the curvature |C' x C''| / |C'|^3 and the pitch tangent |C'_z| / |C'_xy|, compared
// squared in exact arithmetic. Routes: random free points over a Map-1-sized box, near-collinear
// ones, repeated free points (cusps, where the bound may be +inf but never too low), 1 to 6 free
// points and 3 to 150 samples. The bounds must also be useful: over legs with a finite bound, the
// curvature bound divided by the largest exact curvature at the 33 parameters has a median of at
// most 1.5 and a 90th percentile of at most 5 (measured: 1.14 and 3.25 at the default seed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "auvplan/geometry/bspline_enclosure.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/random/random_stream.hpp"
#include "auvplan/route/bspline_route.hpp"
#include "evaluation/curve_checks.hpp"
#include "support/bspline_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using testing::ExactSpline;
using testing::ExactVec3;

mpq_class dot(const ExactVec3& a, const ExactVec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
ExactVec3 cross(const ExactVec3& a, const ExactVec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// The span s of the exact spline with t[s] <= u <= t[s+1], t[s] < t[s+1].
std::size_t span_of(const std::vector<mpq_class>& t, const mpq_class& u) {
  std::size_t s = 3;
  while (s + 1 < t.size() - 4 && t[s + 1] <= u) ++s;
  return s;
}

TEST(CurveLegBounds, HoldForTheExactCurveBetweenEverySampleAndAreTight) {
  const FpEnvironmentGuard guard;
  RandomStream rs(auvplan::testing::test_seed("CurveLegBounds.Exact"));
  const std::uint64_t routes = auvplan::testing::scaled_cases(40);
  std::size_t legs_checked = 0, points_checked = 0, infinite = 0;
  std::vector<double> ratios;
  for (std::uint64_t n = 0; n < routes; ++n) {
    const std::size_t free_count = 1 + rs.uniform_index(6);
    const std::size_t samples = 3 + rs.uniform_index(148);
    const int kind = static_cast<int>(rs.uniform_index(4));
    const Vec3 start{rs.uniform(0.0, 1e4), rs.uniform(0.0, 1e4), -rs.uniform(10.0, 100.0)};
    const Vec3 end{rs.uniform(3e5, 4e5), rs.uniform(3e5, 4e5), -rs.uniform(10.0, 100.0)};
    std::vector<Vec3> free(free_count);
    for (std::size_t k = 0; k < free_count; ++k) {
      const double f = (static_cast<double>(k) + 1.0) / static_cast<double>(free_count + 1);
      const Vec3 on_line = start + f * (end - start);
      switch (kind) {
        case 0:  // anywhere in the box
          free[k] = {rs.uniform(0.0, 4.4e5), rs.uniform(0.0, 4.4e5), -rs.uniform(0.0, 1500.0)};
          break;
        case 1:  // nearly on the straight line (small curvature everywhere)
          free[k] = on_line + Vec3{rs.uniform(-50.0, 50.0), rs.uniform(-50.0, 50.0), rs.uniform(-5.0, 5.0)};
          break;
        case 2:  // a repeated free point (C' may vanish: a cusp)
          free[k] = k > 0 && rs.uniform01() < 0.5 ? free[k - 1] : on_line + Vec3{rs.uniform(-2e4, 2e4), rs.uniform(-2e4, 2e4), 0.0};
          break;
        default:  // a zig-zag
          free[k] = on_line + Vec3{(k % 2 == 0 ? 1.0 : -1.0) * rs.uniform(1e3, 5e4), rs.uniform(-1e3, 1e3), rs.uniform(-200.0, 0.0)};
          break;
      }
    }
    auto route = BSplineRoute::create({free_count, samples});
    ASSERT_TRUE(route);
    std::vector<Vec3> control(route->control_point_count());
    route->assemble_control_points(start, end, free, control);
    std::vector<Vec3> pts(samples), d1(samples), d2(samples);
    route->sample(control, pts);
    route->sample_derivatives(control, d1, d2);
    const std::span<const double> knots = route->interior_knots();
    std::vector<Vec3> knot_points(knots.size()), knot_first(knots.size());
    route->sample_interior_knots(control, knot_points, knot_first);
    auto spline = route_spline(start, free, end);
    ASSERT_TRUE(spline);
    const ExactSpline exact(*spline);
    const std::vector<double>& su = route->sample_parameters();
    const Vec3 start_direction = control[3] - control[0];
    const Vec3 end_direction = control.back() - control[control.size() - 4];
    for (std::size_t leg = 0; leg + 1 < samples; ++leg) {
      // The breakpoints as the evaluator builds them.
      std::vector<double> bu{su[leg]};
      std::vector<Vec3> bp{pts[leg]}, bf{d1[leg]};
      for (std::size_t k = 0; k < knots.size(); ++k) {
        if (knots[k] > su[leg] && knots[k] < su[leg + 1]) {
          bu.push_back(knots[k]);
          bp.push_back(knot_points[k]);
          bf.push_back(knot_first[k]);
        }
      }
      bu.push_back(su[leg + 1]);
      bp.push_back(pts[leg + 1]);
      bf.push_back(d1[leg + 1]);
      const auto b = evaluation_detail::curve_leg_bounds(bu, bp, bf, knots.front(), knots.back(), start_direction,
                                                         end_direction);
      ++legs_checked;
      if (!(b.curvature_hi < std::numeric_limits<double>::infinity())) ++infinite;
      const mpq_class u0(su[leg]), u1(su[leg + 1]);
      const ExactVec3 p0 = testing::exact(pts[leg]), p1 = testing::exact(pts[leg + 1]);
      const mpq_class dev_xy(b.deviation_xy_m), dev_z(b.deviation_z_m), z_lo(b.z_lo_m), z_hi(b.z_hi_m);
      double largest_curvature = 0.0;
      for (int m = 0; m <= 32; ++m) {
        const mpq_class f = testing::rational(m, 32);
        const mpq_class u = u0 + f * (u1 - u0);
        const auto jet = testing::exact_jet(exact, span_of(exact.knots, u), u);
        ++points_checked;
        SCOPED_TRACE("route " + std::to_string(n) + " (kind " + std::to_string(kind) + ", " + std::to_string(free_count) +
                     " free points, " + std::to_string(samples) + " samples) leg " + std::to_string(leg) + " at " +
                     std::to_string(m) + "/32");
        ASSERT_GE(jet.value.z, z_lo);
        ASSERT_LE(jet.value.z, z_hi);
        const ExactVec3 chord{p0.x + f * (p1.x - p0.x), p0.y + f * (p1.y - p0.y), p0.z + f * (p1.z - p0.z)};
        const mpq_class ex = jet.value.x - chord.x, ey = jet.value.y - chord.y, ez = jet.value.z - chord.z;
        ASSERT_LE(ex * ex + ey * ey, dev_xy * dev_xy);
        ASSERT_LE(abs(ez), dev_z);
        const mpq_class speed_sq = dot(jet.first, jet.first);
        const ExactVec3 c = cross(jet.first, jet.second);
        if (b.curvature_hi < std::numeric_limits<double>::infinity()) {
          const mpq_class k(b.curvature_hi);
          ASSERT_LE(dot(c, c), k * k * speed_sq * speed_sq * speed_sq);
        }
        if (b.tan_pitch_hi < std::numeric_limits<double>::infinity()) {
          const mpq_class t(b.tan_pitch_hi);
          ASSERT_LE(jet.first.z * jet.first.z, t * t * (jet.first.x * jet.first.x + jet.first.y * jet.first.y));
        }
        if (sgn(speed_sq) > 0) {
          const double speed = std::sqrt(speed_sq.get_d());
          largest_curvature = std::max(largest_curvature, std::sqrt(dot(c, c).get_d()) / (speed * speed * speed));
        }
      }
      if (b.curvature_hi < std::numeric_limits<double>::infinity() && largest_curvature > 1e-9) {
        ratios.push_back(b.curvature_hi / largest_curvature);
      }
    }
  }
  ASSERT_FALSE(ratios.empty());
  std::sort(ratios.begin(), ratios.end());
  const double p90 = ratios[ratios.size() * 9 / 10];
  std::printf("curve bounds: %zu legs, %zu exact points, %zu legs with an unbounded curvature; curvature bound / "
              "largest exact curvature: median %.3f, 90th percentile %.3f\n",
              legs_checked, points_checked, infinite, ratios[ratios.size() / 2], p90);
  // The tightness over enough legs (the sanitizer runs' AUVPLAN_TEST_CASES_SCALE = 0.1 leaves a
  // few routes, whose percentiles say little).
  if (ratios.size() >= 1000) {
    EXPECT_LE(ratios[ratios.size() / 2], 1.5);
    EXPECT_LE(p90, 5.0);
  }
}

}  // namespace
}  // namespace auvplan
