// IntervalFitness: what a problem's evaluation returns to the optimiser (docs/design/algorithms.md#sec-2).
//
// k objective intervals (all minimised), a constraint violation CV >= 0, a feasibility flag and
// optional reporting data. Fixed-capacity storage, so that an evaluation never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>

#include "auvplan/config.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan::optimise {

struct IntervalFitness {
  static constexpr std::size_t max_objectives = 4;
  static constexpr std::size_t report_slots = 8;

  // Objective intervals [lo, hi], minimised; only the first objective_count entries are used.
  std::array<Interval, max_objectives> objectives{};
  std::size_t objective_count = 0;
  // Constraint violation, 0 for a feasible point (Deb's constrained domination, docs/design/algorithms.md#sec-2-2).
  double constraint_violation = 0.0;
  // The authority on feasibility; a feasible point must have constraint_violation == 0.
  bool feasible = true;
  // Smoothness cost S (lower = smoother, docs/design/algorithms.md#sec-2-10 / section 7); NaN when not provided.
  double smoothness = std::numeric_limits<double>::quiet_NaN();
  // Problem-defined reporting values (the path problem: length, P1, P2, ...); not used by the
  // optimiser, carried into the archive unchanged.
  std::array<double, report_slots> report{};
  // Problem-defined bit set of infeasibility reasons (carried, not interpreted).
  std::uint32_t reason_flags = 0;

  [[nodiscard]] std::span<const Interval> objective_span() const noexcept {
    return {objectives.data(), objective_count};
  }
  [[nodiscard]] const Interval& objective(std::size_t k) const noexcept { return objectives[k]; }

  // Convenience for problems: set the objectives from a list (count <= max_objectives).
  void set_objectives(std::initializer_list<Interval> values) noexcept {
    objective_count = 0;
    for (const Interval& v : values) {
      if (objective_count == max_objectives) break;
      objectives[objective_count++] = v;
    }
  }
};

}  // namespace auvplan::optimise
