// Enclosure property of point_segment_distance (and of each of its two paths) against the exact
// squared distance in GMP rationals: lo >= 0 and lo^2 <= rho^2 <= hi^2, decided exactly.
// The property must hold for the fast path (a-priori error bound) whenever it answers, for the
// interval path always, and for the public function; both paths must be exercised.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "property/distance_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

constexpr std::uint64_t kCases = 1'000'000;

void report(const char* what, const oracle::SegmentCase& c, const Interval& r, std::uint64_t& violations) {
  if (violations++ < 5) {
    std::printf("VIOLATION %s: p=(%a,%a,%a) a=(%a,%a,%a) b=(%a,%a,%a) result=[%a,%a]\n", what, c.p.x, c.p.y, c.p.z,
                c.a.x, c.a.y, c.a.z, c.b.x, c.b.y, c.b.z, r.lo(), r.hi());
  }
}

TEST(PointSegmentDistanceProperty, BothPathsAndThePublicFunctionEncloseTheExactDistance) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("point_segment_distance"));
  oracle::ExactSegmentDistance exact;
  oracle::Rational rho2;
  oracle::WidthStats public_widths("point_segment_distance");
  std::vector<oracle::WidthStats> family_widths;
  for (const char* name : oracle::kSegmentFamilyNames) family_widths.emplace_back(std::string("  family ") + name);
  oracle::WidthStats fast_widths("point_segment_distance fast path");
  oracle::WidthStats interval_widths("point_segment_distance interval path");
  std::uint64_t violations = 0, fast_answers = 0, fallbacks = 0;
  const std::uint64_t n = testing::scaled_cases(kCases);
  for (std::uint64_t i = 0; i < n; ++i) {
    const oracle::SegmentCase c = oracle::hostile_segment_case(rs);
    const Segment3 s{c.a, c.b};
    exact.squared(c.p, c.a, c.b, rho2);
    const double rho = std::sqrt(rho2.to_double());
    const Interval r = point_segment_distance(guard, c.p, s);
    if (!oracle::encloses_sqrt(r, rho2)) report("public", c, r, violations);
    public_widths.add(r.hi() - r.lo(), rho);
    family_widths[static_cast<std::size_t>(c.family)].add(r.hi() - r.lo(), rho);
    const auto fast = point_segment_distance_fast_path(guard, c.p, s);
    if (fast.has_value()) {
      ++fast_answers;
      if (!oracle::encloses_sqrt(*fast, rho2)) report("fast path", c, *fast, violations);
      fast_widths.add(fast->hi() - fast->lo(), rho);
    } else {
      ++fallbacks;
    }
    const Interval slow = point_segment_distance_interval_path(guard, c.p, s);
    if (!oracle::encloses_sqrt(slow, rho2)) report("interval path", c, slow, violations);
    interval_widths.add(slow.hi() - slow.lo(), rho);
  }
  public_widths.print();
  for (auto& w : family_widths) w.print();
  fast_widths.print();
  interval_widths.print();
  std::printf("[ cases    ] point_segment_distance: %llu cases, fast path answered %llu, fell back %llu, %llu violations\n",
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(fast_answers),
              static_cast<unsigned long long>(fallbacks), static_cast<unsigned long long>(violations));
  EXPECT_EQ(violations, 0u);
  EXPECT_GT(fast_answers, n / 2) << "the fast path must carry most cases";
  EXPECT_GT(fallbacks, n / 100) << "the fallback must be exercised";
}

// In the ordinary case (km-scale geometry at UTM offsets, away from the piece boundaries) the fast
// path answers and its width is at most 2^-47 rho + 2^-46 |p - a| (the proven bound is
// 2^-48 rho + 2^-47 max|p_i - a_i| plus rounding).
TEST(PointSegmentDistanceProperty, FastPathAnswersOrdinaryUtmCasesTightly) {
  const FpEnvironmentGuard guard;
  RandomStream rs(testing::test_seed("point_segment_fast_ordinary"));
  std::uint64_t declined = 0;
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const Vec3 utm{5e5 + rs.uniform(0.0, 5e5), 4e6 + rs.uniform(0.0, 1e6), -rs.uniform(0.0, 6000.0)};
    const Vec3 a = utm + oracle::random_in_cube(rs, 1e4);
    const Vec3 b = utm + oracle::random_in_cube(rs, 1e4);
    const Vec3 p = utm + oracle::random_in_cube(rs, 3e4);
    const auto fast = point_segment_distance_fast_path(guard, p, {a, b});
    if (!fast.has_value()) {
      ++declined;
      continue;
    }
    worst = std::max(worst, (fast->hi() - fast->lo()) / (fast->hi() * 0x1p-47 + norm(p - a) * 0x1p-46));
  }
  EXPECT_LT(declined, 10u);
  EXPECT_LE(worst, 1.0);
}

}  // namespace
}  // namespace auvplan
