// The rigorous route evaluator (docs/design/algorithms.md sections 4-7; docs/evaluator.md).
#include "auvplan/evaluation/evaluator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "auvplan/geometry/distance_bounds.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/height_field.hpp"
#include "auvplan/geometry/interval_math.hpp"
#include "evaluation/curve_checks.hpp"
#include "evaluation/evaluator_detail.hpp"
#include "evaluation/ground_speed_fast.hpp"
#include "evaluation/mesh_clearance.hpp"
#include "evaluation/seabed_bound.hpp"
#include "evaluation/shape_checks.hpp"

namespace auvplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Legs per block of the danger pass's coarse pruning (a block box is ~8 legs long on Map 1).
constexpr std::size_t kDangerBlockLegs = 8;
using evaluation_detail::AxisCells;

bool finite_all(std::span<const double> v) noexcept {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

evaluation_detail::SeabedGridView seabed_view(const HeightField& field, const std::vector<double>& node_x_m,
                                             const std::vector<double>& node_y_m) noexcept {
  return {field.origin_x_m(), field.origin_y_m(),          1.0 / field.spacing_x_m(), 1.0 / field.spacing_y_m(),
          field.nx(),         field.ny(),                  field.elevations_m().data(), node_x_m.data(),
          node_y_m.data()};
}
}  // namespace

std::string_view constraint_name(ConstraintKind kind) noexcept {
  switch (kind) {
    case ConstraintKind::invalid_decision: return "invalid_decision";
    case ConstraintKind::region_bounds: return "region_bounds";
    case ConstraintKind::max_operating_depth: return "max_operating_depth";
    case ConstraintKind::min_depth: return "min_depth";
    case ConstraintKind::seabed_clearance: return "seabed_clearance";
    case ConstraintKind::outside_bathymetry: return "outside_bathymetry";
    case ConstraintKind::outside_current_grid: return "outside_current_grid";
    case ConstraintKind::invalid_current_cell: return "invalid_current_cell";
    case ConstraintKind::impassable_leg: return "impassable_leg";
    case ConstraintKind::pitch_limit: return "pitch_limit";
    case ConstraintKind::turning_radius: return "turning_radius";
  }
  return "unknown";
}

Expected<void> EvaluatorOptions::validate() const {
  if (auto ok = route.validate(); !ok) return ok;
  auto bad = [](const char* field, const char* what) {
    return fail(ErrorCode::invalid_argument, what, "EvaluatorOptions", field);
  };
  if (!std::isfinite(clearance_margin_m) || clearance_margin_m < 0.0) return bad("clearance_margin_m", "must be finite and >= 0");
  if (!std::isfinite(max_operating_depth_m) || max_operating_depth_m <= 0.0) {
    return bad("max_operating_depth_m", "must be finite and > 0");
  }
  if (!std::isfinite(min_depth_m) || min_depth_m < 0.0 || min_depth_m >= max_operating_depth_m) {
    return bad("min_depth_m", "must be finite, >= 0 and below max_operating_depth_m");
  }
  if (!std::isfinite(max_pitch_deg) || max_pitch_deg <= 0.0 || max_pitch_deg > 90.0) {
    return bad("max_pitch_deg", "must be in (0, 90]");
  }
  if (!std::isfinite(min_turning_radius_m) || min_turning_radius_m < 0.0) {
    return bad("min_turning_radius_m", "must be finite and >= 0");
  }
  if (!std::isfinite(w1) || !std::isfinite(w2) || w1 < 0.0 || w2 < 0.0) return bad("w1", "weights must be finite and >= 0");
  if (departure_earliest_s && !std::isfinite(*departure_earliest_s)) {
    return bad("departure_earliest_s", "must be finite (seconds since 1970-01-01T00:00:00Z)");
  }
  if (departure_latest_s && (!std::isfinite(*departure_latest_s) || !departure_earliest_s ||
                             *departure_latest_s < *departure_earliest_s)) {
    return bad("departure_latest_s", "needs departure_earliest_s and must be finite and >= it");
  }
  return {};
}

Evaluator::Evaluator(std::shared_ptr<const Environment> environment, const EvaluatorOptions& options,
                     BSplineRoute route, DecisionFrame frame, CurrentModel currents)
    : environment_(std::move(environment)),
      options_(options),
      route_(std::move(route)),
      frame_(frame),
      currents_(std::move(currents)) {
  const FpEnvironmentGuard guard;
  if (environment_->seabed) {
    const HeightField& f = *environment_->seabed;
    seabed_node_x_m_ = evaluation_detail::node_coordinate_table(f.origin_x_m(), f.spacing_x_m(), f.nx());
    seabed_node_y_m_ = evaluation_detail::node_coordinate_table(f.origin_y_m(), f.spacing_y_m(), f.ny());
    const std::size_t cx = f.nx() - 1, cy = f.ny() - 1;
    seabed_cell_extremes_m_.resize(2 * cx * cy);
    const std::vector<double>& h = f.elevations_m();
    for (std::size_t j = 0; j < cy; ++j) {
      for (std::size_t i = 0; i < cx; ++i) {
        const double a = h[j * f.nx() + i], b = h[j * f.nx() + i + 1];
        const double c = h[(j + 1) * f.nx() + i], d = h[(j + 1) * f.nx() + i + 1];
        seabed_cell_extremes_m_[2 * (j * cx + i)] = std::max(std::max(a, b), std::max(c, d));
        seabed_cell_extremes_m_[2 * (j * cx + i) + 1] = std::min(std::min(a, b), std::min(c, d));
      }
    }
  }
  if (options_.between_samples == BetweenSamples::curve && environment_->seabed) {
    // The slope of each triangle, |grad S| = |(dS/dx, dS/dy)| (geometry/height_field.hpp: LR has
    // ((h10 - h00) / hx, (h11 - h10) / hy), UL ((h11 - h01) / hx, (h01 - h00) / hy)), raised by a
    // relative 1e-12 over its rounding.
    const HeightField& f = *environment_->seabed;
    const std::size_t cx = f.nx() - 1, cy = f.ny() - 1;
    const std::vector<double>& h = f.elevations_m();
    seabed_cell_slope_.assign(cx * cy, 0.0);
    for (std::size_t j = 0; j < cy; ++j) {
      for (std::size_t i = 0; i < cx; ++i) {
        const double h00 = h[j * f.nx() + i], h10 = h[j * f.nx() + i + 1];
        const double h01 = h[(j + 1) * f.nx() + i], h11 = h[(j + 1) * f.nx() + i + 1];
        const double lr = std::hypot((h10 - h00) / f.spacing_x_m(), (h11 - h10) / f.spacing_y_m());
        const double ul = std::hypot((h11 - h01) / f.spacing_x_m(), (h01 - h00) / f.spacing_y_m());
        seabed_cell_slope_[j * cx + i] = std::max(lr, ul) * (1.0 + 1e-12);
        seabed_max_slope_ = std::max(seabed_max_slope_, seabed_cell_slope_[j * cx + i]);
      }
    }
  }
  const std::vector<double>* axis_edges[3] = {&currents_.x_edges_m(), &currents_.y_edges_m(), &currents_.z_edges_m()};
  for (int a = 0; a < 3; ++a) {
    const std::vector<double>& e = *axis_edges[a];
    const double mean = (e.back() - e.front()) / static_cast<double>(e.size() - 1);
    bool even = mean > 0.0 && std::isfinite(mean);
    for (std::size_t k = 1; even && k < e.size(); ++k) even = std::fabs((e[k] - e[k - 1]) / mean - 1.0) < 1e-6;
    axis_guess_scale_[a] = even ? 1.0 / mean : 0.0;
  }
  // Quiet cells (docs/evaluator.md "Infeasible routes in the search"): for a current of magnitude
  // m <= V / 2 every ground speed is >= V - m >= V / 2 (docs/design/algorithms.md#sec-5-1: g(m, c) >= g(m, -1) =
  // V - m), and the bounds' rounding is far below V / 2 once V / 2 >= 1e-6 > 1000 times the
  // passability threshold, so the computed bounds prove every leg through the cell passable (test
  // GroundSpeedFast.QuietCellsAreProvenPassableForEveryLeg). Only for fields constant in time: a
  // time-varying walk depends on the arrival window, which a skipped leg would widen.
  if (!currents_.time_varying()) {
    const double half_speed = 0.5 * environment_->auv_speed_mps;
    quiet_cells_.assign(currents_.cell_count(), 0);
    for (std::size_t c = 0; c < currents_.cell_count(); ++c) {
      const CurrentBoxTrig& cell = currents_.trig(c);
      quiet_cells_[c] = cell.valid && half_speed >= 1e-6 && cell.speed_hi_mps <= half_speed ? 1 : 0;
    }
  }
  if (options_.max_pitch_deg >= 90.0) {
    tan_max_pitch_ = Interval::entire();
  } else {
    const Interval angle = Interval(options_.max_pitch_deg) * interval_pi() / Interval(180.0);
    tan_max_pitch_ = sin(angle) / cos(angle);
  }
}

