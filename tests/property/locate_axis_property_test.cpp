// The evaluator finds a leg's cells on each axis from its end points' cells, looked up once per
// sample point (locate_axis_from_points); the per-leg locate_axis with its hint walk is the
// reference. They must agree exactly (start, end, both_sides, inside) for every pair of end
// points, in particular for end points lying exactly on an edge, on the first or last edge, equal
// end points, and end points outside the grid (docs/evaluator.md "Cell coverage").
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "auvplan/random/random_stream.hpp"
#include "evaluation/evaluator_detail.hpp"
#include "support/test_seed.hpp"

namespace auvplan {
namespace {

using evaluation_detail::AxisCells;

double draw_coordinate(RandomStream& rs, const std::vector<double>& edges) {
  const double first = edges.front();
  const double last = edges.back();
  const double span = last - first;
  switch (rs.uniform_index(5)) {
    case 0: return edges[rs.uniform_index(edges.size())];                    // exactly on an edge
    case 1: return rs.uniform(first - 0.1 * span, last + 0.1 * span);        // sometimes outside
    case 2: return std::nextafter(edges[rs.uniform_index(edges.size())], rs.uniform01() < 0.5 ? -INFINITY : INFINITY);
    default: return rs.uniform(first, last);
  }
}

TEST(EvaluatorDetail, LocateFromPointCellsEqualsLocateAxis) {
  RandomStream rs(auvplan::testing::test_seed("EvaluatorDetail.LocateFromPointCells"));
  const std::uint64_t cases = auvplan::testing::scaled_cases(200000);
  std::uint64_t on_edge = 0, equal_ends = 0, outside = 0;
  std::vector<double> edges;
  for (std::uint64_t n = 0; n < cases; ++n) {
    if (n % 1000 == 0) {  // a new axis every 1000 cases: 1 to 40 cells of uneven widths
      edges.clear();
      const std::size_t cells = 1 + rs.uniform_index(40);
      double e = rs.uniform(-1e6, 1e6);
      edges.push_back(e);
      for (std::size_t c = 0; c < cells; ++c) {
        e += rs.uniform01() < 0.1 ? std::ldexp(std::fabs(e) + 1.0, -50) : rs.uniform(1.0, 20000.0);
        edges.push_back(e);
      }
    }
    const double pa = draw_coordinate(rs, edges);
    const double qa = rs.uniform01() < 0.1 ? pa : draw_coordinate(rs, edges);
    std::ptrdiff_t hint = static_cast<std::ptrdiff_t>(rs.uniform_index(edges.size() + 2)) - 1;
    const AxisCells expected = evaluation_detail::locate_axis(edges, pa, qa, hint);
    const std::ptrdiff_t cell_p = evaluation_detail::last_at_or_below(edges, pa, 0);
    const std::ptrdiff_t cell_q = evaluation_detail::last_at_or_below(edges, qa, cell_p);
    const AxisCells got = evaluation_detail::locate_axis_from_points(edges, pa, qa, cell_p, cell_q);
    ASSERT_EQ(expected.inside, got.inside) << "case " << n << " pa " << pa << " qa " << qa;
    if (!expected.inside) {
      ++outside;
      continue;
    }
    ASSERT_EQ(expected.start, got.start) << "case " << n << " pa " << pa << " qa " << qa;
    ASSERT_EQ(expected.end, got.end) << "case " << n << " pa " << pa << " qa " << qa;
    ASSERT_EQ(expected.both_sides, got.both_sides) << "case " << n;
    on_edge += evaluation_detail::below_from_at_or_below(edges, pa, cell_p) != cell_p ? 1 : 0;
    equal_ends += pa == qa ? 1 : 0;
  }
  // The cases that matter were drawn.
  EXPECT_GT(on_edge, cases / 20);
  EXPECT_GT(equal_ends, cases / 20);
  EXPECT_GT(outside, cases / 50);
}

}  // namespace
}  // namespace auvplan
