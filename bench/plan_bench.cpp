// Whole-plan and scaling benchmarks (issues 4 and 6, docs/performance.md).
//
//   cmake --build build -j2 --target bench_plan_bench
//   ./build/bench/bench_plan_bench                        # everything (~1-2 min on an idle machine)
//   ./build/bench/bench_plan_bench --benchmark_filter=Plan
//
// Plans: a full 30 x 600 IMOSBOA plan on the built-in Map 1 (the optimise() call of plan_routes_in,
// same options) at 1 and 2 threads; the same plan with a timer around every evaluation (bookkeeping
// = wall time outside evaluate()); the same run on a trivial problem of the same dimension and
// bounds (pure framework cost); a plan on the real Paria scenario. Scaling: one rigorous evaluation
// against the bathymetry size (40^2 .. 2000^2 nodes over the same 444 km region), the number of
// hazards (0 .. 100), the number of route samples (25 .. 400) and the evaluation threads (1, 2).
// The ratios (speed-up, bookkeeping share, per-cell and per-hazard costs) are printed after the
// table, from the same run.
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/planning/planner.hpp"
#include "auvplan/optimise/sboa_strategy.hpp"
#include "peer_support.hpp"
#include "support/synthetic_environment.hpp"

namespace {

using namespace auvplan;

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

[[noreturn]] void die(const Error& e) {
  std::fprintf(stderr, "%s\n", e.describe().c_str());
  std::abort();
}

bench::BenchProblemSetup& setup(const std::string& name) {
  static std::map<std::string, bench::BenchProblemSetup*> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return *it->second;
  auto s = bench::make_setup(name);
  if (!s) die(s.error());
  auto* p = new bench::BenchProblemSetup(std::move(*s));
  cache[name] = p;
  return *p;
}

optimise::OptimiserOptions plan_options(std::size_t threads, std::size_t iterations) {
  optimise::OptimiserOptions o;
  o.seed = 7;
  o.population_size = 30;
  o.budget.max_iterations = iterations;
  o.threads = threads;
  o.mutation.block_size = 3;  // as plan_routes_in
  o.record_history = false;
  return o;
}

// A problem with PathProblem's dimension and bounds whose evaluation is a few nanoseconds: a
// ZDT1-like trade-off on the normalised coordinates, so that the archive keeps changing as in a
// real plan. The time of a run on it is the framework's own cost (bookkeeping).
class TrivialProblem final : public optimise::Problem {
 public:
  explicit TrivialProblem(const optimise::Problem& like)
      : lower_(like.lower_bounds().begin(), like.lower_bounds().end()),
        upper_(like.upper_bounds().begin(), like.upper_bounds().end()) {}
  [[nodiscard]] std::size_t dimension() const noexcept override { return lower_.size(); }
  [[nodiscard]] std::size_t objective_count() const noexcept override { return 2; }
  [[nodiscard]] std::span<const double> lower_bounds() const noexcept override { return lower_; }
  [[nodiscard]] std::span<const double> upper_bounds() const noexcept override { return upper_; }
  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> x,
                                                             optimise::EvaluationWorkspace&) const override {
    double f1 = (x[0] - lower_[0]) / (upper_[0] - lower_[0]);
    double g = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) g += (x[i] - lower_[i]) / (upper_[i] - lower_[i]);
    g = 1.0 + 9.0 * g / static_cast<double>(x.size() - 1);
    const double f2 = g * (1.0 - std::sqrt(f1 / g));
    optimise::IntervalFitness f;
    f.set_objectives({Interval(f1, f1 + 0.01), Interval(f2, f2 + 0.01)});
    f.smoothness = g;
    return f;
  }
  [[nodiscard]] std::vector<double> hypervolume_reference() const override { return {1.1, 11.0}; }

 private:
  std::vector<double> lower_, upper_;
};

void report_run(benchmark::State& state, double wall, double cpu, double evaluations, double inside) {
  const double n = static_cast<double>(state.iterations());
  state.counters["wall_s"] = wall / n;
  state.counters["cpu_s"] = cpu / n;
  state.counters["evaluations"] = evaluations / n;
  if (inside > 0.0) state.counters["bookkeeping_share"] = (wall - inside) / wall;
}

void run_plan(benchmark::State& state, const optimise::Problem& inner, std::size_t threads, std::size_t iterations,
              bool timed) {
  const bench::CountingProblem problem(inner, timed);
  const auto options = plan_options(threads, iterations);
  double wall = 0.0, cpu = 0.0, evaluations = 0.0, inside = 0.0;
  for (auto _ : state) {
    problem.reset();
    optimise::SboaStrategy sboa;
    const double c0 = process_cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    auto result = optimise::optimise(problem, sboa, options);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += process_cpu_s() - c0;
    if (!result) {
      state.SkipWithError(result.error().describe().c_str());
      return;
    }
    evaluations += static_cast<double>(result->evaluations);
    inside += problem.inside_s();
    benchmark::DoNotOptimize(result->archive.data());
  }
  report_run(state, wall, cpu, evaluations, timed ? inside : 0.0);
}

