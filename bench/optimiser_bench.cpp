// Optimiser framework costs (docs/optimiser.md): bookkeeping per evaluation with a trivial objective (beside
// the bare cost of the same evaluations, in the same run), and the 1- vs 2-thread speed-up with an
// objective of about 10 us of CPU work. Every measured iteration is a whole optimise() call (SBOA,
// N = 30, archive 7, mutation on, block size 3, D = 12 like the path problem).
//
//   ./build/bench/bench_optimiser_bench --benchmark_min_time=0.5
//
// Counters: cpu_ns_per_eval = process CPU time (all threads) per evaluation; wall_ns_per_eval =
// wall time per evaluation. On a shared machine the wall time includes waiting for a core; the CPU
// time is the work done.
#include <benchmark/benchmark.h>

#include <time.h>

#include <chrono>
#include <vector>

#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/sboa_strategy.hpp"
#include "support/optimiser_test_problems.hpp"

namespace {

using auvplan::optimise::OptimiserOptions;

double cpu_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Rounds of the cost loop for about 10 us of thread CPU time per evaluation (calibrated once).
std::size_t rounds_for_10us() {
  static const std::size_t rounds = [] {
    const auvplan::testing::CostlyProblem probe(12, 20000);
    auto ws = probe.make_workspace();
    const std::vector<double> x(12, 0.3);
    const double start = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    for (int i = 0; i < 300; ++i) benchmark::DoNotOptimize(probe.evaluate(x, *ws));
    const double us = (cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - start) * 1e6 / 300.0;
    return static_cast<std::size_t>(20000.0 * 10.0 / us);
  }();
  return rounds;
}

void run_plan(benchmark::State& state, std::size_t work, std::size_t threads, std::size_t iterations) {
  const auvplan::testing::CostlyProblem problem(12, work);
  OptimiserOptions options;
  options.seed = 7;
  options.population_size = 30;
  options.budget.max_iterations = iterations;
  options.threads = threads;
  options.mutation.block_size = 3;
  options.record_history = false;
  double evaluations = 0.0;
  double cpu = 0.0;
  double wall = 0.0;
  for (auto _ : state) {
    auvplan::optimise::SboaStrategy sboa;
    const double cpu0 = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
    const auto wall0 = std::chrono::steady_clock::now();
    auto result = auvplan::optimise::optimise(problem, sboa, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    cpu += cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - cpu0;
    if (!result) {
      state.SkipWithError(result.error().describe().c_str());
      return;
    }
    evaluations += static_cast<double>(result->evaluations);
    benchmark::DoNotOptimize(result->archive.data());
  }
  state.counters["evaluations_per_run"] = evaluations / static_cast<double>(state.iterations());
  state.counters["cpu_ns_per_eval"] = cpu * 1e9 / evaluations;
  state.counters["wall_ns_per_eval"] = wall * 1e9 / evaluations;
}

// Bookkeeping: the objective costs ~20-30 ns, so the time is the framework's (candidate
// generation, first fronts, archive with truncation, acceptance, mutation, dispatch).
void BM_FrameworkTrivialObjective(benchmark::State& state) {
  run_plan(state, 0, 1, static_cast<std::size_t>(state.range(0)));
}
BENCHMARK(BM_FrameworkTrivialObjective)->Arg(600)->Unit(benchmark::kMillisecond);

// Baseline in the same run: the bare cost of one trivial evaluation, nothing else.
void BM_BareTrivialEvaluation(benchmark::State& state) {
  const auvplan::testing::CostlyProblem problem(12, 0);
  auto ws = problem.make_workspace();
  std::vector<double> x(12, 0.25);
  auvplan::RandomStream rng(1);
  for (auto _ : state) {
    for (double& v : x) v = rng.uniform01();
    benchmark::DoNotOptimize(problem.evaluate(x, *ws));
  }
}
BENCHMARK(BM_BareTrivialEvaluation);

// The ~10 us objective alone (the cost the framework's overhead is compared with).
void BM_Single10usEvaluation(benchmark::State& state) {
  const auvplan::testing::CostlyProblem problem(12, rounds_for_10us());
  auto ws = problem.make_workspace();
  const std::vector<double> x(12, 0.3);
  for (auto _ : state) benchmark::DoNotOptimize(problem.evaluate(x, *ws));
}
BENCHMARK(BM_Single10usEvaluation)->Unit(benchmark::kMicrosecond);

// ~10 us objective, 100 iterations (~6300 evaluations): 1 vs 2 threads; the speed-up is the ratio
// of the two wall times (real time).
void BM_Plan10usObjective(benchmark::State& state) {
  run_plan(state, rounds_for_10us(), static_cast<std::size_t>(state.range(0)), 100);
}
BENCHMARK(BM_Plan10usObjective)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
