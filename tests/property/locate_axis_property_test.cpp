// The evaluator finds a leg's cells on each axis from its end points' cells, looked up once per
// sample point from a hint (last_at_or_below, locate_axis_from_points). The oracle is a linear scan
// of the rules of docs/evaluator.md "Cell coverage": a leg running up the axis starts in the cell
// whose lower edge is at or below its start and ends in the cell whose lower edge is below its
// end; running down, the other way round; a leg level on the axis and lying exactly on an interior
// edge counts the cells on both sides. They must agree exactly (start, end, both_sides, inside)
// for end points on an edge, on the first or last edge, equal end points, and outside the grid.
#include <gtest/gtest.h>

#include <algorithm>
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

// Largest i with edges[i] <= v (or < v), -1 if none: by a scan from the first edge.
std::ptrdiff_t scan_last(const std::vector<double>& edges, double v, bool or_equal) {
  std::ptrdiff_t found = -1;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    if (edges[i] < v || (or_equal && edges[i] == v)) found = static_cast<std::ptrdiff_t>(i);
  }
  return found;
}

AxisCells oracle_cells(const std::vector<double>& edges, double pa, double qa) {
  AxisCells out;
  const double lo = std::min(pa, qa), hi = std::max(pa, qa);
  if (lo < edges.front() || hi > edges.back()) {
    out.inside = false;
    return out;
  }
  const auto cells = static_cast<std::ptrdiff_t>(edges.size()) - 1;
  if (qa > pa) {
    out.start = scan_last(edges, pa, true);
    out.end = scan_last(edges, qa, false);
  } else if (qa < pa) {
    out.start = scan_last(edges, pa, false);
    out.end = scan_last(edges, qa, true);
  } else {
    const std::ptrdiff_t i = std::min(scan_last(edges, pa, true), cells - 1);
    const bool interior_edge = i > 0 && edges[static_cast<std::size_t>(i)] == pa;
    out.start = out.end = interior_edge ? i - 1 : i;
    out.both_sides = interior_edge;
  }
  return out;
}

TEST(EvaluatorDetail, LocateFromPointCellsFollowsTheCellRules) {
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
    const AxisCells expected = oracle_cells(edges, pa, qa);
    // The hints: anywhere on the axis (the walk must find the cell from any start).
    const auto hint = [&] { return static_cast<std::ptrdiff_t>(rs.uniform_index(edges.size() + 2)) - 1; };
    const std::ptrdiff_t cell_p = evaluation_detail::last_at_or_below(edges, pa, hint());
    const std::ptrdiff_t cell_q = evaluation_detail::last_at_or_below(edges, qa, hint());
    ASSERT_EQ(cell_p, scan_last(edges, pa, true)) << "case " << n;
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
