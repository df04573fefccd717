// Evaluator cost: the rigorous evaluator beside its plain-double twin on the same routes, in the
// same run, CPU time per evaluation, both as a full evaluation and as the optimiser's search
// evaluates (without the smoothness, which only the final choice needs) (targets of docs/performance.md#targets: <= 15 us per rigorous evaluation on a 40 x 40 map with 100 legs and
// >= 5 hazards, and <= 2x the plain one). Ratios are printed after the table.
//
//   cmake --build build -j2 --target bench_evaluator_bench && ./build/bench/bench_evaluator_bench
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/strategy_factory.hpp"
#include "auvplan/planning/path_problem.hpp"
#include "peer_support.hpp"
#include "support/synthetic_environment.hpp"

namespace {

using namespace auvplan;

// Keeps a copy of every n-th decision it is asked to evaluate (one thread).
class RecordingProblem final : public bench::DelegatingProblem {
 public:
  RecordingProblem(const optimise::Problem& inner, std::size_t every) : DelegatingProblem(inner), every_(every) {}
  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> decision,
                                                             optimise::EvaluationWorkspace& workspace) const override {
    if (calls_++ % every_ == 0) recorded_.emplace_back(decision.begin(), decision.end());
    return inner_->evaluate(decision, workspace);
  }
  [[nodiscard]] const std::vector<std::vector<double>>& recorded() const noexcept { return recorded_; }

 private:
  std::size_t every_;
  mutable std::size_t calls_ = 0;
  mutable std::vector<std::vector<double>> recorded_;
};

// Fixture argument for the real Paria scenario (the others: hazards on the synthetic map, 0 = Map 1).
constexpr std::size_t kRealParia = 2;
// The built-in Map 1 with EvaluatorOptions::between_samples = curve (docs/evaluator.md "Between the
// samples"), on the same routes as Arg 0.
constexpr std::size_t kMap1Curve = 3000;

struct Fixture {
  std::shared_ptr<Environment> env;
  Evaluator evaluator;
  std::vector<std::vector<double>> decisions;
  std::vector<std::vector<double>> feasible_decisions;  // the feasible ones (modes 2, 3), filled on first use
};

// The fixture, or nullptr with the reason printed once (only the real-data one can be missing).
Fixture* fixture(std::size_t hazards) {
  static std::map<std::size_t, Fixture*> cache;
  auto it = cache.find(hazards);
  if (it != cache.end()) return it->second;
  std::shared_ptr<Environment> env;
  EvaluatorOptions eo;
  if (hazards == 0 || hazards == kRealParia || hazards == kMap1Curve) {
    // The built-in Map 1 (scenario branch): its own seabed (height field), currents and hazards;
    // or the real Paria scenario (GLO12 envelope over 8 days, GEBCO seabed), read in place.
    auto sc = hazards != kRealParia ? builtin_scenario("paper-map1") : bench::load_bench_scenario("paria");
    auto built = sc ? build_environment(*sc) : Expected<Environment>(Unexpected(sc.error()));
    if (!built) {
      std::fprintf(stderr, "%s\n", built.error().describe().c_str());
      if (hazards != kRealParia) std::abort();
      cache[hazards] = nullptr;
      return nullptr;
    }
    env = std::make_shared<Environment>(std::move(*built));
    eo = evaluator_options_for(*sc);
    if (hazards == kMap1Curve) eo.between_samples = BetweenSamples::curve;
  } else if (hazards >= 1000) {
    // Time-varying synthetic map (docs/evaluator.md#time-varying-currents), 5 hazards: snapshots every (hazards - 1000) hours,
    // enough to cover the longest routes (about 6 days); the field turns by 0.7 rad a day (and
    // its speed changes by up to 50 % from snapshot to snapshot).
    testing::SyntheticOptions o;
    o.hazards = 5;
    const double spacing_h = static_cast<double>(hazards - 1000);
    env = testing::make_time_varying_environment(o, static_cast<std::size_t>(200.0 / spacing_h) + 1,
                                                 spacing_h * 3600.0, 1.7e9, 0.7 * spacing_h / 24.0);
  } else {
    testing::SyntheticOptions o;
    o.hazards = hazards;
    env = testing::make_synthetic_environment(o);
  }
  eo.route.samples = 101;  // 100 legs
  auto ev = Evaluator::create(env, eo);
  if (!ev) {
    std::fprintf(stderr, "%s\n", ev.error().describe().c_str());
    std::abort();
  }
  auto* f = new Fixture{env, std::move(*ev), {}, {}};
  RandomStream rs(2026);
  const auto ub = f->evaluator.frame().upper_bounds();  // the region box, as the route set always was
  if (hazards == kRealParia) {
    // A straight line along the Paria shelf runs into the seabed, so these routes are the ones a
    // plan evaluates: every 28th candidate of a short IMOSBOA plan (30 x 60, seed 7, one thread).
    auto problem = std::make_shared<const PathProblem>(std::make_shared<const Evaluator>(f->evaluator));
    const RecordingProblem recording(*problem, 28);
    auto strategy = optimise::make_strategy("sboa");
    optimise::OptimiserOptions options;
    options.seed = 7;
    options.population_size = 30;
    options.budget.max_iterations = 60;
    options.threads = 1;
    auto run = strategy ? optimise::optimise(recording, **strategy, options)
                        : Expected<optimise::OptimiserResult>(Unexpected(strategy.error()));
    if (!run || recording.recorded().size() < 64) {
      std::fprintf(stderr, "the Paria plan for the bench routes failed\n");
      std::abort();
    }
    f->decisions.assign(recording.recorded().begin(), recording.recorded().begin() + 64);
    cache[hazards] = f;
    return f;
  }
  for (int n = 0; n < 64; ++n) {
    std::vector<double> d(ub.size());
    for (std::size_t i = 0; i < 4; ++i) {
      const double t = (static_cast<double>(i) + 1.0) / 5.0;
      d[3 * i] = std::clamp(env->start.x + t * (env->end.x - env->start.x) + rs.uniform(-50e3, 50e3), 0.0, ub[3 * i]);
      d[3 * i + 1] = std::clamp(env->start.y + t * (env->end.y - env->start.y) + rs.uniform(-50e3, 50e3), 0.0, ub[3 * i + 1]);
      d[3 * i + 2] = ub[3 * i + 2] * rs.uniform(0.9, 0.99);  // 1-10 % of the depth range
    }
    f->decisions.push_back(d);
  }
  cache[hazards] = f;
  return f;
}

