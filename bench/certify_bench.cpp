// Certification of one route over its whole continuous curve (target <= 5 ms, docs/certification.md) beside the
// sampled evaluators in the same run, on the built-in paper-map1. The route is the chosen route
// (route-3) of `auvplan plan --population 20 --iterations 30 --threads 1` (seed 1), the same as in
// tests/c_api/c_api_test.c. Group "Map1Route": plain = plain-double sampled evaluator,
// sampled = rigorous sampled evaluator, certify = Certifier (continuous curve).
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "auvplan/certification/certificate_json.hpp"
#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/local_frame.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "ratio_reporter.hpp"

namespace {

using namespace auvplan;

struct Fixture {
  std::shared_ptr<const Environment> env;
  std::unique_ptr<Evaluator> evaluator;
  std::unique_ptr<Certifier> certifier;
  std::vector<Vec3> free;
  std::vector<double> decision;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    auto sc = builtin_scenario("paper-map1");
    sc->route.free_control_points = 4;
    x.env = std::make_shared<const Environment>(std::move(*build_environment(*sc)));
    x.evaluator = std::make_unique<Evaluator>(std::move(*Evaluator::create(x.env, evaluator_options_for(*sc))));
    x.certifier = std::make_unique<Certifier>(
        std::move(*Certifier::create(x.env, certify_options_for(evaluator_options_for(*sc), 10.0))));
    auto frame = LocalFrame::create(x.env->frame.origin_lon_deg, x.env->frame.origin_lat_deg);
    const double route[] = {123.444137, 1.425354, 10.921,   124.043030, 2.475114, 12.607,
                            125.186154, 3.125073, 1142.428, 124.966811, 2.915392, 1056.488};
    for (int k = 0; k < 4; ++k) x.free.push_back(frame->to_local(GeoPoint{route[3 * k], route[3 * k + 1], route[3 * k + 2]}));
    x.decision.resize(x.evaluator->decision_size());
    x.evaluator->frame().to_decision(x.free, x.decision);
    return x;
  }();
  return f;
}

void BM_Map1Route_plain(benchmark::State& state) {
  const Fixture& f = fixture();
  EvaluatorWorkspace ws = f.evaluator->make_workspace();
  const PlainEvaluator plain(*f.evaluator);
  for (auto _ : state) benchmark::DoNotOptimize(plain.evaluate(f.decision, ws).time_hi_s);
}
void BM_Map1Route_sampled(benchmark::State& state) {
  const Fixture& f = fixture();
  EvaluatorWorkspace ws = f.evaluator->make_workspace();
  for (auto _ : state) benchmark::DoNotOptimize(f.evaluator->evaluate(f.decision, ws).time_s);
}
void BM_Map1Route_certify(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t boxes = 0;
  Verdict overall = Verdict::Unknown;
  for (auto _ : state) {
    auto c = f.certifier->certify_free_points(f.free);
    boxes = c->boxes;
    overall = c->overall;
    benchmark::DoNotOptimize(c->time_s);
  }
  state.counters["boxes"] = static_cast<double>(boxes);
  state.counters["proven"] = overall == Verdict::Proven ? 1.0 : 0.0;
}

}  // namespace

BENCHMARK(BM_Map1Route_plain)->Name("Map1Route/plain")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Map1Route_sampled)->Name("Map1Route/sampled")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Map1Route_certify)->Name("Map1Route/certify")->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  auvplan::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
