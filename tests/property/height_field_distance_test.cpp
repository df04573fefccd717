// surface_distance against a brute-force exact oracle: CGAL's exact rational kernel computes the
// squared segment-triangle distance for EVERY triangle of a small grid (no pruning, no use of the
// vertical clearance); the minimum's square root must lie in the returned interval.
#include <gtest/gtest.h>

#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "auvplan/geometry/height_field.hpp"
#include "support/height_field_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using testing::Rational;
using K = CGAL::Simple_cartesian<Rational>;

// Exact squared distance from the segment to the union of all triangles. Segment-triangle
// distance of disjoint convex sets is attained with a segment end point or a triangle edge.
Rational exact_squared_surface_distance(const HeightField& f, const Segment3& s) {
  const K::Point_3 a(s.a.x, s.a.y, s.a.z), b(s.b.x, s.b.y, s.b.z);
  auto node = [&](std::size_t i, std::size_t j) {
    return K::Point_3(Rational(f.origin_x_m()) + Rational(static_cast<double>(i)) * Rational(f.spacing_x_m()),
                      Rational(f.origin_y_m()) + Rational(static_cast<double>(j)) * Rational(f.spacing_y_m()),
                      Rational(f.node_elevation_m(i, j)));
  };
  bool have = false;
  Rational best;
  for (std::size_t j = 0; j + 1 < f.ny(); ++j) {
    for (std::size_t i = 0; i + 1 < f.nx(); ++i) {
      const K::Triangle_3 tris[2] = {K::Triangle_3(node(i, j), node(i + 1, j), node(i + 1, j + 1)),
                                     K::Triangle_3(node(i, j), node(i, j + 1), node(i + 1, j + 1))};
      for (const auto& tri : tris) {
        Rational d;
        if (a == b) {
          d = CGAL::squared_distance(a, tri);
        } else {
          const K::Segment_3 seg(a, b);
          if (CGAL::do_intersect(seg, tri)) {
            d = Rational(0);
          } else {
            d = std::min(CGAL::squared_distance(a, tri), CGAL::squared_distance(b, tri));
            for (int e = 0; e < 3; ++e) {
              d = std::min(d,
                           CGAL::squared_distance(seg, K::Segment_3(tri.vertex(e), tri.vertex((e + 1) % 3))));
            }
          }
        }
        if (!have || d < best) best = d;
        have = true;
      }
    }
  }
  return best;
}

TEST(HeightFieldDistanceProperty, EnclosesExactSegmentSurfaceDistance) {
  const std::uint64_t seed = testing::test_seed("HeightFieldDistanceProperty.EnclosesExactDistance");
  RandomStream rng(seed);
  const std::uint64_t cases = testing::scaled_cases(1500);
  std::uint64_t violations = 0, zero_cases = 0;
  std::vector<double> widths;
  for (std::uint64_t n = 0; n < cases;) {
    const testing::RandomTerrain terrain = testing::random_terrain(rng, 8);
    for (int s = 0; s < 10 && n < cases; ++s, ++n) {
      const auto kind = static_cast<testing::SegmentKind>(
          rng.uniform_index(static_cast<std::uint64_t>(testing::SegmentKind::count)));
      Segment3 seg = testing::random_segment(rng, terrain.field, kind, terrain.exact_nodes);
      // Lift some segments well above the seabed so that the pruning has work to do.
      if (rng.uniform01() < 0.3) {
        const double lift = rng.uniform(0.0, 3.0) * terrain.field.spacing_x_m();
        seg.a.z += lift;
        seg.b.z += lift;
      }
      const FpEnvironmentGuard guard;
      const auto got = surface_distance(guard, terrain.field, seg);
      ASSERT_TRUE(got.has_value()) << got.error().describe();
      const Rational exact2 = exact_squared_surface_distance(terrain.field, seg);
      if (exact2 == Rational(0)) ++zero_cases;
      const Rational lo(got->lo()), hi(got->hi());
      if (!(got->lo() >= 0.0 && lo * lo <= exact2 && exact2 <= hi * hi)) {
        ++violations;
        if (violations <= 5) {
          ADD_FAILURE() << "distance [" << got->lo() << ", " << got->hi() << "] misses exact sqrt("
                        << CGAL::to_double(exact2) << ") kind " << static_cast<int>(kind);
        }
      }
      widths.push_back(got->width());
    }
  }
  std::sort(widths.begin(), widths.end());
  std::printf("[ result   ] %llu segments (%llu touching or crossing): %llu violations\n",
              static_cast<unsigned long long>(cases), static_cast<unsigned long long>(zero_cases),
              static_cast<unsigned long long>(violations));
  std::printf("[ widths   ] absolute m: median %.3g  p99 %.3g  max %.3g\n", widths[widths.size() / 2],
              widths[widths.size() * 99 / 100], widths.back());
  EXPECT_EQ(violations, 0u);
}

}  // namespace
}  // namespace auvplan
