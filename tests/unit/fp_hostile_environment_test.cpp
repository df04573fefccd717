// Kernel entry points in a hostile caller environment: FTZ and DAZ forced on (MXCSR bits 15 and 6,
// as a library built with -ffast-math leaves them) together with a directed rounding mode
// (FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO). Every entry point that takes its own guard must still
// return correct enclosures (checked against exact GMP rationals), on inputs where FTZ/DAZ or the
// rounding mode would change the answer, and must hand the caller's environment back unchanged.
//
// What this test deliberately does NOT do: call the inline Interval operators (interval.hpp) or
// sin/cos/atan2 (interval_math.hpp) directly in the hostile environment. Those are building blocks
// that REQUIRE the kernel environment (round-to-nearest, no DAZ): under DAZ a subnormal operand is
// read as zero, so [2^-1074, 2^-1074] + [0, 0] would come out as [-DBL_MIN, DBL_MIN] computed from
// 0 instead of from 2^-1074 (still containing it here, but x * y with subnormal x is read as 0 * y
// and loses all relative information), and glibc's sin/cos are only accurate in round-to-nearest.
// Kernel entry points establish that environment with FpEnvironmentGuard; code that uses the
// building blocks directly must hold a guard (docs/numerics-intervals.md, "Environment").
#include <gtest/gtest.h>

#include <cfenv>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#include "auvplan/geometry/bspline_enclosure.hpp"
#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "property/distance_oracle.hpp"
#include "support/test_seed.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#define AUVPLAN_TEST_X86 1
#else
#define AUVPLAN_TEST_X86 0
#endif

