// Test problems of the optimiser framework (tests and benchmarks): the sphere (docs/design/algorithms.md
// 10.5), interval versions of ZDT1 and ZDT2 with known fronts, a constrained variant, and
// problems of controlled cost for the benchmarks. Header-only, test support only.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <limits>
#include <span>
#include <vector>

#include "auvplan/optimise/optimiser.hpp"
#include "auvplan/optimise/problem.hpp"
#include "auvplan/optimise/strategy_factory.hpp"

namespace auvplan::testing {

// f(x) = sum x_j^2 on [-100, 100]^D, one point-interval objective.
class SphereProblem final : public optimise::Problem {
 public:
  explicit SphereProblem(std::size_t dimension, double bound = 100.0)
      : lower_(dimension, -bound), upper_(dimension, bound) {}
  [[nodiscard]] std::size_t dimension() const noexcept override { return lower_.size(); }
  [[nodiscard]] std::size_t objective_count() const noexcept override { return 1; }
  [[nodiscard]] std::span<const double> lower_bounds() const noexcept override { return lower_; }
  [[nodiscard]] std::span<const double> upper_bounds() const noexcept override { return upper_; }
  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> x,
                                                             optimise::EvaluationWorkspace&) const override {
    double f = 0.0;
    for (double v : x) f += v * v;
    optimise::IntervalFitness out;
    out.set_objectives({Interval(f)});
    return out;
  }

 private:
  std::vector<double> lower_, upper_;
};

enum class ZdtKind { zdt1, zdt2 };

// ZDT1 / ZDT2 (Zitzler, Deb & Thiele 2000) on [0, 1]^n with every objective widened to
// [f - w, f + w], w(x) = w0 + w1 * x_1: the midpoints are the crisp objectives, so the front of
// the midpoints is the known ZDT front (g = 1): f2 = 1 - sqrt(f1) (ZDT1), 1 - f1^2 (ZDT2), and the
// widths vary along the front (so the width tie-breaks are exercised). Optional constraint
// x_1 >= min_x1 (CV = min_x1 - x_1) to exercise Deb's rules.
class IntervalZdtProblem final : public optimise::Problem {
 public:
  IntervalZdtProblem(ZdtKind kind, std::size_t n, double w0 = 0.02, double w1 = 0.03, double min_x1 = 0.0)
      : kind_(kind), lower_(n, 0.0), upper_(n, 1.0), w0_(w0), w1_(w1), min_x1_(min_x1) {}
  [[nodiscard]] std::size_t dimension() const noexcept override { return lower_.size(); }
  [[nodiscard]] std::size_t objective_count() const noexcept override { return 2; }
  [[nodiscard]] std::span<const double> lower_bounds() const noexcept override { return lower_; }
  [[nodiscard]] std::span<const double> upper_bounds() const noexcept override { return upper_; }
  [[nodiscard]] std::vector<double> hypervolume_reference() const override { return {1.2, 7.0}; }
  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> x,
                                                             optimise::EvaluationWorkspace&) const override {
    const double f1 = x[0];
    double sum = 0.0;
    for (std::size_t j = 1; j < x.size(); ++j) sum += x[j];
    const double g = 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1);
    const double ratio = f1 / g;
    const double f2 = g * (kind_ == ZdtKind::zdt1 ? 1.0 - std::sqrt(ratio) : 1.0 - ratio * ratio);
    const double w = w0_ + w1_ * x[0];
    optimise::IntervalFitness out;
    out.set_objectives({Interval(f1 - w, f1 + w), Interval(f2 - w, f2 + w)});
    if (x[0] < min_x1_) {
      out.feasible = false;
      out.constraint_violation = min_x1_ - x[0];
    }
    // Smoothness stand-in: distance of x_1 from 0.5 (the final choice picks the middle of the front).
    out.smoothness = std::fabs(x[0] - 0.5);
    return out;
  }
  // The known front at n_points values of f1 in [f1_min, 1].
  [[nodiscard]] std::vector<std::array<double, 2>> true_front(std::size_t n_points, double f1_min = 0.0) const {
    std::vector<std::array<double, 2>> front;
    for (std::size_t p = 0; p < n_points; ++p) {
      const double f1 = f1_min + (1.0 - f1_min) * static_cast<double>(p) / static_cast<double>(n_points - 1);
      front.push_back({f1, kind_ == ZdtKind::zdt1 ? 1.0 - std::sqrt(f1) : 1.0 - f1 * f1});
    }
    return front;
  }

 private:
  ZdtKind kind_;
  std::vector<double> lower_, upper_;
  double w0_, w1_, min_x1_;
};

