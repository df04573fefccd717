// Interval +, *, /, sqrt, sin, cos, atan2 beside the same plain double operation, over the same
// arrays of 4096 operands in the same run. The Interval operators are inline: they run here with
// this program's flags, under one FpEnvironmentGuard (their documented requirement).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/interval_math.hpp"
#include "auvplan/random/random_stream.hpp"
#include "ratio_reporter.hpp"

namespace {

using auvplan::Interval;

constexpr std::size_t kN = 4096;

struct Operands {
  std::vector<double> x, y;        // plain operands
  std::vector<Interval> ix, iy;    // narrow intervals around them (relative width 1e-9)
};

const Operands& operands() {
  static const Operands ops = [] {
    Operands o;
    auvplan::RandomStream rs(42);
    for (std::size_t i = 0; i < kN; ++i) {
      const double x = rs.uniform(0.5, 1e4);  // positive: valid for sqrt and division
      const double y = rs.uniform(0.5, 1e4);
      o.x.push_back(x);
      o.y.push_back(y);
      o.ix.emplace_back(x, x * (1.0 + 1e-9));
      o.iy.emplace_back(y, y * (1.0 + 1e-9));
    }
    return o;
  }();
  return ops;
}

template <class F>
void plain_binary(benchmark::State& state, F f) {
  const Operands& o = operands();
  std::vector<double> out(kN);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = f(o.x[i], o.y[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(kN)));
}

template <class F>
void interval_binary(benchmark::State& state, F f) {
  const Operands& o = operands();
  std::vector<Interval> out(kN);
  const auvplan::FpEnvironmentGuard guard;
  for (auto _ : state) {
    for (std::size_t i = 0; i < kN; ++i) out[i] = f(o.ix[i], o.iy[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * static_cast<std::int64_t>(kN)));
}

}  // namespace

#define AUVPLAN_PAIR(group, plain_expr, interval_expr)                                                      \
  BENCHMARK_CAPTURE(plain_binary, group, [](double a, double b) { return plain_expr; })->Name(#group "/plain"); \
  BENCHMARK_CAPTURE(interval_binary, group, [](const Interval& a, [[maybe_unused]] const Interval& b) { return interval_expr; })  \
      ->Name(#group "/interval");

AUVPLAN_PAIR(Add, a + b, a + b)
AUVPLAN_PAIR(Mul, a * b, a * b)
AUVPLAN_PAIR(Div, a / b, a / b)
AUVPLAN_PAIR(Sqrt, std::sqrt(a) + 0.0 * b, auvplan::sqrt_of_nonnegative_part(a).value)
AUVPLAN_PAIR(Sin, std::sin(a) + 0.0 * b, auvplan::sin(a))
AUVPLAN_PAIR(Cos, std::cos(a) + 0.0 * b, auvplan::cos(a))
AUVPLAN_PAIR(Atan2, std::atan2(a, b), auvplan::atan2(a, b))

AUVPLAN_BENCHMARK_MAIN_WITH_RATIOS()