namespace auvplan {
namespace {

constexpr std::uint32_t kDaz = 1u << 6;
constexpr std::uint32_t kFtz = 1u << 15;
constexpr std::uint32_t kFlagBits = 0x3fu;

// Sets FTZ + DAZ and `mode` for its lifetime; restores round-to-nearest, no FTZ/DAZ afterwards.
class HostileEnvironment {
 public:
  explicit HostileEnvironment(int mode) {
#if AUVPLAN_TEST_X86
    _mm_setcsr(_mm_getcsr() | kDaz | kFtz);
#endif
    std::fesetround(mode);
  }
  ~HostileEnvironment() {
    std::fesetround(FE_TONEAREST);
#if AUVPLAN_TEST_X86
    _mm_setcsr(_mm_getcsr() & ~(kDaz | kFtz));
#endif
  }
  HostileEnvironment(const HostileEnvironment&) = delete;
  HostileEnvironment& operator=(const HostileEnvironment&) = delete;
};

std::uint32_t control_bits() {
#if AUVPLAN_TEST_X86
  return _mm_getcsr() & ~kFlagBits;
#else
  return static_cast<std::uint32_t>(std::fegetround());
#endif
}

// The environment is really hostile: DAZ reads a subnormal as zero, FTZ flushes a subnormal result.
TEST(FpHostileEnvironment, TheForcedEnvironmentReallyFlushesSubnormalsAndRoundsDirected) {
#if !AUVPLAN_TEST_X86
  GTEST_SKIP() << "FTZ/DAZ are x86 MXCSR bits";
#else
  const HostileEnvironment hostile(FE_UPWARD);
  volatile double tiny = 0x1p-1074;
  volatile double one = 1.0;
  EXPECT_EQ(tiny + 0.0 == 0.0, true) << "DAZ must read the subnormal operand as zero";
  volatile double small = 0x1p-60;
  EXPECT_GT(one + small, 1.0) << "upward rounding must be in effect";
  EXPECT_EQ(std::fegetround(), FE_UPWARD);
#endif
}

struct Case {
  oracle::SegmentCase geometry;
  double radius;
};

// Cases where the environment matters: subnormal-range geometry (DAZ would read it as 0),
// UTM-sized and km-scale geometry with inexact products (directed rounding would bias them),
// points on the segment and near the piece boundaries.
std::vector<Case> make_cases(std::uint64_t seed, std::size_t n) {
  RandomStream rs(seed);
  std::vector<Case> cases;
  cases.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Case c{oracle::hostile_segment_case(rs), 0.0};
    if ((i & 3u) == 0) c.geometry = oracle::hostile_segment_case_of(rs, 6);  // subnormal range
    c.radius = (i & 1u) != 0 ? rs.uniform(0.0, 5e3) : std::ldexp(rs.uniform01(), -1060);
    cases.push_back(c);
  }
  return cases;
}

void check_entry_points_in(int mode, const char* mode_name) {
  const auto cases = make_cases(testing::test_seed(mode_name), testing::scaled_cases(10000));
  oracle::ExactSegmentDistance exact;
  oracle::Rational rho2, best;
  std::uint64_t violations = 0, restore_failures = 0;
  // Polyline through the segment start points of the first 8 cases (batch entry points).
  std::vector<Vec3> polyline;
  for (std::size_t i = 0; i < 8 && i < cases.size(); ++i) polyline.push_back(cases[i].geometry.a);
  for (const Case& c : cases) {
    const Segment3 s{c.geometry.a, c.geometry.b};
    const Ball ball{c.geometry.p, c.radius};
    Interval d, range, poly_point, poly_ball;
    std::uint32_t before = 0, after = 0;
    {
      const HostileEnvironment hostile(mode);
      before = control_bits();
      d = point_segment_distance(c.geometry.p, s);
      range = segment_ball_distance_range(s, ball);
      poly_point = polyline_point_distance(polyline, c.geometry.p);
      poly_ball = polyline_ball_distance_range(polyline, ball);
      after = control_bits();
      if (std::fegetround() != mode) ++restore_failures;
    }
    if (before != after) ++restore_failures;
    // Oracles run in the normal environment (GMP is exact in any case).
    exact.squared(c.geometry.p, c.geometry.a, c.geometry.b, rho2);
    exact.squared(c.geometry.p, polyline[0], polyline[1], best);
    for (std::size_t k = 1; k + 1 < polyline.size(); ++k) {
      oracle::Rational leg;
      exact.squared(c.geometry.p, polyline[k], polyline[k + 1], leg);
      if (mpq_cmp(leg.get(), best.get()) < 0) mpq_set(best.get(), leg.get());
    }
    const bool ok = oracle::encloses_sqrt(d, rho2) && oracle::encloses_ball_range(range, rho2, c.radius) &&
                    oracle::encloses_sqrt(poly_point, best) && oracle::encloses_ball_range(poly_ball, best, c.radius);
    if (!ok && violations++ < 5) {
      std::printf("VIOLATION in %s: p=(%a,%a,%a) a=(%a,%a,%a) b=(%a,%a,%a) d=[%a,%a]\n", mode_name, c.geometry.p.x,
                  c.geometry.p.y, c.geometry.p.z, c.geometry.a.x, c.geometry.a.y, c.geometry.a.z, c.geometry.b.x,
                  c.geometry.b.y, c.geometry.b.z, d.lo(), d.hi());
    }
  }
  EXPECT_EQ(violations, 0u) << mode_name;
  EXPECT_EQ(restore_failures, 0u) << mode_name << ": the caller's environment must come back unchanged";
}

TEST(FpHostileEnvironment, EntryPointsEncloseExactDistancesUnderFtzDazAndUpwardRounding) {
  check_entry_points_in(FE_UPWARD, "ftz_daz_upward");
}
TEST(FpHostileEnvironment, EntryPointsEncloseExactDistancesUnderFtzDazAndDownwardRounding) {
  check_entry_points_in(FE_DOWNWARD, "ftz_daz_downward");
}
TEST(FpHostileEnvironment, EntryPointsEncloseExactDistancesUnderFtzDazAndTowardZeroRounding) {
  check_entry_points_in(FE_TOWARDZERO, "ftz_daz_toward_zero");
}

// A subnormal-scale case where DAZ, if the guard did not clear it, would read every coordinate
// as zero and report distance 0 for points that are 2^-1060 apart.
TEST(FpHostileEnvironment, SubnormalGeometryIsNotReadAsZeroUnderDaz) {
  const Vec3 p{0x1p-1060, 0.0, 0.0};
  const Segment3 s{{0.0, 0x1p-1065, 0.0}, {0.0, 0x1p-1062, 0.0}};
  Interval d;
  {
    const HostileEnvironment hostile(FE_UPWARD);
    d = point_segment_distance(p, s);
  }
  oracle::ExactSegmentDistance exact;
  oracle::Rational rho2;
  exact.squared(p, s.a, s.b, rho2);
  EXPECT_TRUE(oracle::encloses_sqrt(d, rho2));
  EXPECT_GT(d.hi(), 0.0);
}

TEST(FpHostileEnvironment, GuardRestoresFtzDazAndRoundingAfterScope) {
#if !AUVPLAN_TEST_X86
  GTEST_SKIP() << "FTZ/DAZ are x86 MXCSR bits";
#else
  const HostileEnvironment hostile(FE_DOWNWARD);
  const std::uint32_t before = control_bits();
  {
    const FpEnvironmentGuard guard;
    EXPECT_TRUE(guard.changed_environment());
    EXPECT_EQ(_mm_getcsr() & (kDaz | kFtz), 0u);
    EXPECT_EQ(std::fegetround(), FE_TONEAREST);
  }
  EXPECT_EQ(control_bits(), before);
  EXPECT_EQ(std::fegetround(), FE_DOWNWARD);
#endif
}

// The knot vector defines the curve that is evaluated and certified, so a caller's rounding mode
// must not change it (fuzz finding C1, docs/fuzzing.md: 1/3 rounded upward gave another curve).
TEST(FpHostileEnvironment, ClampedUniformKnotsDoNotDependOnTheCallersEnvironment) {
  for (std::size_t n = kMinBSplineControlPoints; n <= 40; ++n) {
    const auto reference = clamped_uniform_knots(n);
    ASSERT_TRUE(reference.has_value());
    for (const int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
      std::vector<double> knots;
      {
        const HostileEnvironment hostile(mode);
        auto k = clamped_uniform_knots(n);
        ASSERT_TRUE(k.has_value());
        knots = *k;
      }
      EXPECT_EQ(knots, *reference) << n << " control points, rounding mode " << mode;
    }
  }
}

}  // namespace
}  // namespace auvplan