// Inverted generational distance: mean over the reference front of the distance to the nearest
// point of `approximation` (here the archive midpoints).
inline double igd(std::span<const std::array<double, 2>> reference, std::span<const std::array<double, 2>> approximation) {
  if (approximation.empty()) return std::numeric_limits<double>::infinity();
  double total = 0.0;
  for (const auto& r : reference) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& a : approximation) best = std::min(best, std::hypot(r[0] - a[0], r[1] - a[1]));
    total += best;
  }
  return total / static_cast<double>(reference.size());
}

// A two-objective problem of adjustable cost: `work` rounds of a cheap recurrence per evaluation
// (work = 0: the framework's bookkeeping alone). Deterministic and allocation-free.
class CostlyProblem final : public optimise::Problem {
 public:
  CostlyProblem(std::size_t n, std::size_t work) : lower_(n, 0.0), upper_(n, 1.0), work_(work) {}
  [[nodiscard]] std::size_t dimension() const noexcept override { return lower_.size(); }
  [[nodiscard]] std::size_t objective_count() const noexcept override { return 2; }
  [[nodiscard]] std::span<const double> lower_bounds() const noexcept override { return lower_; }
  [[nodiscard]] std::span<const double> upper_bounds() const noexcept override { return upper_; }
  [[nodiscard]] Expected<optimise::IntervalFitness> evaluate(std::span<const double> x,
                                                             optimise::EvaluationWorkspace&) const override {
    double s = 0.0;
    for (std::size_t j = 1; j < x.size(); ++j) s += x[j];
    double burn = x[0];
    for (std::size_t r = 0; r < work_; ++r) burn = std::sqrt(burn * burn + 1e-3 * static_cast<double>(r & 7U));
    const double f1 = x[0] + 1e-300 * burn;
    const double f2 = (1.0 + s) * (1.0 - std::sqrt(std::min(1.0, x[0])));
    optimise::IntervalFitness out;
    out.set_objectives({Interval(f1, f1 + 0.01), Interval(f2, f2 + 0.01)});
    return out;
  }

 private:
  std::vector<double> lower_, upper_;
  std::size_t work_;
};

// The archive hash of one run of strategy `name` (block size 3, one control point of the path
// problem), 0 when the strategy or the run fails (the callers' EXPECTs then fail).
struct HashedRun {
  std::uint64_t seed = 0;
  std::size_t population = 30;
  std::size_t iterations = 60;
  std::size_t threads = 1;
  optimise::UpdateMode update = optimise::UpdateMode::synchronous;
};
inline std::uint64_t archive_hash_of_run(const optimise::Problem& problem, std::string_view name, const HashedRun& run) {
  auto strategy = optimise::make_strategy(name);
  if (!strategy) return 0;
  optimise::OptimiserOptions options;
  options.seed = run.seed;
  options.population_size = run.population;
  options.budget.max_iterations = run.iterations;
  options.threads = run.threads;
  options.update = run.update;
  options.mutation.block_size = 3;
  auto result = optimise::optimise(problem, **strategy, options);
  return result ? optimise::archive_hash(*result) : 0;
}

}  // namespace auvplan::testing
