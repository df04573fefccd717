// The search's plane bound of a leg's minimum vertical clearance (src/evaluation/seabed_bound.hpp,
// docs/evaluator.md §5 "the plane bound") against the exact rational oracle
// (tests/support/height_field_oracle.hpp) and against the kernel's vertical_clearance, on random
// terrains (smooth, spiky, flat patches, integer steps; exact and inexact node differences) and
// random segments of every kind the kernel's own property test uses (grid lines, diagonals, through
// and to nodes, tiny, vertical).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/height_field.hpp"
#include "evaluation/evaluator_detail.hpp"
#include "evaluation/seabed_bound.hpp"
#include "support/height_field_oracle.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using testing::Rational;

// The grid view and cell box exactly as the Evaluator builds them (evaluator.cpp, pass 1).
struct GridTables {
  std::vector<double> node_x, node_y;
  evaluation_detail::SeabedGridView view;
  explicit GridTables(const HeightField& f)
      : node_x(evaluation_detail::node_coordinate_table(f.origin_x_m(), f.spacing_x_m(), f.nx())),
        node_y(evaluation_detail::node_coordinate_table(f.origin_y_m(), f.spacing_y_m(), f.ny())) {
    view = {f.origin_x_m(), f.origin_y_m(), 1.0 / f.spacing_x_m(), 1.0 / f.spacing_y_m(), f.nx(), f.ny(),
            f.elevations_m().data(), node_x.data(), node_y.data()};
  }
  bool cells(const Segment3& s, std::size_t& i0, std::size_t& i1, std::size_t& j0, std::size_t& j1) const {
    return evaluation_detail::cell_range(view.origin_x_m, view.inverse_spacing_x, view.nx, view.node_x_m,
                                         std::min(s.a.x, s.b.x), std::max(s.a.x, s.b.x), i0, i1) &&
           evaluation_detail::cell_range(view.origin_y_m, view.inverse_spacing_y, view.ny, view.node_y_m,
                                         std::min(s.a.y, s.b.y), std::max(s.a.y, s.b.y), j0, j1);
  }
};

TEST(SeabedPlaneBound, EnclosesTheExactMinimumClearanceAndContainsTheKernelsEnclosureWithItsSlack) {
  const std::uint64_t seed = auvplan::testing::test_seed("SeabedPlaneBound.Encloses");
  const std::uint64_t cases = auvplan::testing::scaled_cases(20000);
  RandomStream rng(seed);
  const FpEnvironmentGuard guard;
  std::uint64_t done = 0, outside = 0, decided_clear = 0, decided_short = 0, node_undecided = 0;
  std::uint64_t plane_clear = 0, plane_short = 0, inexact_terrains = 0;
  while (done < cases) {
    const testing::RandomTerrain terrain = testing::random_terrain(rng);
    const HeightField& f = terrain.field;
    const GridTables tables(f);
    inexact_terrains += f.exact_node_differences() ? 0 : 1;
    for (int s = 0; s < 20 && done < cases; ++s, ++done) {
      const auto kind = static_cast<testing::SegmentKind>(
          rng.uniform_index(static_cast<std::uint64_t>(testing::SegmentKind::count)));
      const Segment3 seg = testing::random_segment(rng, f, kind, terrain.exact_nodes);
      std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
      if (!tables.cells(seg, i0, i1, j0, j1)) {
        ++outside;  // the evaluator reports outside_bathymetry without a bound
        continue;
      }
      const evaluation_detail::PlaneClearanceBound bound = evaluation_detail::plane_clearance_bound(
          tables.view, f.exact_node_differences(), seg.a, seg.b, i0, i1, j0, j1);
      const testing::ExactClearance exact = testing::exact_vertical_clearance(f, seg);
      ASSERT_TRUE(bound.lo <= bound.hi) << "case " << done;
      EXPECT_TRUE(Rational(bound.lo) <= exact.minimum)
          << "case " << done << " kind " << static_cast<int>(kind) << ": lower bound " << bound.lo
          << " above the exact minimum " << CGAL::to_double(exact.minimum);
      EXPECT_TRUE(exact.minimum <= Rational(bound.hi))
          << "case " << done << " kind " << static_cast<int>(kind) << ": upper bound " << bound.hi
          << " below the exact minimum " << CGAL::to_double(exact.minimum);
      // With the slack the evaluator adds, the bound holds the kernel's enclosure, so that the search
      // decides the margin as a report (decided by the kernel) does.
      const auto kernel = vertical_clearance(guard, f, seg);
      ASSERT_TRUE(kernel.has_value()) << kernel.error().describe();
      const double slack = evaluation_detail::plane_bound_slack_m(seg.a.z, seg.b.z, bound.lo);
      EXPECT_LE(round_down(bound.lo - slack), kernel->min_clearance_m.lo()) << "case " << done;
      EXPECT_GE(round_up(bound.hi + slack), kernel->min_clearance_m.hi()) << "case " << done;
      // How often it decides the margin 0 where the node bound of pass 1 does not (printed only).
      double highest = -1e300, lowest = 1e300;
      for (std::size_t j = j0; j <= j1 + 1; ++j) {
        for (std::size_t i = i0; i <= i1 + 1; ++i) {
          highest = std::max(highest, f.node_elevation_m(i, j));
          lowest = std::min(lowest, f.node_elevation_m(i, j));
        }
      }
      const Interval z_low(std::min(seg.a.z, seg.b.z));
      const double node_lo = (z_low - Interval(highest)).lo(), node_hi = (z_low - Interval(lowest)).hi();
      decided_clear += kernel->min_clearance_m.lo() >= 0.0 ? 1 : 0;
      decided_short += kernel->min_clearance_m.hi() < 0.0 ? 1 : 0;
      if (node_lo < 0.0 && node_hi >= 0.0) {
        ++node_undecided;
        plane_clear += round_down(bound.lo - slack) >= 0.0 ? 1 : 0;
        plane_short += round_up(bound.hi + slack) < 0.0 ? 1 : 0;
      }
    }
  }
  std::printf("[ planes   ] %llu segments (%llu outside the grid), %llu terrains with inexact slopes; kernel: "
              "%llu clear of 0, %llu short; of %llu left undecided by the node bound, the plane bound "
              "decides %llu clear and %llu short\n",
              static_cast<unsigned long long>(done), static_cast<unsigned long long>(outside),
              static_cast<unsigned long long>(inexact_terrains), static_cast<unsigned long long>(decided_clear),
              static_cast<unsigned long long>(decided_short), static_cast<unsigned long long>(node_undecided),
              static_cast<unsigned long long>(plane_clear), static_cast<unsigned long long>(plane_short));
  EXPECT_GT(plane_clear, 0u);  // the property must not hold vacuously
  EXPECT_GT(plane_short, 0u);
  EXPECT_GT(inexact_terrains, 0u);
}

