// One realisation of the uncertainty: its plain time and danger, and a sampler inside the boxes
// (docs/evaluator.md "Realisations").
#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "evaluation/evaluator_detail.hpp"

namespace auvplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

std::size_t cell_of(const std::vector<double>& edges, double v) noexcept {
  const auto it = std::upper_bound(edges.begin(), edges.end(), v);
  std::ptrdiff_t i = (it - edges.begin()) - 1;
  const auto cells = static_cast<std::ptrdiff_t>(edges.size()) - 1;
  if (i < 0) i = 0;
  if (i >= cells) i = cells - 1;
  return static_cast<std::size_t>(i);
}
}  // namespace

RealisedValues Evaluator::evaluate_realisation(std::span<const double> decision, const Realisation& realisation,
                                               EvaluatorWorkspace& ws) const noexcept {
  if (decision.size() != decision_size()) return {kInf, 1.0, false};
  const FpEnvironmentGuard guard;
  frame_.to_local(decision, ws.free_points_);
  return evaluate_realisation_free_points(ws.free_points_, departure_s(decision), realisation, ws);
}

RealisedValues Evaluator::evaluate_realisation_free_points(std::span<const Vec3> free_points,
                                                           const Realisation& realisation,
                                                           EvaluatorWorkspace& ws) const noexcept {
  return evaluate_realisation_free_points(free_points, departure_earliest_s_, realisation, ws);
}

RealisedValues Evaluator::evaluate_realisation_free_points(std::span<const Vec3> free_points,
                                                           double depart_at_s, const Realisation& realisation,
                                                           EvaluatorWorkspace& ws) const noexcept {
  RealisedValues out;
  const std::size_t field_size = currents_.cell_count() * currents_.snapshot_count();
  if (free_points.size() != route_.free_point_count() || !std::isfinite(depart_at_s) ||
      realisation.current_east_mps.size() != field_size ||
      realisation.current_north_mps.size() != field_size ||
      realisation.hazard_positions.size() != environment_->hazards.size()) {
    return {kInf, 1.0, false};
  }
  const FpEnvironmentGuard guard;  // the same route as evaluate() samples, whatever the caller's mode
  sample_route(free_points, ws);
  const std::span<const Vec3> pts = ws.points_;
  const double V = environment_->auv_speed_mps;
  const std::vector<double>* edges[3] = {&currents_.x_edges_m(), &currents_.y_edges_m(), &currents_.z_edges_m()};
  const bool time_varying = currents_.time_varying();
  const std::size_t cells = currents_.cell_count();
  double time = 0.0;
  for (std::size_t leg = 0; leg + 1 < pts.size(); ++leg) {
    const Vec3& p = pts[leg];
    const Vec3& q = pts[leg + 1];
    if (p == q) continue;
    const Vec3 d = q - p;
    const double length = norm(d);
    const double ex = d.x / length;
    const double ey = d.y / length;
    const double pa[3] = {p.x, p.y, p.z};
    const double qa[3] = {q.x, q.y, q.z};
    bool inside = true;
    double* bp = ws.breakpoints_.data();
    std::size_t nb = 0;
    bp[nb++] = 0.0;
    for (int a = 0; a < 3 && inside; ++a) {
      const std::vector<double>& e = *edges[a];
      const double lo = std::min(pa[a], qa[a]);
      const double hi = std::max(pa[a], qa[a]);
      if (lo < e.front() || hi > e.back()) {
        inside = false;
        break;
      }
      if (lo == hi) continue;
      for (std::size_t n = 1; n + 1 < e.size(); ++n) {
        if (e[n] > lo && e[n] < hi && nb + 1 < ws.breakpoints_.size()) bp[nb++] = (e[n] - pa[a]) / (qa[a] - pa[a]);
      }
    }
    if (!inside) {
      out.passable = false;
      time = kInf;
      continue;
    }
    bp[nb++] = 1.0;
    std::sort(bp, bp + nb);
    for (std::size_t n = 0; n + 1 < nb; ++n) {
      const double t0 = bp[n];
      const double t1 = bp[n + 1];
      if (!(t1 > t0)) continue;
      const double tm = 0.5 * (t0 + t1);
      const std::size_t cell = currents_.index(cell_of(*edges[0], p.x + tm * d.x), cell_of(*edges[1], p.y + tm * d.y),
                                               cell_of(*edges[2], p.z + tm * d.z));
      if (!time_varying) {
        if (!currents_.box(cell).valid) {
          out.passable = false;
          time = kInf;
          continue;
        }
        const double g = realised_ground_speed(realisation.current_east_mps[cell],
                                               realisation.current_north_mps[cell], ex, ey, V);
        if (g <= 0.0) {
          out.passable = false;
          time = kInf;
          continue;
        }
        time += (t1 - t0) * length / g;
        continue;
      }
      // Time-consistent (docs/evaluator.md "Time-varying currents"): the piece is flown with the
      // vector of the snapshot in force; when a snapshot's support ends before the piece does, the
      // distance covered so far is kept and the rest is flown with the next snapshot.
      if (!(time < kInf)) continue;  // an earlier piece could not be flown: the time is +inf
      double remaining_m = (t1 - t0) * length;
      double now_s = depart_at_s + time;
      std::size_t snap = currents_.snapshot_at(now_s);
      double piece_s = 0.0;
      while (remaining_m > 0.0) {
        const std::size_t at = snap * cells + cell;
        double g = 0.0;
        if (currents_.snapshot_box(snap, cell).valid) {
          g = realised_ground_speed(realisation.current_east_mps[at], realisation.current_north_mps[at], ex,
                                    ey, V);
        }
        if (g <= 0.0) {
          out.passable = false;
          piece_s = kInf;
          break;
        }
        const double end_s = currents_.support_end_s(snap);
        const double needed_s = remaining_m / g;
        if (now_s + needed_s <= end_s) {
          piece_s += needed_s;
          break;
        }
        const double flown_s = end_s - now_s > 0.0 ? end_s - now_s : 0.0;
        piece_s += flown_s;
        remaining_m -= g * flown_s;
        now_s = end_s;
        ++snap;
      }
      time += piece_s;
    }
  }
  out.time_s = time;
  double danger = 0.0;
  const auto& hazards = environment_->hazards;
  for (std::size_t h = 0; h < hazards.size(); ++h) {
    const Vec3& o = realisation.hazard_positions[h];
    double best = kInf;
    for (std::size_t leg = 0; leg + 1 < pts.size(); ++leg) {
      best = std::min(best, evaluation_detail::plain_point_segment_distance(o, pts[leg], pts[leg + 1]));
    }
    danger = std::max(danger, evaluation_detail::danger_plain(best, hazards[h].l_min_m, hazards[h].l_max_m));
  }
  out.danger = danger;
  return out;
}