Expected<Evaluator> Evaluator::create(std::shared_ptr<const Environment> environment, const EvaluatorOptions& options) {
  const FpEnvironmentGuard guard;  // cell boxes, frame and windows independent of the caller's FP state
  if (!environment) return fail(ErrorCode::invalid_argument, "an environment is required", "Evaluator::create", "environment");
  if (auto ok = kernel_ready(); !ok) return Unexpected(ok.error());
  if (auto ok = options.validate(); !ok) return Unexpected(ok.error());
  if (auto ok = validate_environment(*environment); !ok) return Unexpected(ok.error());
  const Environment& env = *environment;
  const RegionBox& r = env.region;
  auto route = BSplineRoute::create(options.route);
  if (!route) return Unexpected(route.error());
  auto currents = CurrentModel::create(env.currents);
  if (!currents) return Unexpected(currents.error());
  DecisionFrame frame(r.min_x_m, r.min_y_m, r.min_z_m, r.max_x_m, r.max_y_m, r.max_z_m, options.route.free_points);
  Evaluator ev(std::move(environment), options, std::move(*route), frame, std::move(*currents));
  ev.departure_earliest_s_ = options.departure_earliest_s.value_or(ev.currents_.times_s().front());
  ev.departure_window_s_ =
      options.departure_latest_s ? *options.departure_latest_s - ev.departure_earliest_s_ : 0.0;
  return ev;
}

namespace {

// Per axis, the D-frame range [lo, hi] of a free point: the region's, narrowed in z to the depth
// limits (z = -depth), and inset from each face by kDecisionInsetM or a quarter of its width.
struct DecisionAxisRange {
  double lo = 0.0;
  double hi = 0.0;
};

DecisionAxisRange inset_range(double region_min, double lo_local, double hi_local) noexcept {
  const double width = hi_local - lo_local;
  if (!(width > 0.0)) {
    const double at = std::max(0.0, lo_local - region_min);
    return {at, at};
  }
  const double inset = std::min(Evaluator::kDecisionInsetM, 0.25 * width);
  return {lo_local + inset - region_min, hi_local - inset - region_min};
}

std::array<DecisionAxisRange, 3> decision_ranges(const RegionBox& r, const EvaluatorOptions& o) noexcept {
  const double z_lo = std::max(r.min_z_m, -o.max_operating_depth_m);
  const double z_hi = std::min(r.max_z_m, -o.min_depth_m);
  return {inset_range(r.min_x_m, r.min_x_m, r.max_x_m), inset_range(r.min_y_m, r.min_y_m, r.max_y_m),
          z_lo <= z_hi ? inset_range(r.min_z_m, z_lo, z_hi) : inset_range(r.min_z_m, r.min_z_m, r.max_z_m)};
}

}  // namespace

std::vector<double> Evaluator::decision_lower_bounds() const {
  const FpEnvironmentGuard guard;
  std::vector<double> lb = frame_.lower_bounds();
  const auto ranges = decision_ranges(environment_->region, options_);
  for (std::size_t i = 0; i < route_.decision_size(); i += 3) {
    for (std::size_t a = 0; a < 3; ++a) lb[i + a] = std::max(lb[i + a], ranges[a].lo);
  }
  if (departure_is_decision()) lb.push_back(0.0);
  return lb;
}

std::vector<double> Evaluator::decision_upper_bounds() const {
  const FpEnvironmentGuard guard;
  std::vector<double> ub = frame_.upper_bounds();
  const auto ranges = decision_ranges(environment_->region, options_);
  for (std::size_t i = 0; i < route_.decision_size(); i += 3) {
    for (std::size_t a = 0; a < 3; ++a) ub[i + a] = std::min(ub[i + a], ranges[a].hi);
  }
  if (departure_is_decision()) ub.push_back(departure_window_s_);
  return ub;
}

double Evaluator::departure_s(std::span<const double> decision) const noexcept {
  const FpEnvironmentGuard guard;
  if (!departure_is_decision() || decision.size() != decision_size()) return departure_earliest_s_;
  const double offset = decision[decision.size() - 1];
  const double clamped = offset > departure_window_s_ ? departure_window_s_ : (offset > 0.0 ? offset : 0.0);
  return departure_earliest_s_ + clamped;
}

EvaluatorWorkspace Evaluator::make_workspace() const { return make_workspace(256); }

EvaluatorWorkspace Evaluator::make_workspace(std::size_t queued_cells) const {
  EvaluatorWorkspace ws;
  const std::size_t ns = route_.sample_count();
  ws.free_points_.resize(route_.free_point_count());
  ws.control_.resize(route_.control_point_count());
  ws.points_.resize(ns);
  ws.first_derivative_.resize(ns);
  ws.second_derivative_.resize(ns);
  ws.legs_.resize(ns - 1);
  const std::size_t crossings = currents_.nx() + currents_.ny() + currents_.nz() + 8;
  ws.crossings_.resize(crossings);
  ws.breakpoints_.resize(crossings + 2);
  ws.leg_distance_.resize(ns - 1);
  ws.leg_vector_.resize(ns - 1);
  ws.needs_exact_clearance_.resize(ns - 1);
  ws.leg_outside_bathymetry_.resize(ns - 1);
  ws.leg_seabed_cells_.resize(4 * (ns - 1));
  // Deferred violations of a search: at most one seabed violation per leg and two turning
  // violations per sample (check_turning), so 3 ns always suffice.
  ws.deferred_.resize(3 * ns);
  if (options_.between_samples == BetweenSamples::curve) {
    // ... and at most four more per leg from the curve between the samples (turning, pitch, depth).
    ws.deferred_.resize(7 * ns);
    const std::size_t knots = route_.interior_knots().size();
    ws.knot_points_.resize(knots);
    ws.knot_first_.resize(knots);
    ws.curve_legs_.resize(6 * (ns - 1));
    ws.break_u_.resize(knots + 2);
    ws.break_point_.resize(knots + 2);
    ws.break_first_.resize(knots + 2);
  }
  ws.point_cells_.resize(3 * ns);
  // Room for one leg's pieces (a leg has crossings + 1 pieces, and a box piece per group of
  // crossings that cannot be ordered; the queue is emptied at the end of each leg's walk); a leg
  // with more is bounded in parts, so the size only affects speed.
  const std::size_t cells = std::max<std::size_t>(queued_cells, 1);
  ws.queued_pieces_.resize(std::max<std::size_t>(cells / 4, 1));
  ws.queued_cells_.resize(cells);
  ws.queued_bounds_.resize(cells);
  ws.leg_inverse_squared_length_.resize(ns - 1);
  const std::size_t danger_blocks = (ns - 1 + kDangerBlockLegs - 1) / kDangerBlockLegs;
  ws.danger_block_box_.resize(6 * danger_blocks);
  ws.danger_block_distance_.resize(danger_blocks);
  ws.danger_block_order_.resize(danger_blocks);
  ws.result_.violations.reserve(options_.max_recorded_violations);
  return ws;
}

void Evaluator::record(EvaluationResult& result, ConstraintKind kind, std::size_t leg, double amount) const noexcept {
  ++result.violation_count;
  auto& list = result.violations;
  if (list.size() < list.capacity()) {
    list.push_back({kind, leg, amount});
  } else if (!list.empty()) {
    // Full: keep every kind visible. A kind not yet listed replaces the last entry of a kind that
    // is listed more than once (no allocation).
    bool listed = false;
    for (const auto& v : list) listed = listed || v.kind == kind;
    if (!listed) {
      for (std::size_t n = list.size(); n-- > 0;) {
        std::size_t same = 0;
        for (const auto& v : list) same += v.kind == list[n].kind ? 1 : 0;
        if (same > 1) {
          list[n] = {kind, leg, amount};
          break;
        }
      }
    }
  }
  // CV: one per violation plus its amount in a common scale (docs/evaluator.md "CV").
  double normalised = 0.0;
  switch (kind) {
    case ConstraintKind::region_bounds:
    case ConstraintKind::max_operating_depth:
    case ConstraintKind::min_depth:
    case ConstraintKind::seabed_clearance: normalised = amount / 1000.0; break;
    case ConstraintKind::pitch_limit: normalised = amount; break;
    case ConstraintKind::turning_radius: normalised = amount * options_.min_turning_radius_m; break;
    default: break;
  }
  if (!(normalised >= 0.0) || !std::isfinite(normalised)) normalised = std::isnan(normalised) ? 0.0 : 1e6;
  result.constraint_violation += 1.0 + normalised;
  result.feasibility = Feasibility::Infeasible;
}

void Evaluator::sample_route(std::span<const Vec3> free_points, EvaluatorWorkspace& ws) const noexcept {
  const Environment& env = *environment_;
  route_.assemble_control_points(env.start, env.end, free_points, ws.control_);
  route_.sample(ws.control_, ws.points_);
  // The curve lies in the convex hull of its control points, so for control points inside the
  // region box a sample outside it is rounding of the weighted sum (or of region.min + d in the
  // D-frame). Such points are moved onto the box; anything further out is a real violation and
  // is left for the region check (docs/evaluator.md, "Route").
  const RegionBox& b = env.region;
  auto snap = [](double& v, double lo, double hi) {
    const double slack = 1e-9 * (std::fabs(v) + 1.0);
    if (v < lo && v >= lo - slack) v = lo;
    if (v > hi && v <= hi + slack) v = hi;
  };
  for (Vec3& p : ws.points_) {
    snap(p.x, b.min_x_m, b.max_x_m);
    snap(p.y, b.min_y_m, b.max_y_m);
    snap(p.z, b.min_z_m, b.max_z_m);
  }
}