// Known answers: a leg inside one triangle gets the exact clearance (up to the rounding of a few
// operations), and a leg across a ridge is bounded by the extended planes.
TEST(SeabedPlaneBound, IsTightInsideOneTriangleAndBoundsARidgeFromBelow) {
  const FpEnvironmentGuard guard;
  // 3 x 2 nodes, spacing 100 m: a ridge at x = 100 (elevation -50) between -100 m valleys.
  auto field = HeightField::create(0.0, 0.0, 100.0, 100.0, 3, 2, {-100.0, -50.0, -100.0, -100.0, -50.0, -100.0});
  ASSERT_TRUE(field.has_value());
  const GridTables tables(*field);
  std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  // Inside cell 0's lower-right triangle (x > y): the surface there is -100 + 0.5 x; the leg from
  // (40, 10, -70) to (80, 20, -70) is lowest above x = 80, where the surface is -60: clearance -10.
  const Segment3 inside{{40.0, 10.0, -70.0}, {80.0, 20.0, -70.0}};
  ASSERT_TRUE(tables.cells(inside, i0, i1, j0, j1));
  const auto a = evaluation_detail::plane_clearance_bound(tables.view, field->exact_node_differences(), inside.a,
                                                          inside.b, i0, i1, j0, j1);
  EXPECT_NEAR(a.lo, -10.0, 1e-12);
  EXPECT_LE(a.lo, -10.0);
  // The upper bound is the clearance at the lower end point (here p; both are at -70): -100 + 20 = -80
  // under it, so 10 m.
  EXPECT_NEAR(a.hi, 10.0, 1e-12);
  EXPECT_GE(a.hi, 10.0);
  // Across the ridge at -45 m: the exact minimum is 5 m over x = 100; the extended planes of the
  // two cells reach -100 + 0.5 * 150 = -25 at the far ends, so the bound is -20 m (proven, loose).
  const Segment3 across{{50.0, 50.0, -45.0}, {150.0, 50.0, -45.0}};
  ASSERT_TRUE(tables.cells(across, i0, i1, j0, j1));
  const auto b = evaluation_detail::plane_clearance_bound(tables.view, field->exact_node_differences(), across.a,
                                                          across.b, i0, i1, j0, j1);
  EXPECT_NEAR(b.lo, -20.0, 1e-12);
  EXPECT_LE(b.lo, 5.0);
  EXPECT_GE(b.hi, 5.0);
}

// Known answer for a long diagonal leg (a box of 100 cells, so the strip path): a ridge along
// x = 500 m (elevation -50 - 10 |i - 5| at node column i, spacing 100 m) under a level leg at -40 m
// from (50, 50) to (950, 950). The planes of each column are evaluated where the leg enters and
// leaves the column, so the bound is the exact minimum, 10 m over the ridge; the box path would
// extrapolate column 4's plane to x = 950 m and give -35 m.
TEST(SeabedPlaneBound, CutsALongLegIntoStripsAndIsExactOverARidge) {
  const FpEnvironmentGuard guard;
  std::vector<double> z(11 * 11);
  for (std::size_t j = 0; j < 11; ++j) {
    for (std::size_t i = 0; i < 11; ++i) {
      z[j * 11 + i] = -50.0 - 10.0 * std::fabs(static_cast<double>(i) - 5.0);
    }
  }
  auto field = HeightField::create(0.0, 0.0, 100.0, 100.0, 11, 11, std::move(z));
  ASSERT_TRUE(field.has_value());
  const GridTables tables(*field);
  const Segment3 leg{{50.0, 50.0, -40.0}, {950.0, 950.0, -40.0}};
  std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  ASSERT_TRUE(tables.cells(leg, i0, i1, j0, j1));
  ASSERT_GT((i1 - i0 + 1) * (j1 - j0 + 1), 4u);
  const auto b = evaluation_detail::plane_clearance_bound(tables.view, field->exact_node_differences(), leg.a, leg.b,
                                                          i0, i1, j0, j1);
  EXPECT_LE(b.lo, 10.0);
  EXPECT_NEAR(b.lo, 10.0, 1e-9);
  // Upper bound: the clearance at the end point (50, 50), over -50 - 10 * 4.5 = -95 m: 55 m.
  EXPECT_GE(b.hi, 55.0);
  EXPECT_NEAR(b.hi, 55.0, 1e-9);
  const auto exact = vertical_clearance(guard, *field, leg);
  ASSERT_TRUE(exact.has_value());
  EXPECT_TRUE(exact->min_clearance_m.contains(10.0));
}

}  // namespace
}  // namespace auvplan
