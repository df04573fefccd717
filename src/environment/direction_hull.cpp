#include "direction_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace auvplan::detail {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

void DirectionHull::add(double lo_rad, double hi_rad) {
  const double width = hi_rad - lo_rad;
  if (!(width < kTwoPi)) {
    full_ = true;
    return;
  }
  double start = std::fmod(lo_rad, kTwoPi);
  if (start < 0.0) start += kTwoPi;
  if (start >= kTwoPi) start = 0.0;
  arcs_.push_back({start, std::max(0.0, width)});
}

Interval DirectionHull::hull() const {
  const double pi = std::numbers::pi;
  if (full_) return {-pi, pi};
  if (arcs_.empty()) return {0.0, 0.0};
  // Fast path: unwrap every arc's centre to within pi of the first arc's centre; if the span of the
  // unwrapped arcs is below pi, its complement is a gap wider than pi, hence the largest gap, and
  // the span is the hull.
  {
    const double ref = arcs_.front().start + 0.5 * arcs_.front().width;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (const Arc& a : arcs_) {
      double c = a.start + 0.5 * a.width;
      c -= kTwoPi * std::round((c - ref) / kTwoPi);
      lo = std::min(lo, c - 0.5 * a.width);
      hi = std::max(hi, c + 0.5 * a.width);
    }
    if (hi - lo < pi) {
      // Shift so that lo lies in (-pi, pi].
      const double shift = kTwoPi * std::ceil((lo - pi) / kTwoPi);
      lo -= shift;
      hi -= shift;
      // Outward by more than the rounding of the centre, unwrapping and shift operations.
      const double pad = 16.0 * kTwoPi * 0x1p-52;
      return {lo - pad, hi + pad};
    }
  }
  // Replicate every arc at -2pi, 0, +2pi on the line, merge, and find the largest uncovered gap
  // whose start lies in [0, 2 pi): the hull is the complement of that gap.
  std::vector<std::pair<double, double>> spans;
  spans.reserve(arcs_.size() * 3);
  for (const Arc& a : arcs_) {
    for (double shift : {-kTwoPi, 0.0, kTwoPi}) spans.emplace_back(a.start + shift, a.start + shift + a.width);
  }
  std::sort(spans.begin(), spans.end());
  double best_gap = -1.0;
  double gap_start = 0.0;
  double gap_end = 0.0;
  double covered_to = spans.front().second;
  for (std::size_t i = 1; i < spans.size(); ++i) {
    if (spans[i].first > covered_to) {
      const double gap = spans[i].first - covered_to;
      if (covered_to >= 0.0 && covered_to < kTwoPi && gap > best_gap) {
        best_gap = gap;
        gap_start = covered_to;
        gap_end = spans[i].first;
      }
    }
    covered_to = std::max(covered_to, spans[i].second);
  }
  if (best_gap <= 0.0) return {-pi, pi};
  double lo = gap_end;
  double hi = gap_start + kTwoPi;
  // Shift so that lo lies in (-pi, pi].
  while (lo > pi) {
    lo -= kTwoPi;
    hi -= kTwoPi;
  }
  while (lo <= -pi) {
    lo += kTwoPi;
    hi += kTwoPi;
  }
  // Outward by a few ulps of 2 pi: the shifts above are rounded operations.
  const double pad = 8.0 * kTwoPi * 0x1p-52;
  lo -= pad;
  hi += pad;
  if (hi - lo >= kTwoPi) return {-pi, pi};
  return {lo, hi};
}

}  // namespace auvplan::detail