const EvaluationResult& Evaluator::evaluate(std::span<const double> decision, EvaluatorWorkspace& ws,
                                            EvaluationPurpose purpose) const noexcept {
  if (decision.size() != decision_size() || !finite_all(decision)) {
    EvaluationResult& r = ws.result_;
    r.violations.clear();
    r.violation_count = 0;
    r.constraint_violation = 0.0;
    r.time_s = Interval(0.0, kInf);
    r.danger = Interval(0.0, 1.0);
    r.min_clearance_m = Interval::entire();
    r.length_m = Interval(0.0, kInf);
    r.p1_rad = r.p2_rad = r.smoothness = 0.0;
    r.objectives_computed = false;  // only the trivial enclosures, for either purpose
    record(r, ConstraintKind::invalid_decision, 0, 0.0);
    r.constraint_violation = 1e9;
    return r;
  }
  // The guard covers the mapping from the D-frame too: the route must not depend on the caller's
  // rounding mode (test ResultsDoNotDependOnTheCallersRoundingModeOrFlushToZero).
  const FpEnvironmentGuard guard;
  frame_.to_local(decision, ws.free_points_);
  return evaluate_free_points(ws.free_points_, departure_s(decision), ws, purpose);
}

const EvaluationResult& Evaluator::evaluate_free_points(std::span<const Vec3> free_points, EvaluatorWorkspace& ws,
                                                        EvaluationPurpose purpose) const noexcept {
  return evaluate_free_points(free_points, departure_earliest_s_, ws, purpose);
}

const EvaluationResult& Evaluator::evaluate_free_points(std::span<const Vec3> free_points, double depart_at_s,
                                                        EvaluatorWorkspace& ws, EvaluationPurpose purpose) const noexcept {
  bool ok = free_points.size() == route_.free_point_count();
  for (std::size_t i = 0; ok && i < free_points.size(); ++i) ok = in_input_domain(free_points[i]);
  ok = ok && std::isfinite(depart_at_s);
  if (!ok) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double bad[1] = {nan};
    return evaluate(std::span<const double>(bad, 1), ws);
  }
  // One guard for the whole evaluation, sampling included, so that the route and its enclosures
  // do not depend on the caller's rounding mode or FTZ/DAZ.
  const FpEnvironmentGuard guard;
  sample_route(free_points, ws);
  evaluate_sampled(guard, depart_at_s, ws, purpose);
  return ws.result_;
}

namespace {

// Insertion sort of the (few) crossings of one leg by their lower parameter bound.
template <class Crossing>
void sort_crossings(Crossing* c, std::size_t n) noexcept {
  for (std::size_t a = 1; a < n; ++a) {
    const Crossing key = c[a];
    std::size_t b = a;
    while (b > 0 && c[b - 1].lo > key.lo) {
      c[b] = c[b - 1];
      --b;
    }
    c[b] = key;
  }
}

}  // namespace