void Evaluator::sample_realisation(RandomStream& stream, RealisationSampling mode, Realisation& realisation) const {
  const FpEnvironmentGuard guard;
  // Every snapshot of every cell inside that snapshot's box (the time-consistent field).
  const std::size_t cells = currents_.cell_count() * currents_.snapshot_count();
  realisation.current_east_mps.resize(cells);
  realisation.current_north_mps.resize(cells);
  realisation.hazard_positions.resize(environment_->hazards.size());
  auto draw = [&](double lo, double hi) {
    if (mode == RealisationSampling::extremes) {
      const double u = stream.uniform01();
      if (u < 0.25) return lo;
      if (u < 0.5) return hi;
    }
    return stream.uniform(lo, hi);
  };
  for (std::size_t c = 0; c < cells; ++c) {
    const CurrentBox& box = currents_.snapshot_box(c / currents_.cell_count(), c % currents_.cell_count());
    if (!box.valid) {
      realisation.current_east_mps[c] = 0.0;
      realisation.current_north_mps[c] = 0.0;
      continue;
    }
    const double m = std::max(0.0, draw(box.speed_mps.lo(), box.speed_mps.hi()));
    const double alpha = draw(box.direction_rad.lo(), box.direction_rad.hi());
    realisation.current_east_mps[c] = m * std::cos(alpha);
    realisation.current_north_mps[c] = m * std::sin(alpha);
  }
  const auto& hazards = environment_->hazards;
  for (std::size_t h = 0; h < hazards.size(); ++h) {
    const double r = hazards[h].uncertainty_radius_m;
    Vec3 u{0.0, 0.0, 0.0};
    double n2 = 0.0;
    do {  // uniform in the unit ball by rejection
      u = {stream.uniform(-1.0, 1.0), stream.uniform(-1.0, 1.0), stream.uniform(-1.0, 1.0)};
      n2 = dot(u, u);
    } while (n2 > 1.0 || n2 == 0.0);
    double scale = r;
    if (mode == RealisationSampling::extremes && stream.uniform01() < 0.5) {
      scale = r / std::sqrt(n2);  // on the sphere
      if (scale * std::sqrt(n2) > r) scale = std::nextafter(scale, 0.0);
    }
    const Vec3& c = hazards[h].centre;
    realisation.hazard_positions[h] = {c.x + scale * u.x, c.y + scale * u.y, c.z + scale * u.z};
  }
}

}  // namespace auvplan