// Full 30 x 600 IMOSBOA plan on Map 1; Arg = threads.
void BM_PlanMap1(benchmark::State& state) {
  run_plan(state, *setup("map1").problem, static_cast<std::size_t>(state.range(0)), 600, false);
}
BENCHMARK(BM_PlanMap1)->Arg(1)->Arg(2)->Iterations(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// The same 1-thread plan with a timer around each evaluation: bookkeeping_share = outside / total.
void BM_PlanMap1Timed(benchmark::State& state) { run_plan(state, *setup("map1").problem, 1, 600, true); }
BENCHMARK(BM_PlanMap1Timed)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);

// The same plan shape on a trivial problem of the same dimension: the framework alone.
void BM_PlanTrivialProblem(benchmark::State& state) {
  const TrivialProblem trivial(*setup("map1").problem);
  run_plan(state, trivial, 1, 600, false);
}
BENCHMARK(BM_PlanTrivialProblem)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

// The real Paria scenario (CMEMS currents, GEBCO seabed): 30 x 600 at 1 thread.
void BM_PlanParia(benchmark::State& state) {
  if (!std::filesystem::is_directory(AUVPLAN_SHARED_DATA_DIR)) {
    state.SkipWithError("shared data folder absent (AUVPLAN_SHARED_DATA_DIR)");
    return;
  }
  run_plan(state, *setup("paria").problem, static_cast<std::size_t>(state.range(0)), 600, false);
}
BENCHMARK(BM_PlanParia)->Arg(1)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);

