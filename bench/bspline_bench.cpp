// Cost of the rigorous B-spline machinery beside a plain-double twin of the same computation, in
// the same run (docs/numerics-bspline.md lists the ratios):
//   - Bezier extraction of every span of the default route (10 control points, 7 spans; C, C', C''),
//   - span enclosures at subdivision depth k (2^k boxes per span, all 7 spans),
//   - point evaluation (de Boor),
//   - length enclosure at depth k.
// The plain twin does the same blossom / de Casteljau arithmetic in doubles without rounding
// control; its boxes are not enclosures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "auvplan/geometry/bspline_enclosure.hpp"

namespace auvplan {
namespace {

CubicBSpline bench_route() {
  // A Map-1-sized route at UTM-like offsets (metres).
  const Vec3 s{500000.0, 1000000.0, -50.0};
  const Vec3 e{820000.0, 1290000.0, -300.0};
  const std::vector<Vec3> free{{560000.0, 1010000.0, -900.0},
                               {640000.0, 1150000.0, -1500.0},
                               {720000.0, 1120000.0, -700.0},
                               {790000.0, 1240000.0, -400.0}};
  return route_spline(s, free, e).value();
}

// ---- plain-double twin ---------------------------------------------------------------------------

template <std::size_t Degree>
struct PlainBezier {
  double u_lo = 0.0;
  double u_hi = 0.0;
  std::array<Vec3, Degree + 1> control{};
};

struct PlainBox {
  Vec3 lo;
  Vec3 hi;
};

template <std::size_t Q>
Vec3 plain_blossom(const std::vector<double>& u, std::size_t s, std::array<Vec3, Q + 1> d,
                   const std::array<double, Q>& x) {
  for (std::size_t r = 1; r <= Q; ++r) {
    for (std::size_t j = Q; j >= r; --j) {
      const double a = u[s - Q + j];
      const double alpha = (x[r - 1] - a) / (u[s + 1 + j - r] - a);
      d[j] = d[j - 1] + alpha * (d[j] - d[j - 1]);
    }
  }
  return d[Q];
}

template <std::size_t Q>
PlainBezier<Q> plain_extract(const std::vector<double>& u, std::size_t s, const std::array<Vec3, Q + 1>& d,
                             double a, double b) {
  PlainBezier<Q> piece{a, b, {}};
  for (std::size_t k = 0; k <= Q; ++k) {
    std::array<double, Q> args{};
    for (std::size_t r = 0; r < Q; ++r) args[r] = r < Q - k ? a : b;
    piece.control[k] = plain_blossom<Q>(u, s, d, args);
  }
  return piece;
}

struct PlainSpan {
  PlainBezier<3> curve;
  PlainBezier<2> first;
  PlainBezier<1> second;
};

PlainSpan plain_span(const CubicBSpline& spline, std::size_t span) {
  const auto& p = spline.control_points();
  const auto& u = spline.knots();
  const std::size_t s = spline.span_knot_index(span);
  std::array<Vec3, 4> c{};
  std::array<Vec3, 3> q{};
  std::array<Vec3, 2> r{};
  for (std::size_t j = 0; j <= 3; ++j) c[j] = p[s - 3 + j];
  for (std::size_t j = 0; j <= 2; ++j) q[j] = (3.0 / (u[s + 1 + j] - u[s - 2 + j])) * (p[s - 2 + j] - p[s - 3 + j]);
  for (std::size_t j = 0; j <= 1; ++j) r[j] = (2.0 / (u[s + 1 + j] - u[s - 1 + j])) * (q[j + 1] - q[j]);
  const double a = spline.span_u_lo(span);
  const double b = spline.span_u_hi(span);
  return {plain_extract<3>(u, s, c, a, b), plain_extract<2>(u, s, q, a, b), plain_extract<1>(u, s, r, a, b)};
}

PlainBox plain_hull(const PlainBezier<3>& piece) {
  PlainBox box{piece.control[0], piece.control[0]};
  for (const Vec3& v : piece.control) {
    box.lo = {std::min(box.lo.x, v.x), std::min(box.lo.y, v.y), std::min(box.lo.z, v.z)};
    box.hi = {std::max(box.hi.x, v.x), std::max(box.hi.y, v.y), std::max(box.hi.z, v.z)};
  }
  return box;
}

std::pair<PlainBezier<3>, PlainBezier<3>> plain_split_midpoint(const PlainBezier<3>& piece) {
  const double middle = piece.u_lo + 0.5 * (piece.u_hi - piece.u_lo);
  const double t = (middle - piece.u_lo) / (piece.u_hi - piece.u_lo);
  std::array<Vec3, 4> level = piece.control;
  PlainBezier<3> left{piece.u_lo, middle, {}};
  PlainBezier<3> right{middle, piece.u_hi, {}};
  left.control[0] = level[0];
  right.control[3] = level[3];
  for (std::size_t r = 1; r <= 3; ++r) {
    for (std::size_t j = 0; j + r <= 3; ++j) level[j] = (1.0 - t) * level[j] + t * level[j + 1];
    left.control[r] = level[0];
    right.control[3 - r] = level[3 - r];
  }
  return {left, right};
}

std::vector<PlainBezier<3>> plain_subdivide(const PlainBezier<3>& piece, unsigned depth) {
  std::vector<PlainBezier<3>> current{piece};
  current.reserve(std::size_t{1} << depth);
  std::vector<PlainBezier<3>> next;
  next.reserve(std::size_t{1} << depth);
  for (unsigned level = 0; level < depth; ++level) {
    next.clear();
    for (const auto& p : current) {
      const auto halves = plain_split_midpoint(p);
      next.push_back(halves.first);
      next.push_back(halves.second);
    }
    current.swap(next);
  }
  return current;
}

double plain_length_upper(const PlainBezier<3>& piece) {
  return norm(piece.control[1] - piece.control[0]) + norm(piece.control[2] - piece.control[1]) +
         norm(piece.control[3] - piece.control[2]);
}

// ---- benchmarks ----------------------------------------------------------------------------------

void BM_SpanBezier_Rigorous(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  const FpEnvironmentGuard guard;
  for (auto _ : state) {
    for (std::size_t span = 0; span < spline.span_count(); ++span) {
      benchmark::DoNotOptimize(span_bezier(guard, spline, span));
    }
  }
  state.counters["spans"] = static_cast<double>(spline.span_count());
}
BENCHMARK(BM_SpanBezier_Rigorous);

void BM_SpanBezier_Plain(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  for (auto _ : state) {
    for (std::size_t span = 0; span < spline.span_count(); ++span) {
      benchmark::DoNotOptimize(plain_span(spline, span));
    }
  }
}
BENCHMARK(BM_SpanBezier_Plain);

void BM_SpanEnclosures_Rigorous(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  const auto depth = static_cast<unsigned>(state.range(0));
  const FpEnvironmentGuard guard;
  for (auto _ : state) {
    for (std::size_t span = 0; span < spline.span_count(); ++span) {
      benchmark::DoNotOptimize(span_enclosures(guard, spline, span, depth));
    }
  }
  state.counters["boxes"] = static_cast<double>(spline.span_count() << depth);
}
BENCHMARK(BM_SpanEnclosures_Rigorous)->DenseRange(0, 6, 1);

void BM_SpanEnclosures_Plain(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  const auto depth = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    for (std::size_t span = 0; span < spline.span_count(); ++span) {
      const auto pieces = plain_subdivide(plain_span(spline, span).curve, depth);
      std::vector<PlainBox> boxes;
      boxes.reserve(pieces.size());
      for (const auto& p : pieces) boxes.push_back(plain_hull(p));
      benchmark::DoNotOptimize(boxes.data());
    }
  }
  state.counters["boxes"] = static_cast<double>(spline.span_count() << depth);
}
BENCHMARK(BM_SpanEnclosures_Plain)->DenseRange(0, 6, 1);

void BM_PointEvaluation_Rigorous(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  const FpEnvironmentGuard guard;
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluate_enclosure(guard, spline, u));
    u += 0.0123;
    if (u > 1.0) u -= 1.0;
  }
}
BENCHMARK(BM_PointEvaluation_Rigorous);

