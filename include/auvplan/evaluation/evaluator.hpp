// Evaluator: decision vector -> route -> proven objective intervals, constraints and smoothness
// (docs/design/algorithms.md sections 4-7; docs/evaluator.md).
//
// Thread safety: an Evaluator is immutable after create() and may be shared by any number of
// threads; each thread evaluates with its own EvaluatorWorkspace (make_workspace()). After the
// workspace is made, evaluate() performs no heap allocation (tests/unit/evaluator_allocation_test).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/evaluation/current_model.hpp"
#include "auvplan/evaluation/evaluation_result.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/random/random_stream.hpp"
#include "auvplan/route/bspline_route.hpp"

namespace auvplan {

enum class VerticalSmoothness : std::uint8_t {
  pitch = 0,    // P2 = sum |pitch+ - pitch-|, pitch = atan2(dz, |d_h|) (docs/design/algorithms.md#z17, default)
  literal = 1,  // P2 = sum |wrap(atan2(dy, dz)+ - atan2(dy, dz)-)| as printed in the seed
};

// What the vehicle's limits and the seabed margin are checked on (docs/evaluator.md, "Between the
// samples").
enum class BetweenSamples : std::uint8_t {
  // The samples and the straight legs between them (docs/design/algorithms.md sections 4-5: the paper's model;
  // the default, so that plans and the reproduction are the paper's). The continuous curve can pass
  // closer to the seabed and turn tighter between two samples (its certificate says so).
  sampled = 0,
  // Also the continuous B-spline between the samples: its curvature, pitch and depth over each
  // sample interval, bounded from its Bezier form, and the seabed margin raised on each leg by how
  // far the curve can stray from the leg (times the seabed's slope there), so that a feasible
  // route's curve meets the margins the certificate checks.
  curve = 1,
};

// What an evaluation is for. `search` gives what an optimiser needs to rank a candidate, and only
// that: the objectives (time, danger), feasibility and the violations' kinds and legs are
// bit-identical to `report`; the smoothness P1, P2, S is NaN (only the final choice among the
// archive members needs it, docs/design/algorithms.md#sec-2-10: PathProblem::smoothness computes it on demand);
// min_clearance_m is a proven but possibly wider enclosure, because a leg whose cheap node bound
// already clears the margin keeps that bound instead of the kernel's exact walk (such a leg can
// change neither feasibility nor the CV); and a leg proven short of the margin by a cheap bound
// (its node bound or its lower end point) is not walked either: its seabed_clearance amount is the
// cheap shortfall, an upper bound of the exact one. So the search CV is >= the report CV and is 0
// exactly when the report's is (docs/evaluator.md "Seabed clearance").
// A search evaluation also leaves out the objectives of an infeasible route (the optimisers never
// read them: docs/optimiser.md "Infeasible individuals"). The violations, their amounts and the CV
// stay bit-identical to a search evaluation that computes the objectives; the result then has
// objectives_computed == false (docs/evaluator.md §5, "Infeasible routes in the search").
enum class EvaluationPurpose : std::uint8_t {
  report = 0,  // default: everything, exact minimum clearance
  search = 1,
};

struct EvaluatorOptions {
  BSplineRouteOptions route;
  double clearance_margin_m = 0.0;        // required seabed clearance (docs/design/algorithms.md#sec-8-1: default 0)
  double max_operating_depth_m = 6000.0;  // depth rating of the vehicle (6000 m class AUV)
  double min_depth_m = 0.0;               // minimum depth below the surface (0: may surface)
  double max_pitch_deg = 30.0;            // max climb/dive angle of a leg
  double min_turning_radius_m = 50.0;     // minimum turning radius (sampled curvature, polyline turns)
  BetweenSamples between_samples = BetweenSamples::sampled;
  VerticalSmoothness vertical_smoothness = VerticalSmoothness::pitch;
  double w1 = 1.0;                        // S = w1 P1 + w2 P2 (docs/design/algorithms.md#sec-7)
  double w2 = 1.0;
  std::size_t max_recorded_violations = 32;
  // A search evaluation of an infeasible route leaves the objectives out (see EvaluationPurpose).
  // false: it computes them as a report does (tests compare the two).
  bool search_skips_infeasible_objectives = true;
  // A leg whose cell crossings can all be ordered (and no end point on an interior edge) is bounded
  // cell by cell as the walk reaches it, without the general walk's queue (docs/evaluator.md
  // section 10, "Ordered-leg walk"): bit for bit the same result. false: every leg takes the general walk
  // (tests compare the two).
  bool ordered_leg_fast_path = true;
  // Departure time, seconds since 1970-01-01T00:00:00Z (docs/evaluator.md "Departure time").
  // Absent earliest: the current grid's first snapshot time. latest > earliest makes the departure a
  // decision variable: the decision vector gets one more, last, entry, the departure offset in
  // [0, latest - earliest] s after earliest. Absent latest (or equal): a fixed departure.
  std::optional<double> departure_earliest_s;
  std::optional<double> departure_latest_s;
  // Every number finite, margins >= 0, 0 < max_pitch_deg <= 90, radius >= 0, weights >= 0.
  [[nodiscard]] Expected<void> validate() const;
};

// Per-leg record of the last evaluation (time-varying currents propagate arrival windows through it, docs/evaluator.md#time-varying-currents).
struct LegRecord {
  Interval arrival_s;    // [T-, T+] of the route up to the start of this leg, from the departure
  Interval time_s;       // this leg's navigation time interval
  Interval clearance_m;  // this leg's seabed clearance enclosure (+inf without bathymetry)
  bool clearance_exact = false;  // from the kernel's exact walk; false: the cheap node bound, used
                                 // only where the leg can neither violate nor be the minimum
  std::size_t pieces = 0;  // cell pieces the leg was split into
};

class EvaluatorWorkspace {
 public:
  [[nodiscard]] const EvaluationResult& result() const noexcept { return result_; }
  [[nodiscard]] std::span<const Vec3> points() const noexcept { return points_; }
  [[nodiscard]] std::span<const LegRecord> legs() const noexcept { return legs_; }

