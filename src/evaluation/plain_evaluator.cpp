// Plain-double twin of the Evaluator: same model, ordinary rounding, no enclosure. It exists to
// measure what rigour costs (bench/evaluator_bench.cpp); it is not used for planning.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "evaluation/evaluator_detail.hpp"
#include "evaluation/shape_checks.hpp"

namespace auvplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::size_t plain_cell(const std::vector<double>& edges, double v, std::ptrdiff_t& hint) noexcept {
  const auto cells = static_cast<std::ptrdiff_t>(edges.size()) - 1;
  hint = std::clamp<std::ptrdiff_t>(evaluation_detail::last_at_or_below(edges, v, hint), 0, cells - 1);
  return static_cast<std::size_t>(hint);
}

// Plain-double minimum vertical clearance of p -> q over the triangulated height field: the
// clearance is linear between the crossings of the grid lines and of the cells' diagonals, so its
// minimum is at an end point or one of those crossings (the same model as the kernel's walk,
// without rounding control).
double plain_seabed_height(const HeightField& f, double x, double y) noexcept {
  const double fx = (x - f.origin_x_m()) / f.spacing_x_m();
  const double fy = (y - f.origin_y_m()) / f.spacing_y_m();
  const auto i = static_cast<std::size_t>(std::clamp(std::floor(fx), 0.0, static_cast<double>(f.nx() - 2)));
  const auto j = static_cast<std::size_t>(std::clamp(std::floor(fy), 0.0, static_cast<double>(f.ny() - 2)));
  const double u = fx - static_cast<double>(i);
  const double v = fy - static_cast<double>(j);
  const double h00 = f.node_elevation_m(i, j), h10 = f.node_elevation_m(i + 1, j);
  const double h01 = f.node_elevation_m(i, j + 1), h11 = f.node_elevation_m(i + 1, j + 1);
  return u >= v ? h00 + u * (h10 - h00) + v * (h11 - h10) : h00 + v * (h01 - h00) + u * (h11 - h01);
}

double plain_vertical_clearance(const HeightField& f, const Vec3& p, const Vec3& q) noexcept {
  const Vec3 d = q - p;
  auto clearance_at = [&](double t) {
    return p.z + t * d.z - plain_seabed_height(f, p.x + t * d.x, p.y + t * d.y);
  };
  double best = std::min(clearance_at(0.0), clearance_at(1.0));
  // Linear functions of t whose integer values are grid lines (x, y) and diagonals (x - y).
  const double gx0 = (p.x - f.origin_x_m()) / f.spacing_x_m(), gx1 = (q.x - f.origin_x_m()) / f.spacing_x_m();
  const double gy0 = (p.y - f.origin_y_m()) / f.spacing_y_m(), gy1 = (q.y - f.origin_y_m()) / f.spacing_y_m();
  const double g0[3] = {gx0, gy0, gx0 - gy0};
  const double g1[3] = {gx1, gy1, gx1 - gy1};
  for (int a = 0; a < 3; ++a) {
    if (g0[a] == g1[a]) continue;
    const double lo = std::min(g0[a], g1[a]);
    const double hi = std::max(g0[a], g1[a]);
    for (double m = std::floor(lo) + 1.0; m < hi; m += 1.0) best = std::min(best, clearance_at((m - g0[a]) / (g1[a] - g0[a])));
  }
  return best;
}

}  // namespace

