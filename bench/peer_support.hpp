// Shared pieces of the end-to-end benchmarks (bench/peer_comparison.cpp, bench/plan_bench.cpp):
// the scenario loader (built-in Map 1 or the real Paria file) and a counting wrapper around a
// Problem that counts evaluations, feasible evaluations and the wall time spent inside evaluate().
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"
#include "auvplan/optimise/problem.hpp"
#include "auvplan/planning/path_problem.hpp"

namespace auvplan::bench {

// data/scenarios/*.json name their data as "../../../shared/data/...": relative to a checkout in
// /work/<name>. From a worktree (/work/wt/<name>) that path does not exist, so the base directory
// is chosen such that it resolves into AUVPLAN_SHARED_DATA_DIR (the same trick as
// tests/integration/real_scenarios_test.cpp).
inline std::string scenario_base_dir(const std::filesystem::path& file) {
  const std::filesystem::path shared = std::filesystem::weakly_canonical(AUVPLAN_SHARED_DATA_DIR);
  const std::filesystem::path natural = std::filesystem::weakly_canonical(file.parent_path() / "../../../shared/data");
  if (natural == shared) return file.parent_path().string();
  return (shared.parent_path().parent_path() / "project" / "data" / "scenarios").string();
}

// "map1" (built-in paper-map1) or "paria" (data/scenarios/paria.json of this source tree, found from
// any working directory through AUVPLAN_SOURCE_DIR).
inline Expected<Scenario> load_bench_scenario(const std::string& name) {
  if (name == "map1" || name == "paper-map1") return builtin_scenario("paper-map1");
  if (name != "paria") return builtin_scenario(name);
  const std::filesystem::path file = std::filesystem::path(AUVPLAN_SOURCE_DIR) / "data" / "scenarios" / "paria.json";
  std::ifstream in(file);
  if (!in) return fail(ErrorCode::file_not_found, "a readable data/scenarios/paria.json", file.string(), "scenario");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), file.string(), scenario_base_dir(file));
}

struct BenchProblemSetup {
  Scenario scenario;
  std::shared_ptr<const Environment> environment;
  std::shared_ptr<const Evaluator> evaluator;
  std::shared_ptr<const PathProblem> problem;
};

// search_skip: EvaluatorOptions::search_skips_infeasible_objectives (off: the search computes the
// objectives of every route, as before that skip existed; for same-binary comparisons).
inline Expected<BenchProblemSetup> make_setup(const std::string& name, bool search_skip = true) {
  auto sc = load_bench_scenario(name);
  if (!sc) return Unexpected(sc.error());
  auto env = build_environment(*sc);
  if (!env) return Unexpected(env.error());
  BenchProblemSetup s;
  s.scenario = *sc;
  s.environment = std::make_shared<const Environment>(std::move(*env));
  EvaluatorOptions options = evaluator_options_for(*sc);
  options.search_skips_infeasible_objectives = search_skip;
  auto ev = Evaluator::create(s.environment, options);
  if (!ev) return Unexpected(ev.error());
  s.evaluator = std::make_shared<const Evaluator>(std::move(*ev));
  s.problem = std::make_shared<const PathProblem>(s.evaluator);
  return s;
}

// A Problem that forwards everything to `inner`; the wrappers below override evaluate().
class DelegatingProblem : public optimise::Problem {
 public:
  explicit DelegatingProblem(const optimise::Problem& inner) : inner_(&inner) {}

  [[nodiscard]] std::size_t dimension() const noexcept override { return inner_->dimension(); }
  [[nodiscard]] std::size_t objective_count() const noexcept override { return inner_->objective_count(); }
  [[nodiscard]] std::span<const double> lower_bounds() const noexcept override { return inner_->lower_bounds(); }
  [[nodiscard]] std::span<const double> upper_bounds() const noexcept override { return inner_->upper_bounds(); }
  [[nodiscard]] std::unique_ptr<optimise::EvaluationWorkspace> make_workspace() const override {
    return inner_->make_workspace();
  }
  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> decision,
                                                             optimise::EvaluationWorkspace& workspace) const override {
    return inner_->evaluate(decision, workspace);
  }
  [[nodiscard]] double smoothness(std::span<const double> decision, const optimise::IntervalFitness& fitness) const override {
    return inner_->smoothness(decision, fitness);
  }
  [[nodiscard]] const optimise::DecisionEncoding* encoding() const noexcept override { return inner_->encoding(); }
  bool initial_decision(std::size_t index, RandomStream& rng, std::span<double> decision) const override {
    return inner_->initial_decision(index, rng, decision);
  }
  [[nodiscard]] std::vector<double> hypervolume_reference() const override { return inner_->hypervolume_reference(); }

 protected:
  const optimise::Problem* inner_;
};

// Counts evaluations and feasible ones, and (optionally) adds up the wall time inside
// inner.evaluate() (steady_clock, ~20 ns per read via the vDSO).
class CountingProblem final : public DelegatingProblem {
 public:
  CountingProblem(const optimise::Problem& inner, bool time_evaluations) : DelegatingProblem(inner), timed_(time_evaluations) {}

  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> decision,
                                                             optimise::EvaluationWorkspace& workspace) const override {
    std::chrono::steady_clock::time_point t0;
    if (timed_) t0 = std::chrono::steady_clock::now();
    auto r = inner_->evaluate(decision, workspace);
    if (timed_) {
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
      inside_ns_.fetch_add(static_cast<std::uint64_t>(ns), std::memory_order_relaxed);
      if (r && r->feasible) inside_feasible_ns_.fetch_add(static_cast<std::uint64_t>(ns), std::memory_order_relaxed);
    }
    evaluations_.fetch_add(1, std::memory_order_relaxed);
    if (r && r->feasible) feasible_.fetch_add(1, std::memory_order_relaxed);
    return r;
  }
  void reset() const noexcept {
    evaluations_ = 0;
    feasible_ = 0;
    inside_ns_ = 0;
    inside_feasible_ns_ = 0;
  }
  [[nodiscard]] std::uint64_t evaluations() const noexcept { return evaluations_.load(); }
  [[nodiscard]] std::uint64_t feasible() const noexcept { return feasible_.load(); }
  [[nodiscard]] double inside_s() const noexcept { return 1e-9 * static_cast<double>(inside_ns_.load()); }
  // Mean wall time inside evaluate() of the feasible and of the infeasible evaluations (timed mode).
  [[nodiscard]] double mean_feasible_us() const noexcept {
    const auto n = feasible_.load();
    return n ? 1e-3 * static_cast<double>(inside_feasible_ns_.load()) / static_cast<double>(n) : 0.0;
  }
  [[nodiscard]] double mean_infeasible_us() const noexcept {
    const auto n = evaluations_.load() - feasible_.load();
    return n ? 1e-3 * static_cast<double>(inside_ns_.load() - inside_feasible_ns_.load()) / static_cast<double>(n) : 0.0;
  }

 private:
  bool timed_;
  mutable std::atomic<std::uint64_t> evaluations_{0};
  mutable std::atomic<std::uint64_t> feasible_{0};
  mutable std::atomic<std::uint64_t> inside_ns_{0};
  mutable std::atomic<std::uint64_t> inside_feasible_ns_{0};
};

}  // namespace auvplan::bench
