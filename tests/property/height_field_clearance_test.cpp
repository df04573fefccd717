// vertical_clearance against the exact rational oracle (tests/support/height_field_oracle.hpp):
// the returned interval must contain the exact minimum vertical clearance on every case.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfenv>
#include <cstdio>
#include <vector>

#include "auvplan/geometry/height_field.hpp"
#include "support/height_field_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using testing::Rational;

struct WidthStats {
  std::vector<double> absolute_m;
  std::vector<double> relative;  // width / max(|exact|, 1 m)
  void print(const char* label) {
    std::sort(absolute_m.begin(), absolute_m.end());
    std::sort(relative.begin(), relative.end());
    auto q = [](const std::vector<double>& v, double p) {
      return v.empty() ? 0.0 : v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
    };
    std::printf("[ widths   ] %s: n=%zu  absolute m: median %.3g  p90 %.3g  p99 %.3g  max %.3g\n", label,
                absolute_m.size(), q(absolute_m, 0.5), q(absolute_m, 0.9), q(absolute_m, 0.99),
                q(absolute_m, 1.0));
    std::printf("[ widths   ] %s: relative to max(|exact|, 1 m): median %.3g  p90 %.3g  p99 %.3g  max %.3g\n",
                label, q(relative, 0.5), q(relative, 0.9), q(relative, 0.99), q(relative, 1.0));
  }
};

void check_against_oracle(std::uint64_t seed, std::uint64_t cases, int rounding_mode, const char* label) {
  RandomStream rng(seed);
  std::uint64_t violations = 0;
  std::uint64_t parameter_violations = 0;
  std::uint64_t missed_cells = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(testing::SegmentKind::count)> per_kind{};
  WidthStats widths;
  std::uint64_t done = 0;
  std::uint64_t terrains = 0, point_slope_terrains = 0;
  while (done < cases) {
    const testing::RandomTerrain terrain = testing::random_terrain(rng);
    ++terrains;
    if (terrain.field.exact_node_differences()) ++point_slope_terrains;
    for (int s = 0; s < 20 && done < cases; ++s, ++done) {
      const auto kind = static_cast<testing::SegmentKind>(
          rng.uniform_index(static_cast<std::uint64_t>(testing::SegmentKind::count)));
      ++per_kind[static_cast<std::size_t>(kind)];
      const Segment3 seg = testing::random_segment(rng, terrain.field, kind, terrain.exact_nodes);
      // The caller's environment may be hostile; the kernel's own guard must fix it.
      const int saved = std::fegetround();
      std::fesetround(rounding_mode);
      const auto got = vertical_clearance(terrain.field, seg);
      std::fesetround(saved);
      ASSERT_TRUE(got.has_value()) << got.error().describe();
      const testing::ExactClearance exact = testing::exact_vertical_clearance(terrain.field, seg);
      const Interval c = got->min_clearance_m;
      if (!(Rational(c.lo()) <= exact.minimum && exact.minimum <= Rational(c.hi()))) {
        ++violations;
        if (violations <= 5) {
          ADD_FAILURE() << "enclosure [" << c.lo() << ", " << c.hi() << "] misses exact "
                        << CGAL::to_double(exact.minimum) << " (kind " << static_cast<int>(kind) << ", a=("
                        << seg.a.x << "," << seg.a.y << "," << seg.a.z << ") b=(" << seg.b.x << "," << seg.b.y
                        << "," << seg.b.z << "))";
        }
      }
      // The reported parameter is a point whose exact clearance the upper bound covers.
      const Rational at =
          testing::exact_clearance_at(terrain.field, seg, Rational(got->parameter_at_minimum));
      if (!(at <= Rational(c.hi())) || got->parameter_at_minimum < 0.0 || got->parameter_at_minimum > 1.0) {
        ++parameter_violations;
      }
      if (got->cells_crossed < exact.cells) ++missed_cells;
      widths.absolute_m.push_back(c.width());
      widths.relative.push_back(c.width() / std::max(std::fabs(CGAL::to_double(exact.minimum)), 1.0));
    }
  }
  std::printf("[ cases    ] %s: %llu terrains (%llu with exact node differences, i.e. point slopes)\n", label,
              static_cast<unsigned long long>(terrains),
              static_cast<unsigned long long>(point_slope_terrains));
  std::printf("[ cases    ] %s: %llu segments, kinds:", label, static_cast<unsigned long long>(done));
  for (auto n : per_kind) std::printf(" %llu", static_cast<unsigned long long>(n));
  std::printf(
      "\n[ result   ] %s: %llu enclosure violations, %llu parameter violations, %llu cell-count shortfalls\n",
      label, static_cast<unsigned long long>(violations),
      static_cast<unsigned long long>(parameter_violations), static_cast<unsigned long long>(missed_cells));
  widths.print(label);
  EXPECT_EQ(violations, 0u);
  EXPECT_EQ(parameter_violations, 0u);
  EXPECT_EQ(missed_cells, 0u);
}

TEST(HeightFieldClearanceProperty, EnclosesExactMinimumOnRandomTerrainAndDegenerateSegments) {
  const std::uint64_t seed = testing::test_seed("HeightFieldClearanceProperty.EnclosesExactMinimum");
  check_against_oracle(seed, testing::scaled_cases(20000), FE_TONEAREST, "round-to-nearest caller");
}

TEST(HeightFieldClearanceProperty, EnclosesExactMinimumWhenCallerRoundsUpward) {
  const std::uint64_t seed = testing::test_seed("HeightFieldClearanceProperty.CallerRoundsUpward");
  check_against_oracle(seed, testing::scaled_cases(2000), FE_UPWARD, "upward-rounding caller");
}

TEST(HeightFieldClearanceProperty, SeabedElevationEnclosesExactSurface) {
  const std::uint64_t seed = testing::test_seed("HeightFieldClearanceProperty.SeabedElevation");
  RandomStream rng(seed);
  std::uint64_t violations = 0;
  const std::uint64_t cases = testing::scaled_cases(20000);
  for (std::uint64_t n = 0; n < cases;) {
    const testing::RandomTerrain terrain = testing::random_terrain(rng);
    for (int s = 0; s < 20 && n < cases; ++s, ++n) {
      const auto kind = static_cast<testing::SegmentKind>(
          rng.uniform_index(static_cast<std::uint64_t>(testing::SegmentKind::count)));
      const Segment3 seg = testing::random_segment(rng, terrain.field, kind, terrain.exact_nodes);
      const FpEnvironmentGuard guard;
      const auto got = seabed_elevation(guard, terrain.field, seg.a.x, seg.a.y);
      ASSERT_TRUE(got.has_value()) << got.error().describe();
      // Exact surface under a: clearance of a vertical segment at z = 0 is -S.
      const Segment3 probe{{seg.a.x, seg.a.y, 0.0}, {seg.a.x, seg.a.y, 0.0}};
      const Rational exact_surface = -testing::exact_clearance_at(terrain.field, probe, Rational(0));
      if (!(Rational(got->lo()) <= exact_surface && exact_surface <= Rational(got->hi()))) ++violations;
    }
  }
  EXPECT_EQ(violations, 0u);
}

}  // namespace
}  // namespace auvplan