// Skips a benchmark whose fixture is missing (the real Paria data absent).
Fixture* fixture_or_skip(benchmark::State& state) {
  Fixture* f = fixture(static_cast<std::size_t>(state.range(0)));
  if (f == nullptr) state.SkipWithError("the real Paria scenario is not readable (see the message above)");
  return f;
}

// Second argument: 0 = full evaluation (with the smoothness P1, P2), 1 = as the optimiser's
// PathProblem evaluates during the search (EvaluationPurpose::search), 2 = the search over the
// feasible routes of the set only (a search skips most of an infeasible route's work,
// docs/evaluator.md §5, so modes 1 and 2 differ by the set's infeasible share), 3 = the full
// evaluation of the feasible routes only (what a plan's chosen route costs; an infeasible route's
// report lists every violation and costs more).
EvaluationPurpose evaluation_purpose(const benchmark::State& state) {
  return state.range(1) == 0 || state.range(1) == 3 ? EvaluationPurpose::report : EvaluationPurpose::search;
}

// The route set of the benchmark's mode, or nullptr (skipped) when mode 2 finds no feasible route.
const std::vector<std::vector<double>>* route_set(benchmark::State& state, Fixture& f) {
  if (state.range(1) != 2 && state.range(1) != 3) return &f.decisions;
  if (f.feasible_decisions.empty()) {
    auto ws = f.evaluator.make_workspace();
    for (const auto& d : f.decisions) {
      if (f.evaluator.evaluate(d, ws).feasible()) f.feasible_decisions.push_back(d);
    }
  }
  if (f.feasible_decisions.empty()) {
    state.SkipWithError("no feasible route in the set");
    return nullptr;
  }
  return &f.feasible_decisions;
}

void BM_RigorousEvaluation(benchmark::State& state) {
  Fixture* fp = fixture_or_skip(state);
  if (fp == nullptr) return;
  Fixture& f = *fp;
  auto ws = f.evaluator.make_workspace();
  const EvaluationPurpose mode = evaluation_purpose(state);
  const std::vector<std::vector<double>>* routes = route_set(state, f);
  if (routes == nullptr) return;
  std::size_t n = 0;
  std::size_t feasible = 0;
  for (auto _ : state) {
    const EvaluationResult& r = f.evaluator.evaluate((*routes)[n++ % routes->size()], ws, mode);
    feasible += r.feasible();
    benchmark::DoNotOptimize(r.time_s);
  }
  std::size_t pieces = 0;
  for (const LegRecord& leg : ws.legs()) pieces += leg.pieces;
  state.counters["cell_pieces"] = static_cast<double>(pieces);
  // Mean number of legs per evaluation that took the kernel's exact clearance walk (outside the
  // timed loop: one pass over the route set).
  std::size_t walks = 0;
  for (const auto& d : *routes) {
    static_cast<void>(f.evaluator.evaluate(d, ws, mode));
    for (const LegRecord& leg : ws.legs()) walks += leg.clearance_exact ? 1 : 0;
  }
  state.counters["exact_walks"] = static_cast<double>(walks) / static_cast<double>(routes->size());
  state.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["feasible_share"] = static_cast<double>(feasible) / static_cast<double>(state.iterations());
}

