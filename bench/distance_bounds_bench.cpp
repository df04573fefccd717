// The rigorous segment-ball bound beside a plain-double version of the same computation (same
// formula: differences, dot products, cross product, one sqrt; no rounding control, no error
// bound), over the same few thousand random cases in the same run; also the interval path alone,
// the own-guard overload, and the polyline batch entry point against its plain twin.
// Target (docs/performance-kernel-numerics.md): rigorous segment-ball at most 3x the plain one.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/random/random_stream.hpp"
#include "ratio_reporter.hpp"

namespace {

using auvplan::Ball;
using auvplan::Interval;
using auvplan::Segment3;
using auvplan::Vec3;

struct Case {
  Segment3 s;
  Ball ball;
};

// Legs of a route in a UTM-sized local frame (~4.7 km legs, docs/design/algorithms.md#sec-6) and hazards
// of radius 5 km scattered over a 60 km box: nearest points before, inside and after the legs.
std::vector<Case> make_cases(std::size_t n) {
  auvplan::RandomStream rs(20261213);
  std::vector<Case> cases(n);
  const Vec3 origin{5.5e5, 4.2e6, -1500.0};
  for (auto& c : cases) {
    const Vec3 a = origin + Vec3{rs.uniform(-3e4, 3e4), rs.uniform(-3e4, 3e4), rs.uniform(-1e3, 1e3)};
    const Vec3 b = a + Vec3{rs.uniform(-4e3, 4e3), rs.uniform(-4e3, 4e3), rs.uniform(-200, 200)};
    const Vec3 o = origin + Vec3{rs.uniform(-3e4, 3e4), rs.uniform(-3e4, 3e4), rs.uniform(-1e3, 1e3)};
    c = {{a, b}, {o, 5e3}};
  }
  return cases;
}

// The plain-double twin of segment_ball_distance_range: the same formula without any guarantee.
inline Interval plain_segment_ball(const Segment3& s, const Ball& ball) {
  const Vec3 d = s.b - s.a;
  const Vec3 e = ball.centre - s.a;
  const double along = auvplan::dot(d, e);
  const double dd = auvplan::dot(d, d);
  double rho = 0.0;
  if (along <= 0.0 || dd == 0.0) {
    rho = std::sqrt(auvplan::dot(e, e));
  } else if (along >= dd) {
    const Vec3 f = ball.centre - s.b;
    rho = std::sqrt(auvplan::dot(f, f));
  } else {
    const Vec3 c = auvplan::cross(d, e);
    rho = std::sqrt(auvplan::dot(c, c) / dd);
  }
  const double nearest = rho - ball.radius_m;
  return {nearest > 0.0 ? nearest : 0.0, rho + ball.radius_m};
}

// The same, kept out of line: separates the cost of the call boundary (the kernel's entry points are
// out-of-line calls into auvplan::geometry) from the cost of rigour.
[[gnu::noinline]] Interval plain_segment_ball_out_of_line(const Segment3& s, const Ball& ball) {
  return plain_segment_ball(s, ball);
}

const std::vector<Case>& cases() {
  static const std::vector<Case> c = make_cases(4096);
  return c;
}

void SegmentBall_plain(benchmark::State& state) {
  const auto& cs = cases();
  for (auto _ : state) {
    for (const Case& c : cs) benchmark::DoNotOptimize(plain_segment_ball(c.s, c.ball));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(cs.size())));
}

void SegmentBall_plain_out_of_line(benchmark::State& state) {
  const auto& cs = cases();
  for (auto _ : state) {
    for (const Case& c : cs) benchmark::DoNotOptimize(plain_segment_ball_out_of_line(c.s, c.ball));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(cs.size())));
}

void SegmentBall_rigorous_one_guard(benchmark::State& state) {
  const auto& cs = cases();
  const auvplan::FpEnvironmentGuard guard;
  for (auto _ : state) {
    for (const Case& c : cs) benchmark::DoNotOptimize(auvplan::segment_ball_distance_range(guard, c.s, c.ball));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(cs.size())));
}

void SegmentBall_rigorous_own_guard_per_call(benchmark::State& state) {
  const auto& cs = cases();
  for (auto _ : state) {
    for (const Case& c : cs) benchmark::DoNotOptimize(auvplan::segment_ball_distance_range(c.s, c.ball));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(cs.size())));
}

void SegmentBall_interval_path_only(benchmark::State& state) {
  const auto& cs = cases();
  const auvplan::FpEnvironmentGuard guard;
  for (auto _ : state) {
    for (const Case& c : cs) {
      benchmark::DoNotOptimize(auvplan::point_segment_distance_interval_path(guard, c.ball.centre, c.s));
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(cs.size())));
}

// A route of 100 legs against 10 hazards (the evaluator's inner loop): batch entry point.
struct Route {
  std::vector<Vec3> vertices;
  std::vector<Ball> balls;
};
const Route& route() {
  static const Route r = [] {
    Route out;
    const auto& cs = cases();
    out.vertices.push_back(cs[0].s.a);
    auvplan::RandomStream rs(7);
    for (int i = 0; i < 100; ++i) {
      out.vertices.push_back(out.vertices.back() + Vec3{rs.uniform(-1e3, 4e3), rs.uniform(-1e3, 4e3), rs.uniform(-50, 50)});
    }
    for (int i = 0; i < 10; ++i) out.balls.push_back(cs[static_cast<std::size_t>(i)].ball);
    return out;
  }();
  return r;
}

void PolylineBalls_plain(benchmark::State& state) {
  const Route& r = route();
  for (auto _ : state) {
    for (const Ball& ball : r.balls) {
      double lo = INFINITY, hi = INFINITY;
      for (std::size_t i = 0; i + 1 < r.vertices.size(); ++i) {
        const Interval leg = plain_segment_ball({r.vertices[i], r.vertices[i + 1]}, ball);
        lo = std::fmin(lo, leg.lo());
        hi = std::fmin(hi, leg.hi());
      }
      benchmark::DoNotOptimize(lo);
      benchmark::DoNotOptimize(hi);
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(r.balls.size() * (r.vertices.size() - 1))));
}

void PolylineBalls_rigorous_batch(benchmark::State& state) {
  const Route& r = route();
  std::vector<Interval> out(r.balls.size());
  for (auto _ : state) {
    const auvplan::FpEnvironmentGuard guard;  // one guard per route evaluation
    auvplan::polyline_balls_distance_ranges(guard, r.vertices, r.balls, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(r.balls.size() * (r.vertices.size() - 1))));
}

}  // namespace

BENCHMARK(SegmentBall_plain)->Name("SegmentBall/plain");
BENCHMARK(SegmentBall_plain_out_of_line)->Name("SegmentBall/plain_out_of_line");
BENCHMARK(SegmentBall_rigorous_one_guard)->Name("SegmentBall/rigorous_one_guard");
BENCHMARK(SegmentBall_rigorous_own_guard_per_call)->Name("SegmentBall/rigorous_own_guard_per_call");
BENCHMARK(SegmentBall_interval_path_only)->Name("SegmentBall/interval_path_only");
BENCHMARK(PolylineBalls_plain)->Name("PolylineBalls/plain");
BENCHMARK(PolylineBalls_rigorous_batch)->Name("PolylineBalls/rigorous_batch");

AUVPLAN_BENCHMARK_MAIN_WITH_RATIOS()
