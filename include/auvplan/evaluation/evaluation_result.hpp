// What one evaluation of a route returns (docs/design/algorithms.md sections 5-7; docs/evaluator.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan {

enum class ConstraintKind : std::uint8_t {
  invalid_decision = 0,      // wrong size or non-finite decision vector
  region_bounds = 1,         // a sample point outside the region box (amount: metres outside)
  max_operating_depth = 2,   // deeper than the vehicle's rating (amount: metres too deep)
  min_depth = 3,             // shallower than the minimum depth below the surface (amount: metres)
  seabed_clearance = 4,      // clearance below the margin (amount: metres short, from the lower bound)
  outside_bathymetry = 5,    // leg not over the bathymetry grid (amount: 1)
  outside_current_grid = 6,  // leg leaves the current grid (amount: 1)
  invalid_current_cell = 7,  // leg passes through land / seabed / missing-data cells (amount: 1)
  impassable_leg = 8,        // some realisation cannot pass the leg (T+ = +inf; amount: 1)
  pitch_limit = 9,           // leg steeper than the pitch limit (amount: radians over)
  turning_radius = 10,       // sampled curvature or polyline turn tighter than the limit (amount: 1/m over)
};
std::string_view constraint_name(ConstraintKind kind) noexcept;

struct ConstraintViolation {
  ConstraintKind kind = ConstraintKind::invalid_decision;
  std::size_t leg = 0;   // leg index (sample index for point constraints)
  double amount = 0.0;   // by how much, in the unit named above
};

enum class Feasibility : std::uint8_t { Feasible = 0, Infeasible = 1 };

struct EvaluationResult {
  Interval time_s;             // [T-, T+] (T+ = +inf when some realisation cannot pass)
  Interval danger;             // [H-, H+] in [0, 1]
  Interval min_clearance_m;    // seabed clearance over all legs (+inf when no bathymetry)
  Interval length_m;           // polyline length
  double p1_rad = 0.0;         // horizontal turning (seed Eq. 11)
  double p2_rad = 0.0;         // vertical turning (pitch-based by default, seed Eq. 12 as option)
  double smoothness = 0.0;     // S = w1 P1 + w2 P2
  Feasibility feasibility = Feasibility::Feasible;
  double constraint_violation = 0.0;  // CV >= 0, 0 iff feasible (docs/evaluator.md "CV")
  // The first violations found (capacity fixed at set-up, so no allocation per evaluation);
  // violation_count counts all of them, recorded or not.
  std::vector<ConstraintViolation> violations;
  std::size_t violation_count = 0;
  // False when the objectives are only the trivial enclosures time_s = [0, +inf], danger = [0, 1]
  // (true but uninformative): a search evaluation of an infeasible route, which leaves them out
  // (EvaluationPurpose::search, docs/evaluator.md §5 "Infeasible routes in the search"), and an
  // invalid decision. True for every feasible route and for a report of a valid decision.
  bool objectives_computed = true;

  [[nodiscard]] bool feasible() const noexcept { return feasibility == Feasibility::Feasible; }
};

}  // namespace auvplan