 private:
  friend class Evaluator;
  friend class PlainEvaluator;
  struct Crossing {
    double lo = 0.0, hi = 0.0;
    std::int8_t axis = 0;
    std::int8_t step = 0;
  };
  // One leg's pieces queued by the time pass, their cells and the cells' ground-speed bounds.
  struct QueuedPiece {
    double shrunk_a = 0.0, shrunk_b = 0.0, ext_a = 0.0, ext_b = 0.0;
    std::size_t first_cell = 0, cell_count = 0;
    bool lower_too = false;
  };
  struct QueuedBounds {
    GroundSpeedBounds speed;
    bool valid = false;
  };
  std::vector<QueuedPiece> queued_pieces_;
  std::vector<std::size_t> queued_cells_;
  std::vector<QueuedBounds> queued_bounds_;
  std::vector<Vec3> free_points_;
  std::vector<Vec3> control_;
  std::vector<Vec3> points_;
  std::vector<Vec3> first_derivative_;
  std::vector<Vec3> second_derivative_;
  std::vector<LegRecord> legs_;
  std::vector<Crossing> crossings_;
  std::vector<double> breakpoints_;
  std::vector<double> leg_distance_;  // per-leg plain squared distance to one hazard (danger pruning)
  std::vector<Vec3> leg_vector_;
  std::vector<unsigned char> needs_exact_clearance_;
  std::vector<std::ptrdiff_t> point_cells_;  // per sample point and axis: the last edge at or below it
  std::vector<double> leg_inverse_squared_length_;
  std::vector<double> danger_block_box_;  // min xyz, max xyz of blocks of legs (danger pruning)
  std::vector<double> danger_block_distance_;
  std::vector<std::size_t> danger_block_order_;
  // Violations a search finds before their place in the record order (the seabed margin and the
  // turning limit, checked first so that an infeasible route can skip the objectives), replayed
  // there so that the list and the CV are those of the usual order.
  std::vector<ConstraintViolation> deferred_;
  std::vector<unsigned char> leg_outside_bathymetry_;  // pass 1's verdict, recorded in leg order
  std::vector<std::size_t> leg_seabed_cells_;  // pass 1's cell ranges i0, i1, j0, j1 per leg over the grid
  // BetweenSamples::curve: C, C' at the interior knots, each leg's bounds of the curve, the raise of
  // its seabed margin, and one leg's breakpoints (u, C, C') as curve_leg_bounds takes them.
  std::vector<Vec3> knot_points_;
  std::vector<Vec3> knot_first_;
  // per leg: the curve's curvature, tan pitch, z low, z high bounds, deviations xy and z from the leg
  std::vector<double> curve_legs_;
  std::vector<double> break_u_;
  std::vector<Vec3> break_point_;
  std::vector<Vec3> break_first_;
  EvaluationResult result_;
};

// One sampled realisation of the uncertainty: a current vector for every snapshot and spatial cell
// of the CurrentModel (index s * cell_count() + index(i, j, k); inside or outside its box) and a
// position for every hazard. The vehicle in a cell at time t meets the vector of the snapshot in
// force at t (CurrentModel::snapshot_at), so a realisation is a time-consistent field.
struct Realisation {
  std::vector<double> current_east_mps;
  std::vector<double> current_north_mps;
  std::vector<Vec3> hazard_positions;
};

struct RealisedValues {
  double time_s = 0.0;   // +inf when some leg cannot be flown or leaves valid water
  double danger = 0.0;   // max over hazards of H(distance from the hazard's position to the route)
  bool passable = true;
};

enum class RealisationSampling : std::uint8_t {
  uniform = 0,   // magnitude and direction uniform in each cell's box; hazards uniform in the ball
  extremes = 1,  // each coordinate at an end of its range with probability 1/2 each, else uniform;
                 // hazards on the sphere with probability 1/2 (probes the enclosure's edges)
};

class Evaluator {
 public:
  static Expected<Evaluator> create(std::shared_ptr<const Environment> environment, const EvaluatorOptions& options);