// The whole library plan (plan_routes_in: optimise, re-evaluate the archive, certify every archived
// route, choose) on Map 1 at one thread, once with the certificates and once without, paired in
// each iteration (the same seed and inputs): certification_share = the certificates' share of the
// certified plan (docs/cli.md, "Choosing the route").
void BM_PlanRoutesMap1CertificationShare(benchmark::State& state) {
  auto scenario = builtin_scenario("paper-map1");
  if (!scenario) die(scenario.error());
  auto built = build_environment(*scenario);
  if (!built) die(built.error());
  const auto environment = std::make_shared<const Environment>(std::move(*built));
  PlanRequest request;
  request.optimiser.seed = 7;
  request.optimiser.threads = 1;
  request.optimiser.record_history = false;
  double with = 0.0, without = 0.0, routes = 0.0;
  for (auto _ : state) {
    for (const bool certify : {true, false}) {
      request.certify = certify;
      const double c0 = process_cpu_s();
      auto plan = plan_routes_in(*scenario, environment, request);
      const double cpu = process_cpu_s() - c0;
      if (!plan) die(plan.error());
      (certify ? with : without) += cpu;
      if (certify) routes += static_cast<double>(plan->routes.size());
      benchmark::DoNotOptimize(plan->routes.data());
    }
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["plan_cpu_s"] = with / n;
  state.counters["uncertified_plan_cpu_s"] = without / n;
  state.counters["archived_routes"] = routes / n;
  state.counters["certification_share"] = (with - without) / with;
}
BENCHMARK(BM_PlanRoutesMap1CertificationShare)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

// ---- scaling of one evaluation ----

struct EvalFixture {
  std::shared_ptr<const Environment> env;
  std::shared_ptr<const Evaluator> evaluator;
  std::vector<std::vector<double>> decisions;
  double seabed_cells_crossed = 0.0;  // mean over the decisions, from the sampled polyline
};

// Routes along the straight line S -> E with +-50 km lateral noise and depths spread over the upper
// 80 % of the depth range (some legs near the seabed, where the exact clearance walk runs).
void make_decisions(EvalFixture& f) {
  const Environment& env = *f.env;
  const auto& route = f.evaluator->route();
  RandomStream rs(2026);
  auto ws = f.evaluator->make_workspace();
  double cells = 0.0;
  for (int n = 0; n < 64; ++n) {
    std::vector<Vec3> free(route.free_point_count());
    for (std::size_t i = 0; i < free.size(); ++i) {
      const double t = (static_cast<double>(i) + 1.0) / (static_cast<double>(free.size()) + 1.0);
      const RegionBox& r = env.region;
      free[i] = {std::clamp(env.start.x + t * (env.end.x - env.start.x) + rs.uniform(-50e3, 50e3), r.min_x_m, r.max_x_m),
                 std::clamp(env.start.y + t * (env.end.y - env.start.y) + rs.uniform(-50e3, 50e3), r.min_y_m, r.max_y_m),
                 r.max_z_m + rs.uniform(0.02, 0.8) * (r.min_z_m - r.max_z_m)};
    }
    std::vector<double> d(f.evaluator->decision_size());
    f.evaluator->frame().to_decision(free, d);
    f.decisions.push_back(d);
    if (env.seabed) {
      static_cast<void>(f.evaluator->evaluate(d, ws));
      const auto pts = ws.points();
      for (std::size_t k = 1; k < pts.size(); ++k) {
        cells += std::abs(pts[k].x - pts[k - 1].x) / env.seabed->spacing_x_m() +
                 std::abs(pts[k].y - pts[k - 1].y) / env.seabed->spacing_y_m() + 1.0;
      }
    }
  }
  f.seabed_cells_crossed = cells / static_cast<double>(f.decisions.size());
}

EvalFixture& synthetic_fixture(std::size_t seabed_nodes, std::size_t hazards, std::size_t samples) {
  static std::map<std::tuple<std::size_t, std::size_t, std::size_t>, EvalFixture*> cache;
  const auto key = std::make_tuple(seabed_nodes, hazards, samples);
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  testing::SyntheticOptions o;
  o.hazards = hazards;
  auto env = testing::make_synthetic_environment(o);
  if (seabed_nodes > 0) {
    const double ex = env->region.max_x_m, ey = env->region.max_y_m;
    const double sx = ex / static_cast<double>(seabed_nodes - 1), sy = ey / static_cast<double>(seabed_nodes - 1);
    std::vector<double> z(seabed_nodes * seabed_nodes);
    for (std::size_t j = 0; j < seabed_nodes; ++j) {
      for (std::size_t i = 0; i < seabed_nodes; ++i) {
        const double x = static_cast<double>(i) * sx, y = static_cast<double>(j) * sy;
        // The basin plus 30 m ripples of 20 km wavelength (so neighbouring cells differ).
        z[j * seabed_nodes + i] = testing::synthetic_seabed_m(x, y, o) + 30.0 * std::sin(x / 3183.0) * std::cos(y / 3183.0);
      }
    }
    auto hf = HeightField::create(0.0, 0.0, sx, sy, seabed_nodes, seabed_nodes, std::move(z));
    if (!hf) die(hf.error());
    env->seabed = std::move(*hf);
  }
  EvaluatorOptions eo;
  eo.route.samples = samples;
  auto ev = Evaluator::create(env, eo);
  if (!ev) die(ev.error());
  auto* f = new EvalFixture{env, std::make_shared<const Evaluator>(std::move(*ev)), {}, 0.0};
  make_decisions(*f);
  cache[key] = f;
  return *f;
}

EvalFixture& map1_fixture(std::size_t samples) {
  static std::map<std::size_t, EvalFixture*> cache;
  auto it = cache.find(samples);
  if (it != cache.end()) return *it->second;
  auto& s = setup("map1");
  EvaluatorOptions eo = evaluator_options_for(s.scenario);
  eo.route.samples = samples;
  auto ev = Evaluator::create(s.environment, eo);
  if (!ev) die(ev.error());
  auto* f = new EvalFixture{s.environment, std::make_shared<const Evaluator>(std::move(*ev)), {}, 0.0};
  make_decisions(*f);
  cache[samples] = f;
  return *f;
}

void run_evaluations(benchmark::State& state, EvalFixture& f) {
  auto ws = f.evaluator->make_workspace();
  std::size_t n = static_cast<std::size_t>(state.thread_index()) * 17;
  std::size_t feasible = 0;
  for (auto _ : state) {
    const EvaluationResult& r = f.evaluator->evaluate(f.decisions[n++ % f.decisions.size()], ws);
    feasible += r.feasible() ? 1 : 0;
    benchmark::DoNotOptimize(r.time_s);
  }
  state.counters["feasible_share"] =
      benchmark::Counter(static_cast<double>(feasible) / static_cast<double>(state.iterations()), benchmark::Counter::kAvgThreads);
  if (f.seabed_cells_crossed > 0.0) state.counters["seabed_cells"] = f.seabed_cells_crossed;
  state.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Arg: seabed nodes per side (n x n over the 444 x 444 km region; 10 hazards, 100 samples).
void BM_EvalBathymetry(benchmark::State& state) {
  run_evaluations(state, synthetic_fixture(static_cast<std::size_t>(state.range(0)), 10, 100));
}
BENCHMARK(BM_EvalBathymetry)->Arg(40)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);

// Arg: hazards (synthetic 40 x 40 map, 41^2 seabed, 100 samples).
void BM_EvalHazards(benchmark::State& state) {
  run_evaluations(state, synthetic_fixture(41, static_cast<std::size_t>(state.range(0)), 100));
}
BENCHMARK(BM_EvalHazards)->Arg(0)->Arg(1)->Arg(10)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMicrosecond);