void Evaluator::evaluate_sampled(const FpEnvironmentGuard& guard, double depart_at_s, EvaluatorWorkspace& ws,
                                 EvaluationPurpose purpose) const noexcept {
  const Environment& env = *environment_;
  EvaluationResult& r = ws.result_;
  r.violations.clear();
  r.violation_count = 0;
  r.constraint_violation = 0.0;
  r.feasibility = Feasibility::Feasible;
  const std::span<const Vec3> pts = ws.points_;
  const std::size_t ns = pts.size();
  const double V = env.auv_speed_mps;

  // ---- point constraints: region box, depth limits (convex, so the legs follow) ----
  const RegionBox& box = env.region;
  for (std::size_t s = 0; s < ns; ++s) {
    const Vec3& p = pts[s];
    const double outside = std::max({box.min_x_m - p.x, p.x - box.max_x_m, box.min_y_m - p.y, p.y - box.max_y_m,
                                     box.min_z_m - p.z, p.z - box.max_z_m, 0.0});
    if (outside > 0.0) record(r, ConstraintKind::region_bounds, s, outside);
    const double depth = -p.z;
    if (depth > options_.max_operating_depth_m) {
      record(r, ConstraintKind::max_operating_depth, s, depth - options_.max_operating_depth_m);
    }
    if (depth < options_.min_depth_m) record(r, ConstraintKind::min_depth, s, options_.min_depth_m - depth);
  }

  // ---- legs: pitch, navigation time over the cells crossed, seabed clearance ----
  const std::vector<double>& xe = currents_.x_edges_m();
  const std::vector<double>& ye = currents_.y_edges_m();
  const std::vector<double>& ze = currents_.z_edges_m();
  const std::vector<double>* edges[3] = {&xe, &ye, &ze};
  const bool have_seabed = env.seabed.has_value();
  const evaluation_detail::SeabedGridView seabed = have_seabed ? seabed_view(*env.seabed, seabed_node_x_m_, seabed_node_y_m_) : evaluation_detail::SeabedGridView{};
  double time_lo = 0.0;
  double time_hi = 0.0;
  Interval length(0.0);
  double clear_lo = kInf;
  double clear_hi = kInf;
  const bool pitch_limited = tan_max_pitch_.is_finite();
  double cheap_upper = kInf;
  const double max_pitch_rad = options_.max_pitch_deg * std::numbers::pi / 180.0;

  const bool time_varying = currents_.time_varying();
  const double v_sq = V * V;  // as ground_speed_bounds squares it (its fast path)
  // Scratch box of the time-varying look-up (trig_over); set up once, not per leg (a 128-byte
  // initialisation per leg was 2 % of an evaluation).
  CurrentBoxTrig scratch;
  // Each sample point's cell on each axis (last edge at or below it): walked from a first guess,
  // the point's offset over the cell width on an evenly spaced axis (right or one off, so the
  // walk's branches are predictable), else the previous point's cell (a cell or two apart). The
  // walk's comparisons decide; the guess only shortens it.
  std::ptrdiff_t* const point_cells = ws.point_cells_.data();
  for (int a = 0; a < 3; ++a) {
    const std::vector<double>& e = *edges[a];
    const double scale = axis_guess_scale_[a];
    const double origin = e.front();
    const auto last_edge = static_cast<std::ptrdiff_t>(e.size()) - 1;
    std::ptrdiff_t hint = 0;
    for (std::size_t s = 0; s < ns; ++s) {
      const double v = a == 0 ? pts[s].x : (a == 1 ? pts[s].y : pts[s].z);
      if (scale > 0.0) {
        const double g = (v - origin) * scale;
        hint = !(g >= 0.0) ? -1 : (g >= static_cast<double>(last_edge) ? last_edge : static_cast<std::ptrdiff_t>(g));
      }
      hint = evaluation_detail::last_at_or_below(e, v, hint);
      point_cells[3 * s + static_cast<std::size_t>(a)] = hint;
    }
  }
  // ---- seabed clearance, pass 1: a cheap rigorous bound per leg ----
  // A search runs it before the time pass, which does not depend on it, so that it knows the
  // margin's verdict early (below); a report runs it in the leg loop, while the leg's points are at
  // hand. A leg not over the grid is recorded in the leg loop, in leg order, either way.
  const bool search = purpose == EvaluationPurpose::search;
  // The first leg of the lowest cheap lower bound, for the report's first walk (pass 2), kept as
  // pass 1 meets the legs in their order.
  std::size_t cheap_lowest_leg = ns;
  double cheap_lowest_lo = kInf;
  auto seabed_pass1 = [&](std::size_t leg) {
    const Vec3& p = pts[leg];
    const Vec3& q = pts[leg + 1];
    LegRecord& rec = ws.legs_[leg];
    rec.clearance_m = Interval(kInf, kInf);
    rec.clearance_exact = false;
    ws.needs_exact_clearance_[leg] = 0;
    ws.leg_outside_bathymetry_[leg] = 0;
    // The kernel reports a leg outside the grid as an error (an Error with a message, which
    // allocates); decide "provably over the grid" first so that the common infeasible case stays
    // allocation-free. Over the grid, the surface under the leg's bounding box lies between the
    // lowest and highest node of the cells there and the leg's lowest point is an end point, so
    // [min z - highest node, min z - lowest node] encloses the leg's minimum clearance.
    if (have_seabed && !(p == q)) {
      std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
      const bool over_grid =
          evaluation_detail::cell_range(seabed.origin_x_m, seabed.inverse_spacing_x, seabed.nx, seabed.node_x_m,
                                        std::min(p.x, q.x), std::max(p.x, q.x), i0, i1) &&
          evaluation_detail::cell_range(seabed.origin_y_m, seabed.inverse_spacing_y, seabed.ny, seabed.node_y_m,
                                        std::min(p.y, q.y), std::max(p.y, q.y), j0, j1);
      if (!over_grid) {
        ws.leg_outside_bathymetry_[leg] = 1;
        rec.clearance_m = Interval(-kInf, kInf);
        clear_lo = -kInf;
      } else {
        // The nodes of cells [i0, i1] x [j0, j1], through the cells' tabulated extremes.
        double highest = -kInf;
        double lowest = kInf;
        const std::size_t cells_x = seabed.nx - 1;
        for (std::size_t j = j0; j <= j1; ++j) {
          const double* row = seabed_cell_extremes_m_.data() + 2 * (j * cells_x);
          for (std::size_t i = i0; i <= i1; ++i) {
            highest = std::max(highest, row[2 * i]);
            lowest = std::min(lowest, row[2 * i + 1]);
          }
        }
        std::size_t* range = &ws.leg_seabed_cells_[4 * leg];
        range[0] = i0;
        range[1] = i1;
        range[2] = j0;
        range[3] = j1;
        // [z_low - highest, z_low - lowest] rounded outwards: the interval difference of the point
        // intervals, written out (all operands finite, so it is exactly what operator- returns).
        const double z_low = std::min(p.z, q.z);
        rec.clearance_m = Interval(round_down(z_low - highest), round_up(z_low - lowest));
        ws.needs_exact_clearance_[leg] = 1;
        cheap_upper = std::min(cheap_upper, rec.clearance_m.hi());
        if (cheap_lowest_leg == ns || rec.clearance_m.lo() < cheap_lowest_lo) {
          cheap_lowest_leg = leg;
          cheap_lowest_lo = rec.clearance_m.lo();
        }
      }
    }
  };
  if (search) {
    for (std::size_t leg = 0; leg + 1 < ns; ++leg) seabed_pass1(leg);
  }
  // ---- the curve between the samples (BetweenSamples::curve; docs/evaluator.md "Between the samples") ----
  // Bounds of the continuous B-spline over each sample interval (curve_checks.hpp), and from them
  // each leg's seabed allowance: on a leg over the grid, the curve at parameter u lies within
  // deviation_xy horizontally and deviation_z vertically of the chord's point at u, and the seabed
  // (piecewise linear) differs between the two by at most its slope G over the cells in between times
  // deviation_xy; so the curve's clearance is at least the chord's minimum minus deviation_z + G
  // deviation_xy, and the margin pass requires margin + that allowance of the chord.
  const bool curve_mode = options_.between_samples == BetweenSamples::curve;
  bool derivatives_ready = false;
  auto curve_pass = [&]() {
    route_.sample_derivatives(ws.control_, ws.first_derivative_, ws.second_derivative_);
    derivatives_ready = true;
    route_.sample_interior_knots(ws.control_, ws.knot_points_, ws.knot_first_);
    const std::vector<double>& su = route_.sample_parameters();
    const std::span<const double> knots = route_.interior_knots();
    const std::size_t nc = ws.control_.size();
    const Vec3 start_direction = ws.control_[3] - ws.control_[0];
    const Vec3 end_direction = ws.control_[nc - 1] - ws.control_[nc - 4];
    // The whole curve lies in the convex hull of its control points (exact doubles, weights >= 0
    // summing to 1): its z between theirs, with no rounding slack (a route along the surface, its
    // control points at z = 0, is not taken for one above it).
    double control_z_lo = kInf, control_z_hi = -kInf;
    for (const Vec3& c : ws.control_) {
      control_z_lo = std::min(control_z_lo, c.z);
      control_z_hi = std::max(control_z_hi, c.z);
    }
    std::size_t k = 0;
    for (std::size_t leg = 0; leg + 1 < ns; ++leg) {
      std::size_t n = 0;
      ws.break_u_[n] = su[leg];
      ws.break_point_[n] = pts[leg];
      ws.break_first_[n++] = ws.first_derivative_[leg];
      while (k < knots.size() && knots[k] <= su[leg]) ++k;
      for (std::size_t m = k; m < knots.size() && knots[m] < su[leg + 1]; ++m) {
        ws.break_u_[n] = knots[m];
        ws.break_point_[n] = ws.knot_points_[m];
        ws.break_first_[n++] = ws.knot_first_[m];
      }
      ws.break_u_[n] = su[leg + 1];
      ws.break_point_[n] = pts[leg + 1];
      ws.break_first_[n++] = ws.first_derivative_[leg + 1];
      const evaluation_detail::CurveLegBounds b = evaluation_detail::curve_leg_bounds(
          std::span<const double>(ws.break_u_.data(), n), std::span<const Vec3>(ws.break_point_.data(), n),
          std::span<const Vec3>(ws.break_first_.data(), n), knots.front(), knots.back(), start_direction,
          end_direction);
      double* out = &ws.curve_legs_[6 * leg];
      // The limit holds for the plan view's curvature too, which is at most the 3-D one times
      // (1 + tan^2 pitch)^(3/2) (docs/certification.md, "Turning radius"); the relative 1e-9 covers
      // the rounding of this product as it does the bound's (curve_checks.hpp).
      const double tan_sq = b.tan_pitch_hi * b.tan_pitch_hi;
      out[0] = b.curvature_hi > 0.0 ? b.curvature_hi * std::sqrt(1.0 + tan_sq) * (1.0 + tan_sq) * (1.0 + 1e-9)
                                    : b.curvature_hi;
      out[1] = b.tan_pitch_hi;
      out[2] = std::max(b.z_lo_m, control_z_lo);
      out[3] = std::min(b.z_hi_m, control_z_hi);
      out[4] = b.deviation_xy_m;
      out[5] = b.deviation_z_m;
    }
  };
  // The seabed allowance of a leg (curve mode): the curve's clearance is at least the leg's minus
  // deviation_z + G deviation_xy, G the largest slope of the cells the leg's box widened by
  // deviation_xy meets. `lo`: the leg's current lower clearance bound. Where even the grid's largest
  // slope cannot bring the leg below the margin, that slope is used instead of the cells' (no cell
  // loop): such a leg is clear either way, and every decision of the margin pass about it (no walk
  // in a search; in a report a walk only if it can be the minimum, by known_hi) is the same.
  auto seabed_allowance = [&](std::size_t leg, double lo) {
    const double* b = &ws.curve_legs_[6 * leg];
    const double global = round_up(b[5] + round_up(seabed_max_slope_ * b[4]));
    if (lo >= round_up(options_.clearance_margin_m + global)) return global;
    const Vec3& p = pts[leg];
    const Vec3& q = pts[leg + 1];
    const double w = b[4];
    std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0;
    double slope = seabed_max_slope_;
    if (evaluation_detail::cell_range(seabed.origin_x_m, seabed.inverse_spacing_x, seabed.nx, seabed.node_x_m,
                                      std::min(p.x, q.x) - w, std::max(p.x, q.x) + w, i0, i1) &&
        evaluation_detail::cell_range(seabed.origin_y_m, seabed.inverse_spacing_y, seabed.ny, seabed.node_y_m,
                                      std::min(p.y, q.y) - w, std::max(p.y, q.y) + w, j0, j1)) {
      slope = 0.0;
      const std::size_t cells_x = seabed.nx - 1;
      for (std::size_t j = j0; j <= j1; ++j) {
        for (std::size_t i = i0; i <= i1; ++i) slope = std::max(slope, seabed_cell_slope_[j * cells_x + i]);
      }
    }
    // else: the widened box leaves the grid, where the seabed is not defined; the grid's largest
    // slope stands in (docs/evaluator.md "Between the samples", limits).
    return round_up(b[5] + round_up(slope * b[4]));
  };
  // The curve's own violations, after the sampled turning check (in that place for both purposes):
  // its curvature, and its pitch and depth where the leg and its samples do not violate them already.
  auto curve_violations = [&](auto&& emit) {
    const double radius = options_.min_turning_radius_m;
    const double tan_limit = pitch_limited ? std::tan(max_pitch_rad) : kInf;
    for (std::size_t leg = 0; leg + 1 < ns; ++leg) {
      const Vec3& p = pts[leg];
      const Vec3& q = pts[leg + 1];
      if (p == q) continue;
      const double* b = &ws.curve_legs_[6 * leg];
      if (radius > 0.0 && b[0] * radius > 1.0) {
        // Amounts are capped where C' may vanish (curvature +inf): 100 times the limit.
        emit(ConstraintKind::turning_radius, leg, std::min(b[0], 100.0 / radius) - 1.0 / radius);
      }
      // The leg's own pitch within the limit: |dz| <= tan(limit) |d_xy|, compared squared.
      const double dx = q.x - p.x, dy = q.y - p.y, dz = q.z - p.z;
      if (pitch_limited && b[1] > tan_limit && dz * dz <= tan_limit * tan_limit * (dx * dx + dy * dy)) {
        emit(ConstraintKind::pitch_limit, leg, std::atan(std::min(b[1], 1e12)) - max_pitch_rad);
      }
      const double deepest = -b[2];
      if (deepest > options_.max_operating_depth_m && -p.z <= options_.max_operating_depth_m &&
          -q.z <= options_.max_operating_depth_m) {
        emit(ConstraintKind::max_operating_depth, leg, deepest - options_.max_operating_depth_m);
      }
      const double shallowest = -b[3];
      if (shallowest < options_.min_depth_m && -p.z >= options_.min_depth_m && -q.z >= options_.min_depth_m) {
        emit(ConstraintKind::min_depth, leg, options_.min_depth_m - shallowest);
      }
    }
  };
  // ---- seabed clearance, pass 2: the kernel's exact walk where it can matter ----
  // A leg whose cheap lower bound is at least the margin and at least the smallest upper bound
  // known for any leg's clearance can neither violate the margin nor be the leg of minimum
  // clearance: its cheap enclosure is kept. Every other leg gets the kernel's exact
  // vertical_clearance. A report first walks the leg of the lowest cheap lower bound (the likeliest
  // minimum): its exact upper bound usually lowers the threshold far below the cheap ones, and every
  // walk lowers it further, so the legs skipped still satisfy lo >= threshold >= the exact minimum's
  // upper bound and min_clearance_m is the same enclosure as with every leg walked.
  // For the search, only the margin counts: a leg that cannot violate it changes neither
  // feasibility nor the CV, and min(lo), min(hi) over the legs' enclosures still enclose the
  // minimum clearance. A leg that the node bound leaves undecided first gets the bound of the
  // triangles' planes (seabed_bound.hpp), which usually decides it. A leg whose cheap UPPER bound is
  // below the margin violates it for certain, so the search skips its walk too and measures the
  // violation by the cheap lower bound: the same violations (kinds and legs) and feasibility as a
  // report, with amounts that are upper bounds of the exact shortfalls (docs/evaluator.md "Seabed
  // clearance", the search CV and the plane bound).
  // `emit(kind, leg, amount)` receives its violations: record() for a report, the deferred list for
  // a search, which runs this pass before the leg loop.
  auto seabed_margin_pass = [&](auto&& emit) {
    if (!have_seabed) return;
    const double margin = options_.clearance_margin_m;
    double known_hi = cheap_upper;  // smallest upper bound of some leg's minimum clearance so far
    // Returns false when the kernel refuses the leg (recorded by the caller as outside_bathymetry).
    auto walk = [&](std::size_t leg) {
      LegRecord& rec = ws.legs_[leg];
      const Expected<VerticalClearance> vc = vertical_clearance(guard, *env.seabed, Segment3{pts[leg], pts[leg + 1]});
      if (!vc) return false;
      rec.clearance_m = vc->min_clearance_m;
      rec.clearance_exact = true;
      known_hi = std::min(known_hi, rec.clearance_m.hi());
      return true;
    };
    if (!search) {
      const std::size_t lowest = cheap_lowest_leg;
      if (lowest != ns && ws.legs_[lowest].clearance_m.lo() < std::max(margin, known_hi)) {
        // walked already; a refused walk is retried (and recorded) in leg order below
        if (walk(lowest)) ws.needs_exact_clearance_[lowest] = 2;
      }
    }
    for (std::size_t leg = 0; leg + 1 < ns; ++leg) {
      LegRecord& rec = ws.legs_[leg];
      const unsigned char need = ws.needs_exact_clearance_[leg];
      if (need == 0) continue;
      ws.needs_exact_clearance_[leg] = 0;
      // The chord's margin, raised by the curve's allowance in BetweenSamples::curve.
      const double leg_margin = curve_mode ? round_up(margin + seabed_allowance(leg, rec.clearance_m.lo())) : margin;
      if (need == 1) {
        double skip_above = search ? leg_margin : std::max(leg_margin, known_hi);
        // A leg the node bound leaves undecided first gets the bound of the triangles' planes
        // (seabed_bound.hpp; docs/evaluator.md §5, "the plane bound"), whose upper bound is the
        // clearance at the leg's lower end point. It is widened by a slack ten times the kernel's
        // own tightness target, so that it also holds the enclosure the kernel's walk gives. A
        // search asks it to decide the margin as a report does; a report asks it whether the leg
        // can be the minimum or violate the margin at all, and walks the leg only if it can: a
        // leg whose plane bound is at least max(margin, known_hi) is skipped by the argument above
        // (its cheap lower bound is only tighter), so the violations, their amounts and the
        // minimum stay those of a walk of every leg (Evaluator.SearchPurposeChanges... compares).
        const bool undecided = search ? rec.clearance_m.lo() < leg_margin && !(rec.clearance_m.hi() < leg_margin)
                                      : rec.clearance_m.lo() < skip_above;
        if (undecided) {
          // The leg lies over the grid, in the cells pass 1 found.
          const Vec3& p = pts[leg];
          const Vec3& q = pts[leg + 1];
          const std::size_t* range = &ws.leg_seabed_cells_[4 * leg];
          const std::size_t i0 = range[0], i1 = range[1], j0 = range[2], j1 = range[3];
          const evaluation_detail::PlaneClearanceBound planes = evaluation_detail::plane_clearance_bound(
              seabed, env.seabed->exact_node_differences(), p, q, i0, i1, j0, j1);
          const double slack = evaluation_detail::plane_bound_slack_m(p.z, q.z, planes.lo);
          rec.clearance_m = Interval(std::max(rec.clearance_m.lo(), round_down(planes.lo - slack)),
                                     std::min(rec.clearance_m.hi(), round_up(planes.hi + slack)));
          // The widened upper bound is at least the kernel's (the slack's guarantee), so it may
          // lower the threshold as a walk's upper bound does.
          if (!search) known_hi = std::min(known_hi, rec.clearance_m.hi());
        }
        if (!search) skip_above = std::max(leg_margin, known_hi);
        const bool certainly_short = search && rec.clearance_m.hi() < leg_margin;
        if (certainly_short) {
          // Not walked: the amount comes from this cheap lower bound, which the kernel's lower bound
          // (what a report walks) may undercut by a few ulps of its own rounding (seen on Paria). The
          // same slack as the plane bound's, ten times the kernel's tightness target, keeps the
          // search's amount at least the report's (docs/evaluator.md §5, "the plane bound").
          const double slack = evaluation_detail::plane_bound_slack_m(pts[leg].z, pts[leg + 1].z, rec.clearance_m.lo());
          rec.clearance_m = Interval(round_down(rec.clearance_m.lo() - slack), rec.clearance_m.hi());
        }
        if (rec.clearance_m.lo() < skip_above && !certainly_short && !walk(leg)) {
          emit(ConstraintKind::outside_bathymetry, leg, 1.0);
          rec.clearance_m = Interval(-kInf, kInf);
          clear_lo = -kInf;
          continue;
        }
      }
      clear_lo = std::min(clear_lo, rec.clearance_m.lo());
      clear_hi = std::min(clear_hi, rec.clearance_m.hi());
      if (rec.clearance_m.lo() < leg_margin) {
        emit(ConstraintKind::seabed_clearance, leg, leg_margin - rec.clearance_m.lo());
      }
    }
  };
  // ---- a search's early verdict: is the route already infeasible? ----
  // The optimisers never read the objectives of an infeasible route (docs/optimiser.md,
  // "Infeasible individuals"), so a search leaves them out once it knows of a violation: the danger
  // pass is skipped, and so are the time bounds of each later leg whose cells are all quiet (valid,
  // current at most V / 2: passable in every realisation, so the leg adds no record). To know
  // early, a search runs the seabed margin pass and the turning check before the time pass, keeps
  // their violations aside and records them at their usual places (after the leg loop, and last):
  // the violation list and the CV (a rounded sum in record order) are bit for bit those of the
  // usual order. docs/evaluator.md §5, "Infeasible routes in the search".
  const bool may_skip = search && options_.search_skips_infeasible_objectives;
  std::size_t deferred = 0;
  std::size_t deferred_seabed = 0;
  auto defer = [&](ConstraintKind kind, std::size_t leg, double amount) {
    if (deferred < ws.deferred_.size()) ws.deferred_[deferred++] = {kind, leg, amount};
  };
  evaluation_detail::ShapeSummary shape;
  if (search) {
    if (curve_mode) curve_pass();
    seabed_margin_pass(defer);
    deferred_seabed = deferred;
    if (!derivatives_ready) route_.sample_derivatives(ws.control_, ws.first_derivative_, ws.second_derivative_);
    shape = evaluation_detail::shape_pass(pts, ws.first_derivative_, ws.second_derivative_, options_, purpose,
                                          [&](std::size_t s, double amount) { defer(ConstraintKind::turning_radius, s, amount); });
    if (curve_mode) curve_violations(defer);
  }
  // Point constraints recorded, pass 1 finding a leg off the bathymetry (clear_lo = -inf), or a
  // deferred violation; the leg loop adds its own records as it goes.
  bool skip_objectives = may_skip && (r.violation_count > 0 || clear_lo == -kInf || deferred > 0);
  const bool may_skip_time = may_skip && !quiet_cells_.empty();
  // Whether every cell a leg's walk can visit is quiet: the walk stays in the index box between the
  // end points' cells on each axis (plus the neighbour of a leg lying on an edge). Larger boxes are
  // walked as usual.
  auto quiet_leg_cells = [&](const AxisCells* axes) {
    std::ptrdiff_t lo[3];
    std::ptrdiff_t hi[3];
    std::size_t volume = 1;
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(axes[a].start, axes[a].end);
      hi[a] = std::max(axes[a].start, axes[a].end) + (axes[a].both_sides ? 1 : 0);
      volume *= static_cast<std::size_t>(hi[a] - lo[a] + 1);
    }
    if (volume > 64) return false;
    for (std::ptrdiff_t k = lo[2]; k <= hi[2]; ++k) {
      for (std::ptrdiff_t j = lo[1]; j <= hi[1]; ++j) {
        for (std::ptrdiff_t i = lo[0]; i <= hi[0]; ++i) {
          if (quiet_cells_[currents_.index(static_cast<std::size_t>(i), static_cast<std::size_t>(j),
                                           static_cast<std::size_t>(k))] == 0) {
            return false;
          }
        }
      }
    }
    return true;
  };
  for (std::size_t leg = 0; leg + 1 < ns; ++leg) {
    const Vec3& p = pts[leg];
    const Vec3& q = pts[leg + 1];
    LegRecord& rec = ws.legs_[leg];
    rec.arrival_s = Interval(time_lo, time_hi);
    rec.pieces = 0;
    if (p == q) {
      rec.time_s = Interval(0.0);
      if (!search) seabed_pass1(leg);
      continue;
    }
    const LegFrame lf = make_leg_frame(p, q);
    length += lf.length_m;

    // Pitch |dz| <= tan(max) |d_h|: a violation unless proven within the limit.
    if (pitch_limited) {
      // The upper end of abs(dz) - tan * horizontal as the interval operators compute it: with
      // both factors >= 0 the product's lower end is round_down(tan- h-) (tan_max_pitch_ > 0 by
      // construction, horizontal_m >= 0), so the decision is the interval expression's.
      const double excess_hi =
          tan_max_pitch_.lo() >= 0.0
              ? round_up(std::max(-lf.dz.lo(), lf.dz.hi()) - round_down(tan_max_pitch_.lo() * lf.horizontal_m.lo()))
              : (abs(lf.dz) - tan_max_pitch_ * lf.horizontal_m).hi();
      if (excess_hi > 0.0) {
        const double pitch = std::atan2(std::fabs(q.z - p.z), lf.horizontal_m.midpoint());
        record(r, ConstraintKind::pitch_limit, leg, std::max(0.0, pitch - max_pitch_rad));
      }
    }

    // ---- navigation time: split at the cell boundaries (docs/evaluator.md "Cell coverage") ----
    skip_objectives = skip_objectives || (may_skip && r.violation_count > 0);  // this or an earlier leg's records
    double leg_lo = 0.0;
    double leg_hi = 0.0;
    const std::ptrdiff_t* cells_p = point_cells + 3 * leg;
    const AxisCells axes[3] = {
        evaluation_detail::locate_axis_from_points(xe, p.x, q.x, cells_p[0], cells_p[3]),
        evaluation_detail::locate_axis_from_points(ye, p.y, q.y, cells_p[1], cells_p[4]),
        evaluation_detail::locate_axis_from_points(ze, p.z, q.z, cells_p[2], cells_p[5])};
    if (!axes[0].inside || !axes[1].inside || !axes[2].inside) {
      record(r, ConstraintKind::outside_current_grid, leg, 1.0);
      leg_hi = kInf;
    } else if (skip_objectives && may_skip_time && quiet_leg_cells(axes)) {
      leg_hi = kInf;  // not bounded: the route is infeasible already and this leg adds no record
    } else {
      const double pa[3] = {p.x, p.y, p.z};
      const double qa[3] = {q.x, q.y, q.z};
      auto* crossing = ws.crossings_.data();
      std::size_t nc = 0;
      for (int a = 0; a < 3; ++a) {
        const AxisCells& c = axes[a];
        if (c.end == c.start) continue;
        // t = (edge - p) / (q - p) in three correctly rounded operations: for the exact t in
        // (0, 1) the computed value is within 3.4e-16 of it, so +-1e-15 encloses it
        // (docs/evaluator.md, "Crossing parameters").
        const double denom = qa[a] - pa[a];
        const std::vector<double>& e = *edges[a];
        const std::int8_t step = c.end > c.start ? 1 : -1;
        std::ptrdiff_t first = step > 0 ? c.start + 1 : c.start;
        const std::ptrdiff_t count = step > 0 ? c.end - c.start : c.start - c.end;
        for (std::ptrdiff_t n = 0; n < count; ++n, first += step) {
          const double t = (e[static_cast<std::size_t>(first)] - pa[a]) / denom;
          crossing[nc++] = {std::max(0.0, t - 1e-15), std::min(1.0, t + 1e-15), static_cast<std::int8_t>(a), step};
        }
      }
      sort_crossings(crossing, nc);

      bool impassable = false;
      bool invalid = false;
      SnapshotSpan span{0, 0};
      // Bounds over the box of cells [lo3, hi3], added for the parameter ranges: the shrunk range
      // for T- (the piece certainly lies in the box) and the extended one for T+ (covers the
      // slivers of uncertain crossing parameters on both sides).
      // The leg's pieces are queued and their cells' ground-speed bounds computed in one loop
      // (flush), then reduced piece by piece in the walk's order: the same operations in the same
      // order as bounding each piece when the walk reaches it, so bit-identical, but the bounds of
      // consecutive cells no longer wait on the walk's branches and the time sums in between, and
      // the processor overlaps them (docs/evaluator.md section 10).
      // Bounds over the box of cells [lo3, hi3], added for the parameter ranges: the shrunk range
      // for T- (the piece certainly lies in the box) and the extended one for T+ (covers the
      // slivers of uncertain crossing parameters on both sides).
      auto* const queued = ws.queued_pieces_.data();
      auto* const cells = ws.queued_cells_.data();
      auto* const bounds = ws.queued_bounds_.data();
      const std::size_t cell_capacity = ws.queued_cells_.size();
      std::size_t queued_count = 0;
      std::size_t cell_count = 0;
      // The bounds of cells[0, count).
      auto bound_cells = [&](std::size_t count) {
        for (std::size_t n = 0; n < count; ++n) {
          const CurrentBoxTrig& cell = time_varying ? currents_.trig_over(cells[n], span, scratch) : currents_.trig(cells[n]);
          bounds[n].valid = cell.valid;
          if (cell.valid) bounds[n].speed = evaluation_detail::ground_speed_bounds_fast_first(lf, cell, V, v_sq);
        }
      };
      // The extremes over a piece's cells, folded in the cells' order (k, j, i).
      struct PieceExtremes {
        double g_max = 0.0;
        double g_min = kInf;
        bool all_passable = true;
        bool any_valid = false;
      };
      auto fold_cells = [&](std::size_t first, std::size_t count, PieceExtremes& x) {
        for (std::size_t c = first; c < first + count; ++c) {
          if (!bounds[c].valid) {
            invalid = true;
            continue;
          }
          x.any_valid = true;
          const GroundSpeedBounds& g = bounds[c].speed;
          x.g_max = std::max(x.g_max, g.max_upper_mps);
          if (g.all_passable) {
            x.g_min = std::min(x.g_min, g.min_lower_mps);
          } else {
            x.all_passable = false;
          }
        }
      };
      // The piece's share of the leg's time bounds.
      auto finish_piece = [&](const EvaluatorWorkspace::QueuedPiece& piece, const PieceExtremes& x) __attribute__((always_inline)) {
        ++rec.pieces;
        if (piece.lower_too && x.any_valid) {
          // The lower end of Interval(b) - Interval(a), written out (a, b in [0, 1]).
          const double len = round_down(piece.shrunk_b - piece.shrunk_a);
          if (len > 0.0) {
            leg_lo = x.g_max <= kMinimumGroundSpeed_mps
                         ? kInf
                         : round_down(leg_lo + round_down(round_down(len * lf.length_m.lo()) / x.g_max));
          }
        }
        if (!x.all_passable) impassable = true;
        if (!x.all_passable || !x.any_valid) {
          leg_hi = kInf;
        } else {
          const double len = round_up(piece.ext_b - piece.ext_a);  // the upper end, likewise
          // All factors are positive: (len L+) / g-, each step rounded up.
          leg_hi = round_up(leg_hi + round_up(round_up(len * lf.length_m.hi()) / x.g_min));
        }
      };
      auto flush = [&]() {
        bound_cells(cell_count);
        for (std::size_t n = 0; n < queued_count; ++n) {
          PieceExtremes x;
          fold_cells(queued[n].first_cell, queued[n].cell_count, x);
          finish_piece(queued[n], x);
        }
        queued_count = 0;
        cell_count = 0;
      };
      auto add_piece = [&](const std::ptrdiff_t* lo3, const std::ptrdiff_t* hi3, double shrunk_a, double shrunk_b,
                           double ext_a, double ext_b, bool lower_too) __attribute__((always_inline)) {
        const auto extent = [&](int a) { return static_cast<std::size_t>(hi3[a] - lo3[a] + 1); };
        const std::size_t volume = extent(0) * extent(1) * extent(2);
        const EvaluatorWorkspace::QueuedPiece piece{shrunk_a, shrunk_b, ext_a, ext_b, cell_count, volume, lower_too};
        if (volume > cell_capacity) {
          // A box of more cells than the buffer holds (crossings of many edges whose parameters
          // cannot be ordered): after the queued pieces, its cells in buffer-sized parts.
          flush();
          PieceExtremes x;
          std::size_t filled = 0;
          for (std::ptrdiff_t k = lo3[2]; k <= hi3[2]; ++k) {
            for (std::ptrdiff_t j = lo3[1]; j <= hi3[1]; ++j) {
              for (std::ptrdiff_t i = lo3[0]; i <= hi3[0]; ++i) {
                cells[filled++] = currents_.index(static_cast<std::size_t>(i), static_cast<std::size_t>(j),
                                                  static_cast<std::size_t>(k));
                if (filled == cell_capacity) {
                  bound_cells(filled);
                  fold_cells(0, filled, x);
                  filled = 0;
                }
              }
            }
          }
          bound_cells(filled);
          fold_cells(0, filled, x);
          finish_piece(piece, x);
          return;
        }
        if (queued_count == ws.queued_pieces_.size() || cell_count + volume > cell_capacity) {
          flush();
          queued[queued_count++] = {shrunk_a, shrunk_b, ext_a, ext_b, 0, volume, lower_too};
        } else {
          queued[queued_count++] = piece;
        }
        if (volume == 1) {  // the usual piece
          cells[cell_count++] = currents_.index(static_cast<std::size_t>(lo3[0]), static_cast<std::size_t>(lo3[1]),
                                                static_cast<std::size_t>(lo3[2]));
          return;
        }
        for (std::ptrdiff_t k = lo3[2]; k <= hi3[2]; ++k) {
          for (std::ptrdiff_t j = lo3[1]; j <= hi3[1]; ++j) {
            for (std::ptrdiff_t i = lo3[0]; i <= hi3[0]; ++i) {
              cells[cell_count++] = currents_.index(static_cast<std::size_t>(i), static_cast<std::size_t>(j),
                                                    static_cast<std::size_t>(k));
            }
          }
        }
      };

      const std::ptrdiff_t side[3] = {axes[0].both_sides ? 1 : 0, axes[1].both_sides ? 1 : 0,
                                      axes[2].both_sides ? 1 : 0};
      // Each walk of the leg (repeated as a time-varying span widens) starts from nothing.
      auto start_walk = [&]() __attribute__((always_inline)) {
        leg_lo = 0.0;
        leg_hi = 0.0;
        impassable = false;
        invalid = false;
        rec.pieces = 0;
      };
      // The walk over the leg's pieces with the boxes of `span` (docs/evaluator.md "Cell coverage").
      auto walk = [&]() __attribute__((always_inline)) {
        start_walk();
        std::ptrdiff_t cell[3] = {axes[0].start, axes[1].start, axes[2].start};
        double prev_lo = 0.0;
        double prev_hi = 0.0;
        std::size_t idx = 0;
        while (idx < nc) {
          double group_lo = crossing[idx].lo;
          double group_hi = crossing[idx].hi;
          std::size_t end = idx + 1;
          while (end < nc && crossing[end].lo <= group_hi) {
            group_hi = std::max(group_hi, crossing[end].hi);
            ++end;
          }
          const std::ptrdiff_t hi3[3] = {cell[0] + side[0], cell[1] + side[1], cell[2] + side[2]};
          add_piece(cell, hi3, prev_hi, group_lo, prev_lo, group_hi, true);
          std::ptrdiff_t after[3] = {cell[0], cell[1], cell[2]};
          for (std::size_t n = idx; n < end; ++n) after[crossing[n].axis] += crossing[n].step;
          if (end - idx >= 2) {
            // Crossings whose parameters cannot be ordered: any order of the steps is possible, so
            // the window gets the worst speed over the whole index box between the two cells.
            std::ptrdiff_t blo[3];
            std::ptrdiff_t bhi[3];
            for (int a = 0; a < 3; ++a) {
              blo[a] = std::min(cell[a], after[a]);
              bhi[a] = std::max(cell[a], after[a]) + side[a];
            }
            add_piece(blo, bhi, group_lo, group_hi, group_lo, group_hi, false);
          }
          cell[0] = after[0];
          cell[1] = after[1];
          cell[2] = after[2];
          prev_lo = group_lo;
          prev_hi = group_hi;
          idx = end;
        }
        const std::ptrdiff_t hi3[3] = {cell[0] + side[0], cell[1] + side[1], cell[2] + side[2]};
        add_piece(cell, hi3, prev_hi, 1.0, prev_lo, 1.0, true);
        flush();
      };
      // The usual leg: no end point on an interior edge, and every crossing parameter range apart
      // from the next (all groups of the walk single crossings), so that its pieces are single
      // cells, one after each crossing. Bounded cell by cell as the walk reaches it, without the
      // queue: the same cells, pieces and operations in the same order as walk()
      // (OrderedLegFastPath.* compares every record). Most legs are such legs; the queue's benefit
      // (bounds that do not wait on the walk's branches) does not make up for its own cost here.
      bool ordered = options_.ordered_leg_fast_path && side[0] == 0 && side[1] == 0 && side[2] == 0;
      for (std::size_t n = 0; ordered && n + 1 < nc; ++n) ordered = crossing[n + 1].lo > crossing[n].hi;
      auto walk_ordered = [&]() __attribute__((always_inline)) {
        start_walk();
        const std::ptrdiff_t stride[3] = {1, static_cast<std::ptrdiff_t>(xe.size() - 1),
                                          static_cast<std::ptrdiff_t>((xe.size() - 1) * (ye.size() - 1))};
        std::ptrdiff_t cell_index = static_cast<std::ptrdiff_t>(currents_.index(
            static_cast<std::size_t>(axes[0].start), static_cast<std::size_t>(axes[1].start),
            static_cast<std::size_t>(axes[2].start)));
        double shrunk_a = 0.0;
        double ext_a = 0.0;
        for (std::size_t n = 0; n <= nc; ++n) {
          const double shrunk_b = n < nc ? crossing[n].lo : 1.0;
          const double ext_b = n < nc ? crossing[n].hi : 1.0;
          const auto c = static_cast<std::size_t>(cell_index);
          const CurrentBoxTrig& cell = time_varying ? currents_.trig_over(c, span, scratch) : currents_.trig(c);
          PieceExtremes x;
          if (!cell.valid) {
            invalid = true;
          } else {
            x.any_valid = true;
            const GroundSpeedBounds g = evaluation_detail::ground_speed_bounds_fast_first(lf, cell, V, v_sq);
            x.g_max = std::max(x.g_max, g.max_upper_mps);
            if (g.all_passable) {
              x.g_min = std::min(x.g_min, g.min_lower_mps);
            } else {
              x.all_passable = false;
            }
          }
          finish_piece(EvaluatorWorkspace::QueuedPiece{shrunk_a, shrunk_b, ext_a, ext_b, 0, 1, true}, x);
          if (n < nc) {
            cell_index += crossing[n].step * stride[crossing[n].axis];
            shrunk_a = crossing[n].hi;
            ext_a = crossing[n].lo;
          }
        }
      };
      auto walk_leg = [&]() __attribute__((always_inline)) {
        if (ordered) {
          walk_ordered();
        } else {
          walk();
        }
      };
      if (!time_varying) {
        walk_leg();
      } else {
        // Time-varying currents (docs/evaluator.md "Time-varying currents"): the leg is entered
        // during `entry` and left by entry.hi + T+_leg; its boxes are the hulls over the snapshots
        // that can be in force in [entry.lo, entry.hi + T+_leg]. T+_leg depends on those boxes, so
        // the span is widened until it holds the exit bound (at most nt walks). If T+_leg is
        // infinite the vehicle may stay on the leg for ever: every later snapshot is included, so
        // that T-_leg (from the fastest box) stays a lower bound.
        const Interval entry(round_down(depart_at_s + time_lo), round_up(depart_at_s + time_hi));
        span = currents_.snapshots_over(entry);
        const std::size_t last_snapshot = currents_.snapshot_count() - 1;
        for (;;) {
          walk_leg();
          if (!(leg_hi < kInf)) {
            if (span.last == last_snapshot) break;
            span.last = last_snapshot;
            continue;
          }
          const SnapshotSpan reach =
              currents_.snapshots_over(Interval(entry.lo(), round_up(entry.hi() + leg_hi)));
          if (reach.last <= span.last) break;
          span.last = reach.last;
        }
      }
      if (invalid) record(r, ConstraintKind::invalid_current_cell, leg, 1.0);
      if (impassable) record(r, ConstraintKind::impassable_leg, leg, 1.0);
    }
    // Likewise a leg's own T-: a piece whose length product underflows to 0 (a leg of a few
    // hundred ulps, interval frame) rounds down to -DBL_MIN.
    leg_lo = std::max(0.0, leg_lo);
    rec.time_s = Interval(leg_lo, leg_hi);
    // The route's time is never negative: legs that add nothing to T- (off the current grid,
    // skipped) would otherwise take the outward-rounded sum a DBL_MIN below zero each (the fuzz
    // harness saw T- = -2.2e-306). Clamping at 0 keeps the enclosure and changes no sum that is
    // positive.
    time_lo = std::max(0.0, round_down(time_lo + leg_lo));
    time_hi = round_up(time_hi + leg_hi);

    // Pass 1 of the seabed clearance (before this loop for a search); its verdict "not over the
    // grid" is recorded here, in the leg order of the other records.
    if (!search) seabed_pass1(leg);
    if (ws.leg_outside_bathymetry_[leg] != 0) record(r, ConstraintKind::outside_bathymetry, leg, 1.0);
  }

  if (search) {
    for (std::size_t n = 0; n < deferred_seabed; ++n) record(r, ws.deferred_[n].kind, ws.deferred_[n].leg, ws.deferred_[n].amount);
  } else {
    if (curve_mode) curve_pass();
    seabed_margin_pass([&](ConstraintKind kind, std::size_t leg, double amount) { record(r, kind, leg, amount); });
  }

  // ---- mesh seabed / structures: the kernel's certified distance (mesh_clearance.hpp) ----
  if (env.seabed_mesh) {
    evaluation_detail::mesh_clearance_pass(
        guard, *env.seabed_mesh, env.start, std::span<const Vec3>(pts.data(), ns),
        std::span<LegRecord>(ws.legs_.data(), ns - 1), options_.clearance_margin_m, clear_lo, clear_hi,
        [&](ConstraintKind kind, std::size_t leg, double amount) { record(r, kind, leg, amount); });
  }
  if (time_lo == kInf) time_lo = DBL_MAX;  // keep lo <= hi and a closed enclosure of +inf
  r.time_s = Interval(time_lo, time_hi);
  r.length_m = length;
  r.min_clearance_m = Interval(clear_lo, clear_hi);

  skip_objectives = skip_objectives || (may_skip && r.violation_count > 0);  // the mesh pass's records
  // ---- danger (docs/design/algorithms.md#sec-6): per hazard, the closest leg, rigorously ----
  double bmin[3] = {kInf, kInf, kInf};
  double bmax[3] = {-kInf, -kInf, -kInf};
  double magnitude = 0.0;
  for (const Vec3& p : pts) {
    const double c[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) {
      bmin[a] = std::min(bmin[a], c[a]);
      bmax[a] = std::max(bmax[a], c[a]);
      magnitude = std::max(magnitude, std::fabs(c[a]));
    }
  }
  double danger_lo = 0.0;
  double danger_hi = 0.0;
  bool legs_prepared = false;
  for (const Hazard& hz : skip_objectives ? std::span<const Hazard>() : std::span<const Hazard>(env.hazards)) {
    const Vec3& o = hz.centre;
    const double reach = hz.l_max_m + hz.uncertainty_radius_m;
    // Pruning tolerance: far above the rounding error of the plain distances (docs/evaluator.md).
    const double tol = 1e-6 + 1e-11 * std::max({magnitude, std::fabs(o.x), std::fabs(o.y), std::fabs(o.z)});
    const double oc[3] = {o.x, o.y, o.z};
    double box_sq = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = std::max({bmin[a] - oc[a], 0.0, oc[a] - bmax[a]});
      box_sq += d * d;
    }
    if (std::sqrt(box_sq) > reach + tol) continue;  // H = 0 for every source position
    if (!legs_prepared) {
      for (std::size_t leg = 0; leg + 1 < ns; ++leg) {
        const Vec3 v = pts[leg + 1] - pts[leg];
        const double vv = dot(v, v);
        ws.leg_vector_[leg] = v;
        ws.leg_inverse_squared_length_[leg] = vv > 0.0 ? 1.0 / vv : 0.0;
      }
      // Bounding boxes of blocks of kDangerBlockLegs consecutive legs (their sample points).
      for (std::size_t b = 0; b * kDangerBlockLegs + 1 < ns; ++b) {
        double* bb = &ws.danger_block_box_[6 * b];
        bb[0] = bb[1] = bb[2] = kInf;
        bb[3] = bb[4] = bb[5] = -kInf;
        for (std::size_t k = b * kDangerBlockLegs; k <= std::min(ns - 1, (b + 1) * kDangerBlockLegs); ++k) {
          const double c[3] = {pts[k].x, pts[k].y, pts[k].z};
          for (int a = 0; a < 3; ++a) {
            bb[a] = std::min(bb[a], c[a]);
            bb[3 + a] = std::max(bb[3 + a], c[a]);
          }
        }
      }
      legs_prepared = true;
    }
    // Blocks are visited nearest box first. The plain distances of the legs of a block are not
    // computed when its box is farther than the hazard's reach (such legs have H = 0 for every
    // source position: the same test and tolerance as the route's box above) or farther than the
    // best leg so far plus 3 tol (its legs then lie beyond best + 2 tol, the candidate limit
    // below, with the margin tol >> rounding). Those legs are left out of the candidates
    // (distance +inf); the best distance, the candidates and so [H-, H+] are unchanged.
    const std::size_t blocks = (ns - 1 + kDangerBlockLegs - 1) / kDangerBlockLegs;
    std::size_t* order = ws.danger_block_order_.data();
    double* block_distance = ws.danger_block_distance_.data();
    for (std::size_t b = 0; b < blocks; ++b) {
      const double* bb = &ws.danger_block_box_[6 * b];
      double block_sq = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double d = std::max({bb[a] - oc[a], 0.0, oc[a] - bb[3 + a]});
        block_sq += d * d;
      }
      block_distance[b] = std::sqrt(block_sq);
      std::size_t at = b;  // insertion sort by distance (a dozen blocks)
      while (at > 0 && block_distance[order[at - 1]] > block_distance[b]) {
        order[at] = order[at - 1];
        --at;
      }
      order[at] = b;
    }
    double best_sq = kInf;
    std::size_t visited = 0;  // blocks order[0, visited) have their legs' distances
    for (std::size_t n = 0; n < blocks; ++n, visited = n) {
      const std::size_t b = order[n];
      if (block_distance[b] > reach + tol) break;
      if (best_sq < kInf && block_distance[b] > std::sqrt(best_sq) + 3.0 * tol) break;
      const std::size_t first = b * kDangerBlockLegs;
      const std::size_t end = std::min(ns - 1, first + kDangerBlockLegs);
      for (std::size_t leg = first; leg < end; ++leg) {
        const double d2 = evaluation_detail::plain_squared_distance(o, pts[leg], ws.leg_vector_[leg],
                                                                     ws.leg_inverse_squared_length_[leg]);
        ws.leg_distance_[leg] = d2;
        best_sq = std::min(best_sq, d2);
      }
    }
    const double best = std::sqrt(best_sq);
    if (best - tol > reach) continue;
    const double candidate = best + 2.0 * tol;
    const double candidate_sq = candidate * candidate;
    double near_lo = kInf;
    double near_hi = kInf;
    const Ball ball{o, hz.uncertainty_radius_m};
    // The candidates lie in the visited blocks (the others' legs are beyond the limit, as above);
    // the minima do not depend on the order in which the candidates are met.
    for (std::size_t n = 0; n < visited; ++n) {
      const std::size_t first = order[n] * kDangerBlockLegs;
      const std::size_t end = std::min(ns - 1, first + kDangerBlockLegs);
      for (std::size_t leg = first; leg < end; ++leg) {
        if (ws.leg_distance_[leg] > candidate_sq) continue;
        const Interval range = segment_ball_distance_range(guard, Segment3{pts[leg], pts[leg + 1]}, ball);
        near_lo = std::min(near_lo, range.lo());
        near_hi = std::min(near_hi, range.hi());
      }
    }
    danger_hi = std::max(danger_hi, evaluation_detail::danger_upper(near_lo, hz.l_min_m, hz.l_max_m));
    danger_lo = std::max(danger_lo, evaluation_detail::danger_lower(near_hi, hz.l_min_m, hz.l_max_m));
  }
  r.danger = skip_objectives ? Interval(0.0, 1.0) : Interval(danger_lo, danger_hi);
  if (skip_objectives) r.time_s = Interval(0.0, kInf);
  r.objectives_computed = !skip_objectives;

  // ---- vehicle turning limit and smoothness (plain doubles; docs/evaluator.md) ----
  if (search) {
    // Checked before the leg loop (above); its violations recorded here, in their usual place.
    for (std::size_t n = deferred_seabed; n < deferred; ++n) record(r, ws.deferred_[n].kind, ws.deferred_[n].leg, ws.deferred_[n].amount);
  } else {
    if (!derivatives_ready) route_.sample_derivatives(ws.control_, ws.first_derivative_, ws.second_derivative_);
    shape = evaluation_detail::shape_pass(pts, ws.first_derivative_, ws.second_derivative_, options_, purpose,
                                          [&](std::size_t s, double amount) { record(r, ConstraintKind::turning_radius, s, amount); });
    if (curve_mode) curve_violations([&](ConstraintKind kind, std::size_t leg, double amount) { record(r, kind, leg, amount); });
  }
  r.p1_rad = shape.p1_rad;
  r.p2_rad = shape.p2_rad;
  r.smoothness = shape.smoothness;
}

}  // namespace auvplan