void BM_PointEvaluation_Plain(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluate_plain(spline, u));
    u += 0.0123;
    if (u > 1.0) u -= 1.0;
  }
}
BENCHMARK(BM_PointEvaluation_Plain);

void BM_LengthEnclosure_Rigorous(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  const auto depth = static_cast<unsigned>(state.range(0));
  const FpEnvironmentGuard guard;
  for (auto _ : state) benchmark::DoNotOptimize(curve_length_enclosure(guard, spline, depth));
}
BENCHMARK(BM_LengthEnclosure_Rigorous)->Arg(0)->Arg(4)->Arg(6);

void BM_LengthEnclosure_Plain(benchmark::State& state) {
  const CubicBSpline spline = bench_route();
  const auto depth = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    double lower = 0.0;
    double upper = 0.0;
    for (std::size_t span = 0; span < spline.span_count(); ++span) {
      for (const auto& p : plain_subdivide(plain_span(spline, span).curve, depth)) {
        lower += norm(p.control[3] - p.control[0]);
        upper += plain_length_upper(p);
      }
    }
    benchmark::DoNotOptimize(lower);
    benchmark::DoNotOptimize(upper);
  }
}
BENCHMARK(BM_LengthEnclosure_Plain)->Arg(0)->Arg(4)->Arg(6);

}  // namespace
}  // namespace auvplan

BENCHMARK_MAIN();