  [[nodiscard]] EvaluatorWorkspace make_workspace() const;
  // The same with room for `queued_cells` cells (>= 1) in the time pass's queue of cell pieces
  // (make_workspace: 256). The results do not depend on it (bit for bit; test
  // Evaluator.QueueSizeDoesNotChangeAnyResult); only the speed does.
  [[nodiscard]] EvaluatorWorkspace make_workspace(std::size_t queued_cells) const;

  // Evaluates the route of a decision vector in the D-frame (decision_size() entries). A wrong
  // size or a non-finite entry gives an Infeasible result with reason invalid_decision.
  // EvaluationPurpose::search: see above (what the optimiser's PathProblem uses).
  const EvaluationResult& evaluate(std::span<const double> decision, EvaluatorWorkspace& workspace,
                                   EvaluationPurpose purpose = EvaluationPurpose::report) const noexcept;
  // Evaluates the route through the given free control points (local frame), departing at
  // departure_earliest_s() or at `depart_at_s` (seconds since 1970 UTC).
  const EvaluationResult& evaluate_free_points(std::span<const Vec3> free_points, EvaluatorWorkspace& workspace,
                                               EvaluationPurpose purpose = EvaluationPurpose::report) const noexcept;
  const EvaluationResult& evaluate_free_points(std::span<const Vec3> free_points, double depart_at_s,
                                               EvaluatorWorkspace& workspace,
                                               EvaluationPurpose purpose = EvaluationPurpose::report) const noexcept;

  // The plain time and danger of one realisation for the route of `decision` (Monte Carlo, tests).
  RealisedValues evaluate_realisation(std::span<const double> decision, const Realisation& realisation,
                                      EvaluatorWorkspace& workspace) const noexcept;
  RealisedValues evaluate_realisation_free_points(std::span<const Vec3> free_points, const Realisation& realisation,
                                                  EvaluatorWorkspace& workspace) const noexcept;
  RealisedValues evaluate_realisation_free_points(std::span<const Vec3> free_points, double depart_at_s,
                                                  const Realisation& realisation,
                                                  EvaluatorWorkspace& workspace) const noexcept;
  // Fills `realisation` (resized on first use) with a draw inside the boxes and balls.
  void sample_realisation(RandomStream& stream, RealisationSampling mode, Realisation& realisation) const;