// Arg: sample points per route (built-in Map 1).
void BM_EvalSamples(benchmark::State& state) { run_evaluations(state, map1_fixture(static_cast<std::size_t>(state.range(0)))); }
BENCHMARK(BM_EvalSamples)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMicrosecond);

// Evaluation throughput at 1 and 2 threads (built-in Map 1, 100 samples; one workspace per thread).
void BM_EvalThreads(benchmark::State& state) { run_evaluations(state, map1_fixture(100)); }
BENCHMARK(BM_EvalThreads)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      real_[run.benchmark_name()] = run.GetAdjustedRealTime();
      cpu_[run.benchmark_name()] = run.GetAdjustedCPUTime();
      for (const auto& [k, c] : run.counters) counters_[run.benchmark_name()][k] = c.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() {
    auto has = [&](const std::string& n) { return real_.count(n) > 0; };
    std::printf("\n# ratios from this run\n");
    if (has("BM_PlanMap1/1/iterations:2/real_time") && has("BM_PlanMap1/2/iterations:2/real_time")) {
      const double t1 = real_["BM_PlanMap1/1/iterations:2/real_time"], t2 = real_["BM_PlanMap1/2/iterations:2/real_time"];
      std::printf("plan_map1_1thread_ms=%.1f plan_map1_2threads_ms=%.1f speedup_2_threads=%.3f\n", t1, t2, t1 / t2);
      std::printf("plan_map1_1thread_cpu_s=%.3f\n", counters_["BM_PlanMap1/1/iterations:2/real_time"]["cpu_s"]);
    }
    if (has("BM_PlanMap1Timed/iterations:1/real_time")) {
      std::printf("bookkeeping_share_timer=%.4f\n", counters_["BM_PlanMap1Timed/iterations:1/real_time"]["bookkeeping_share"]);
    }
    if (has("BM_PlanTrivialProblem/iterations:3/real_time") && has("BM_PlanMap1/1/iterations:2/real_time")) {
      std::printf("bookkeeping_share_trivial=%.4f (trivial-problem plan / Map 1 plan, 1 thread)\n",
                  real_["BM_PlanTrivialProblem/iterations:3/real_time"] / real_["BM_PlanMap1/1/iterations:2/real_time"]);
    }
    const std::string b40 = "BM_EvalBathymetry/40";
    for (const char* n : {"40", "100", "200", "500", "1000", "2000"}) {
      const std::string k = std::string("BM_EvalBathymetry/") + n;
      if (has(k) && has(b40)) {
        std::printf("bathymetry %5s^2: %.2f us  x%.2f of 40^2; seabed cells crossed %.0f (x%.2f); ns per cell %.1f\n", n,
                    cpu_[k], cpu_[k] / cpu_[b40], counters_[k]["seabed_cells"],
                    counters_[k]["seabed_cells"] / counters_[b40]["seabed_cells"], 1e3 * cpu_[k] / counters_[k]["seabed_cells"]);
      }
    }
    for (const char* n : {"0", "1", "10", "25", "50", "100"}) {
      const std::string k = std::string("BM_EvalHazards/") + n;
      if (has(k) && has("BM_EvalHazards/0")) {
        std::printf("hazards %3s: %.2f us  x%.2f of 0 hazards\n", n, cpu_[k], cpu_[k] / cpu_["BM_EvalHazards/0"]);
      }
    }
    for (const char* n : {"25", "50", "100", "200", "400"}) {
      const std::string k = std::string("BM_EvalSamples/") + n;
      if (has(k) && has("BM_EvalSamples/100")) {
        std::printf("samples %3s: %.2f us  x%.2f of 100 samples\n", n, cpu_[k], cpu_[k] / cpu_["BM_EvalSamples/100"]);
      }
    }
    const std::string e1 = "BM_EvalThreads/real_time/threads:1", e2 = "BM_EvalThreads/real_time/threads:2";
    if (has(e1) && has(e2)) {
      // Google Benchmark divides the threads' mean real time by the iterations of all threads, so
      // the ratio of the reported times is the throughput ratio.
      std::printf("evaluation throughput 2 threads / 1 thread = %.3f (%.2f us vs %.2f us per evaluation, wall)\n",
                  real_[e1] / real_[e2], real_[e1], real_[e2]);
    }
  }

 private:
  std::map<std::string, double> real_, cpu_;
  std::map<std::string, std::map<std::string, double>> counters_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