PlainEvaluationResult PlainEvaluator::evaluate(std::span<const double> decision, EvaluatorWorkspace& ws,
                                               EvaluationPurpose purpose) const noexcept {
  const Evaluator& ev = *rigorous_;
  PlainEvaluationResult out;
  if (decision.size() != ev.decision_size()) {
    out.feasible = false;
    out.constraint_violation = 1e9;
    return out;
  }
  const FpEnvironmentGuard guard;  // same sampled route as the rigorous evaluator
  ev.frame_.to_local(decision, ws.free_points_);
  ev.sample_route(ws.free_points_, ws);
  const Environment& env = *ev.environment_;
  const EvaluatorOptions& opt = ev.options_;
  const CurrentModel& cm = ev.currents_;
  const std::span<const Vec3> pts = ws.points_;
  const std::size_t ns = pts.size();
  const double V = env.auv_speed_mps;
  std::size_t violations = 0;
  auto violate = [&](double normalised) {
    ++violations;
    out.constraint_violation += 1.0 + normalised;
  };
  const RegionBox& box = env.region;
  for (std::size_t s = 0; s < ns; ++s) {
    const Vec3& p = pts[s];
    const double outside = std::max({box.min_x_m - p.x, p.x - box.max_x_m, box.min_y_m - p.y, p.y - box.max_y_m,
                                     box.min_z_m - p.z, p.z - box.max_z_m, 0.0});
    if (outside > 0.0) violate(outside / 1000.0);
    const double depth = -p.z;
    if (depth > opt.max_operating_depth_m) violate((depth - opt.max_operating_depth_m) / 1000.0);
    if (depth < opt.min_depth_m) violate((opt.min_depth_m - depth) / 1000.0);
  }
  // The rigorous evaluator's skip of infeasible routes' objectives in a search (docs/evaluator.md
  // §5, "Infeasible routes in the search"), mirrored so that the two twins do the same work: a
  // violation of the points, the turning limit or the seabed margin, known before the time pass,
  // or of an earlier leg leaves out the danger and the time of legs whose cells are all quiet.
  const bool have_seabed = env.seabed.has_value();
  const bool may_skip = purpose == EvaluationPurpose::search && opt.search_skips_infeasible_objectives;
  evaluation_detail::ShapeSummary shape;
  bool shape_done = false;
  double* const leg_clearance = ws.leg_distance_.data();  // scratch: the plain clearance per leg
  bool seabed_short = false;
  if (may_skip) {
    ev.route_.sample_derivatives(ws.control_, ws.first_derivative_, ws.second_derivative_);
    shape = evaluation_detail::shape_pass(pts, ws.first_derivative_, ws.second_derivative_, opt, purpose,
                                          [&](std::size_t, double amount) { violate(amount * opt.min_turning_radius_m); });
    shape_done = true;
    for (std::size_t leg = 0; have_seabed && leg + 1 < ns; ++leg) {
      leg_clearance[leg] = plain_vertical_clearance(*env.seabed, pts[leg], pts[leg + 1]);
      seabed_short = seabed_short || leg_clearance[leg] < opt.clearance_margin_m;
    }
  }
  bool skip_objectives = may_skip && (violations > 0 || seabed_short);
  const std::vector<double>* edges[3] = {&cm.x_edges_m(), &cm.y_edges_m(), &cm.z_edges_m()};
  const double tan_pitch = opt.max_pitch_deg >= 90.0 ? kInf : std::tan(opt.max_pitch_deg * std::numbers::pi / 180.0);
  double time_lo = 0.0;
  double time_hi = 0.0;
  double length = 0.0;
  double clearance = kInf;
  std::ptrdiff_t hint[3] = {0, 0, 0};
  std::ptrdiff_t cell_hint[3] = {0, 0, 0};
  for (std::size_t leg = 0; leg + 1 < ns; ++leg) {
    const Vec3& p = pts[leg];
    const Vec3& q = pts[leg + 1];
    if (p == q) continue;
    const Vec3 d = q - p;
    const double horizontal = std::sqrt(d.x * d.x + d.y * d.y);
    const double len = std::sqrt(horizontal * horizontal + d.z * d.z);
    length += len;
    if (std::fabs(d.z) > tan_pitch * horizontal) violate(std::atan2(std::fabs(d.z), horizontal) - std::atan(tan_pitch));
    const double ex = d.x / len;
    const double ey = d.y / len;
    const double k = horizontal / len;
    const double pa[3] = {p.x, p.y, p.z};
    const double qa[3] = {q.x, q.y, q.z};
    double* bp = ws.breakpoints_.data();
    std::size_t nb = 0;
    bp[nb++] = 0.0;
    bool inside = true;
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& e = *edges[a];
      const double lo = std::min(pa[a], qa[a]);
      const double hi = std::max(pa[a], qa[a]);
      if (lo < e.front() || hi > e.back()) {
        inside = false;
        break;
      }
      if (lo == hi) continue;
      // Edges strictly inside (lo, hi): from the first above lo.
      hint[a] = evaluation_detail::last_at_or_below(e, lo, hint[a]);
      for (auto it = static_cast<std::size_t>(hint[a] + 1); it < e.size() && e[it] < hi; ++it) {
        bp[nb++] = (e[it] - pa[a]) / (qa[a] - pa[a]);
      }
    }
    if (!inside) {
      violate(0.0);
      time_hi = kInf;
      continue;
    }
    bp[nb++] = 1.0;
    auto time_pieces = [&](double* bp_, std::size_t nb_) {
      std::sort(bp_, bp_ + nb_);
      bool invalid = false;
      bool impassable = false;
      for (std::size_t n = 0; n + 1 < nb_; ++n) {
        const double t0 = bp_[n];
        const double t1 = bp_[n + 1];
        if (!(t1 > t0)) continue;
        const double tm = 0.5 * (t0 + t1);
        const std::size_t cell = cm.index(plain_cell(*edges[0], p.x + tm * d.x, cell_hint[0]),
                                          plain_cell(*edges[1], p.y + tm * d.y, cell_hint[1]),
                                          plain_cell(*edges[2], p.z + tm * d.z, cell_hint[2]));
        const PlainCurrentBox& b = cm.plain(cell);
        if (!b.valid) {
          invalid = true;
          continue;
        }
        const PlainGroundSpeed g = plain_ground_speed_extremes(ex, ey, k, b, V);
        const double piece = (t1 - t0) * len;
        time_lo += g.max_mps > kMinimumGroundSpeed_mps ? piece / g.max_mps : kInf;
        if (g.all_passable) {
          time_hi += piece / g.min_mps;
        } else {
          impassable = true;
          time_hi = kInf;
        }
      }
      if (invalid) {
        violate(0.0);
        time_hi = kInf;
      }
      if (impassable) violate(0.0);
    };
    bool quiet_leg = false;  // left unbounded by the skip
    skip_objectives = skip_objectives || (may_skip && violations > 0);
    if (skip_objectives && !ev.quiet_cells_.empty()) {
      // The end points' cells and those between them on each axis (plain cells, as below).
      std::ptrdiff_t lo3[3];
      std::ptrdiff_t hi3[3];
      for (int a = 0; a < 3; ++a) {
        std::ptrdiff_t h0 = hint[a];
        std::ptrdiff_t h1 = hint[a];
        const auto c0 = static_cast<std::ptrdiff_t>(plain_cell(*edges[a], pa[a], h0));
        const auto c1 = static_cast<std::ptrdiff_t>(plain_cell(*edges[a], qa[a], h1));
        lo3[a] = std::min(c0, c1);
        hi3[a] = std::max(c0, c1);
      }
      bool quiet = true;
      for (std::ptrdiff_t kk = lo3[2]; quiet && kk <= hi3[2]; ++kk) {
        for (std::ptrdiff_t jj = lo3[1]; quiet && jj <= hi3[1]; ++jj) {
          for (std::ptrdiff_t ii = lo3[0]; quiet && ii <= hi3[0]; ++ii) {
            quiet = ev.quiet_cells_[cm.index(static_cast<std::size_t>(ii), static_cast<std::size_t>(jj),
                                             static_cast<std::size_t>(kk))] != 0;
          }
        }
      }
      if (quiet) {
        time_hi = kInf;
        quiet_leg = true;
      }
    }
    if (!quiet_leg) time_pieces(bp, nb);
    if (have_seabed) {
      const HeightField& hf = *env.seabed;
      const double xmin = std::min(p.x, q.x), xmax = std::max(p.x, q.x);
      const double ymin = std::min(p.y, q.y), ymax = std::max(p.y, q.y);
      if (xmin < hf.origin_x_m() || ymin < hf.origin_y_m() ||
          xmax > hf.origin_x_m() + static_cast<double>(hf.nx() - 1) * hf.spacing_x_m() ||
          ymax > hf.origin_y_m() + static_cast<double>(hf.ny() - 1) * hf.spacing_y_m()) {
        violate(0.0);
        clearance = -kInf;
      } else {
        const double c = may_skip ? leg_clearance[leg] : plain_vertical_clearance(hf, p, q);
        clearance = std::min(clearance, c);
        if (c < opt.clearance_margin_m) violate((opt.clearance_margin_m - c) / 1000.0);
      }
    }
  }
  out.time_lo_s = time_lo;
  out.time_hi_s = time_hi;
  out.length_m = length;
  out.min_clearance_m = clearance;
  double danger_lo = 0.0;
  double danger_hi = 0.0;
  skip_objectives = skip_objectives || (may_skip && violations > 0);
  for (std::size_t leg = 0; !skip_objectives && leg + 1 < ns; ++leg) {
    const Vec3 v = pts[leg + 1] - pts[leg];
    const double vv = dot(v, v);
    ws.leg_vector_[leg] = v;
    ws.leg_inverse_squared_length_[leg] = vv > 0.0 ? 1.0 / vv : 0.0;
  }
  for (const Hazard& hz : skip_objectives ? std::span<const Hazard>() : std::span<const Hazard>(env.hazards)) {
    double best_sq = kInf;
    for (std::size_t leg = 0; leg + 1 < ns; ++leg) {
      best_sq = std::min(best_sq, evaluation_detail::plain_squared_distance(hz.centre, pts[leg], ws.leg_vector_[leg],
                                                                             ws.leg_inverse_squared_length_[leg]));
    }
    const double best = std::sqrt(best_sq);
    danger_hi = std::max(danger_hi, evaluation_detail::danger_plain(std::max(0.0, best - hz.uncertainty_radius_m),
                                                                   hz.l_min_m, hz.l_max_m));
    danger_lo = std::max(danger_lo, evaluation_detail::danger_plain(best + hz.uncertainty_radius_m, hz.l_min_m, hz.l_max_m));
  }
  out.danger_lo = danger_lo;
  out.danger_hi = danger_hi;
  if (!shape_done) {
    ev.route_.sample_derivatives(ws.control_, ws.first_derivative_, ws.second_derivative_);
    shape = evaluation_detail::shape_pass(pts, ws.first_derivative_, ws.second_derivative_, opt, purpose,
                                          [&](std::size_t, double amount) { violate(amount * opt.min_turning_radius_m); });
  }
  if (skip_objectives) {
    out.time_lo_s = 0.0;
    out.time_hi_s = kInf;
    out.danger_lo = 0.0;
    out.danger_hi = 1.0;
  }
  out.p1_rad = shape.p1_rad;
  out.p2_rad = shape.p2_rad;
  out.smoothness = shape.smoothness;
  out.feasible = violations == 0;
  return out;
}

}  // namespace auvplan
