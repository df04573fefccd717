// No heap allocation per evaluation after set-up (docs/evaluator.md#threads-and-allocation): a counting global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "support/synthetic_environment.hpp"

namespace {
std::atomic<std::size_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (valijson allocates with them): every form that the replaced delete can
// receive must come from malloc, or ASan reports an operator new / free mismatch.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace auvplan {
namespace {

void expect_no_allocation(const std::shared_ptr<const Environment>& env, const EvaluatorOptions& options) {
  auto ev = Evaluator::create(env, options);
  ASSERT_TRUE(ev);
  auto ws = ev->make_workspace();
  const PlainEvaluator plain(*ev);
  RandomStream rs(99);
  std::vector<std::vector<double>> decisions;
  const auto ub = ev->decision_upper_bounds();
  for (int n = 0; n < 200; ++n) {
    std::vector<double> d(ub.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = rs.uniform(0.0, ub[i]);
    decisions.push_back(d);
  }
  Realisation real;
  ev->sample_realisation(rs, RealisationSampling::uniform, real);
  (void)ev->evaluate(decisions[0], ws);  // first use (nothing lazy should remain, but be fair)
  std::size_t violations_seen = 0;
  const std::size_t before = g_allocations.load();
  for (const auto& d : decisions) {
    const EvaluationResult& r = ev->evaluate(d, ws);
    violations_seen += r.violation_count;
    (void)ev->evaluate(d, ws, EvaluationPurpose::search);  // what PathProblem evaluates
    (void)plain.evaluate(d, ws);
    (void)plain.evaluate(d, ws, EvaluationPurpose::search);
    (void)ev->evaluate_realisation(d, real, ws);
  }
  ev->sample_realisation(rs, RealisationSampling::extremes, real);  // already sized: no allocation
  const std::size_t after = g_allocations.load();
  EXPECT_EQ(after - before, 0u);
  EXPECT_GT(violations_seen, 0u);  // the loop did exercise the reason recording
}

TEST(EvaluatorAllocation, EvaluateAllocatesNothingAfterTheWorkspaceIsMade) {
  expect_no_allocation(testing::make_synthetic_environment(), {});
}

TEST(EvaluatorAllocation, TimeVaryingCurrentsWithADepartureWindowAllocateNothing) {
  // 12 snapshots 10 h apart: windows of one, two (pre-computed) and more snapshots (hulled on
  // demand into the workspace-free scratch box) all occur over 200 random routes.
  auto env = testing::make_time_varying_environment();
  EvaluatorOptions options;
  options.departure_earliest_s = env->currents.times_s.front();
  options.departure_latest_s = env->currents.times_s.front() + 3.0 * 86400.0;
  expect_no_allocation(env, options);
}

TEST(EvaluatorAllocation, EvaluateWithHeightFieldClearanceAllocatesNothing) {
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc);
  auto env = build_environment(*sc);
  ASSERT_TRUE(env);
  ASSERT_TRUE(env->seabed.has_value());
  expect_no_allocation(std::make_shared<Environment>(std::move(*env)), evaluator_options_for(*sc));
}

// BetweenSamples::curve: the knot samples, the curve's bounds and the seabed allowance use the
// workspace's own buffers (built-in Map 1 with its seabed; some routes violate the curve's limits).
TEST(EvaluatorAllocation, TheCurveBetweenSamplesAllocatesNothing) {
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc);
  auto env = build_environment(*sc);
  ASSERT_TRUE(env);
  EvaluatorOptions options = evaluator_options_for(*sc);
  options.between_samples = BetweenSamples::curve;
  expect_no_allocation(std::make_shared<Environment>(std::move(*env)), options);
}

// The mesh seabed path (a ridge TIN and a box wreck, data/scenarios/mesh-ridge.json): random
// routes touch the ridge or pass it; the kernel's unseeded traversal allocates nothing.
TEST(EvaluatorAllocation, EvaluateWithMeshClearanceAllocatesNothing) {
  auto sc = load_scenario(std::string(AUVPLAN_SOURCE_DIR) + "/data/scenarios/mesh-ridge.json");
  ASSERT_TRUE(sc) << sc.error().describe();
  auto env = build_environment(*sc);
  ASSERT_TRUE(env) << env.error().describe();
  ASSERT_TRUE(env->seabed_mesh.has_value());
  expect_no_allocation(std::make_shared<Environment>(std::move(*env)), evaluator_options_for(*sc));
}

}  // namespace
}  // namespace auvplan