  // Route entries (3 per free point, D-frame) plus one departure offset when the departure is a
  // decision variable.
  [[nodiscard]] std::size_t decision_size() const noexcept {
    return route_.decision_size() + (departure_is_decision() ? 1 : 0);
  }
  // The decision box: every free point strictly inside the region and the depth limits, by
  // kDecisionInsetM on each face (a quarter of the extent where that is smaller), so that no
  // candidate's curve can touch a limit with a margin of exactly 0, which no rounded bound can
  // prove (docs/evaluator.md, "Decision vector"). The departure offset spans [0, window].
  [[nodiscard]] std::vector<double> decision_lower_bounds() const;
  [[nodiscard]] std::vector<double> decision_upper_bounds() const;
  static constexpr double kDecisionInsetM = 1.0;
  [[nodiscard]] bool departure_is_decision() const noexcept { return departure_window_s_ > 0.0; }
  [[nodiscard]] double departure_earliest_s() const noexcept { return departure_earliest_s_; }
  [[nodiscard]] double departure_latest_s() const noexcept {
    return departure_earliest_s_ + departure_window_s_;
  }
  // The departure of a decision vector (seconds since 1970 UTC): earliest + its last entry clamped
  // to the window, or the fixed departure.
  [[nodiscard]] double departure_s(std::span<const double> decision) const noexcept;
  [[nodiscard]] const DecisionFrame& frame() const noexcept { return frame_; }
  [[nodiscard]] const BSplineRoute& route() const noexcept { return route_; }
  [[nodiscard]] const CurrentModel& currents() const noexcept { return currents_; }
  [[nodiscard]] const Environment& environment() const noexcept { return *environment_; }
  [[nodiscard]] const EvaluatorOptions& options() const noexcept { return options_; }

 private:
  friend class PlainEvaluator;
  Evaluator(std::shared_ptr<const Environment> environment, const EvaluatorOptions& options, BSplineRoute route,
            DecisionFrame frame, CurrentModel currents);
  void record(EvaluationResult& result, ConstraintKind kind, std::size_t leg, double amount) const noexcept;
  void sample_route(std::span<const Vec3> free_points, EvaluatorWorkspace& ws) const noexcept;
  void evaluate_sampled(const FpEnvironmentGuard& guard, double depart_at_s, EvaluatorWorkspace& ws,
                        EvaluationPurpose purpose) const noexcept;

  std::shared_ptr<const Environment> environment_;
  EvaluatorOptions options_;
  BSplineRoute route_;
  DecisionFrame frame_;
  CurrentModel currents_;
  Interval tan_max_pitch_;
  // Per axis of the current grid: 1 / cell width when the edges are evenly spaced (a first guess
  // of a point's cell, corrected exactly by the edge comparisons), 0 otherwise.
  double axis_guess_scale_[3] = {0.0, 0.0, 0.0};
  // Per current cell: 1 when it is valid in every snapshot and its speed bound is at most half the
  // vehicle's speed, so that every leg through it is proven passable (docs/evaluator.md
  // "Infeasible routes in the search"); a search of an infeasible route skips the time bounds of
  // legs whose cells are all quiet.
  std::vector<unsigned char> quiet_cells_;
  // Enclosures of the seabed's node coordinates, lo and hi interleaved (empty without a height
  // field): the seabed pass's rigorous "over the grid" test reads them instead of recomputing.
  std::vector<double> seabed_node_x_m_, seabed_node_y_m_;
  // Per seabed cell (i, j), row-major over the nx - 1 by ny - 1 cells: the highest and the lowest
  // of its four nodes, interleaved (empty without a height field). Pass 1's node bound over a leg's
  // cells reads one pair per cell instead of every node (the same extremes, exactly).
  std::vector<double> seabed_cell_extremes_m_;
  // BetweenSamples::curve: per seabed cell an upper bound of the slope |grad S| of its two triangles
  // (m/m), and the largest over the grid.
  std::vector<double> seabed_cell_slope_;
  double seabed_max_slope_ = 0.0;
  double departure_earliest_s_ = 0.0;
  double departure_window_s_ = 0.0;
};

// Plain-double twin of Evaluator: the same model and the same constraint checks with ordinary
// rounding and no enclosure (benchmark baseline; not rigorous).
struct PlainEvaluationResult {
  double time_lo_s = 0.0, time_hi_s = 0.0;
  double danger_lo = 0.0, danger_hi = 0.0;
  double min_clearance_m = 0.0;
  double length_m = 0.0;
  double p1_rad = 0.0, p2_rad = 0.0, smoothness = 0.0;
  double constraint_violation = 0.0;
  bool feasible = true;
};

class PlainEvaluator {
 public:
  explicit PlainEvaluator(const Evaluator& rigorous) noexcept : rigorous_(&rigorous) {}
  PlainEvaluationResult evaluate(std::span<const double> decision, EvaluatorWorkspace& workspace,
                                 EvaluationPurpose purpose = EvaluationPurpose::report) const noexcept;

 private:
  const Evaluator* rigorous_;
};

}  // namespace auvplan