void BM_PlainEvaluation(benchmark::State& state) {
  Fixture* fp = fixture_or_skip(state);
  if (fp == nullptr) return;
  Fixture& f = *fp;
  auto ws = f.evaluator.make_workspace();
  const PlainEvaluator plain(f.evaluator);
  const EvaluationPurpose mode = evaluation_purpose(state);
  const std::vector<std::vector<double>>* routes = route_set(state, f);
  if (routes == nullptr) return;
  std::size_t n = 0;
  for (auto _ : state) {
    const PlainEvaluationResult r = plain.evaluate((*routes)[n++ % routes->size()], ws, mode);
    benchmark::DoNotOptimize(r.time_hi_s);
  }
  state.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RealisationEvaluation(benchmark::State& state) {
  Fixture* fp = fixture_or_skip(state);
  if (fp == nullptr) return;
  Fixture& f = *fp;
  auto ws = f.evaluator.make_workspace();
  RandomStream rs(5);
  Realisation real;
  f.evaluator.sample_realisation(rs, RealisationSampling::uniform, real);
  std::size_t n = 0;
  for (auto _ : state) {
    const RealisedValues v = f.evaluator.evaluate_realisation(f.decisions[n++ % f.decisions.size()], real, ws);
    benchmark::DoNotOptimize(v.time_s);
  }
}

// Arg: hazards on the synthetic 40 x 40 map (fill-mask seabed); 0 = the built-in Map 1 (height
// field); 2 = the real Paria scenario (needs AUVPLAN_SHARED_DATA_DIR; aborts with the loader's
// message when the data is absent).
BENCHMARK(BM_RigorousEvaluation)->ArgsProduct({{5, 10, 0, 2}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlainEvaluation)->ArgsProduct({{5, 10, 0, 2}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RealisationEvaluation)->Arg(10)->Unit(benchmark::kMicrosecond);
// Arg 1000 + h: the synthetic map with 5 hazards and time-varying currents, snapshots every h hours
// (24: daily files as in Paria; 6: 6-hourly). Compared with Arg 5 (the same map, one snapshot).
BENCHMARK(BM_RigorousEvaluation)->Arg(1024)->Arg(1006)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RealisationEvaluation)->Arg(1024)->Unit(benchmark::kMicrosecond);
// Arg 3000: Map 1 checked on the curve between the samples (compare with Arg 0 in the same run).
BENCHMARK(BM_RigorousEvaluation)->ArgsProduct({{3000}, {0, 1, 2, 3}})->Unit(benchmark::kMicrosecond);

// Collects per-run times so that the ratios can be printed from the same run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration) times_[run.benchmark_name()] = run.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void print_ratios() const {
    for (const char* mode : {"0", "1", "2", "3"}) {
      for (const char* arg : {"5", "10", "0", "2"}) {
        const std::string key = std::string(arg) + "/" + mode;
        const auto r = times_.find("BM_RigorousEvaluation/" + key);
        const auto p = times_.find("BM_PlainEvaluation/" + key);
        if (r != times_.end() && p != times_.end()) {
          const std::string a(arg);
          const std::string name = a == "0" ? "builtin-map1" : a == "2" ? "real-paria" : "synthetic-hazards=" + a;
          std::printf("%s %s rigorous_cpu_us=%.3f plain_cpu_us=%.3f ratio=%.3f\n", name.c_str(),
                      std::string(mode) == "0"   ? "full  "
                      : std::string(mode) == "1" ? "search"
                      : std::string(mode) == "2" ? "search-feasible"
                                                 : "full-feasible",
                      r->second, p->second, r->second / p->second);
        }
      }
    }
    // The cost of the time dimension (goal: <= 1.5x the snapshot model, docs/evaluator.md#time-dimension-cost).
    const auto snapshot = times_.find("BM_RigorousEvaluation/5");
    for (const char* arg : {"1024", "1006"}) {
      const auto varying = times_.find(std::string("BM_RigorousEvaluation/") + arg);
      if (snapshot != times_.end() && varying != times_.end()) {
        std::printf("time-varying snapshots-every-%sh rigorous_cpu_us=%.3f snapshot_cpu_us=%.3f ratio=%.3f\n",
                    std::string(arg).substr(2).c_str(), varying->second, snapshot->second,
                    varying->second / snapshot->second);
      }
    }
  }

 private:
  std::map<std::string, double> times_;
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
