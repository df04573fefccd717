// Monte Carlo robustness (docs/design/algorithms.md#sec-8-5; see include/auvplan/robustness/monte_carlo.hpp).
#include "auvplan/robustness/monte_carlo.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <limits>
#include <numbers>
#include <thread>
#include <utility>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::robustness {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Stream purposes (the last component of RandomStream::derive), so that future draws of other
// kinds for the same (route, realisation) never reuse these numbers.
constexpr std::uint64_t kPurposeRealisation = 0x524f42ULL;  // "ROB"

bool finite_non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

Expected<void> MonteCarloOptions::validate() const {
  if (samples == 0 || samples > kMaxSamples) {
    // An unchecked count would reach the allocation of the per-realisation arrays and throw
    // std::bad_alloc out of assess_route (the CLI reported `--samples 99999999999999` as an
    // internal error).
    return fail(ErrorCode::invalid_argument,
                "expected 1 <= samples <= " + std::to_string(kMaxSamples) + ", got " + std::to_string(samples),
                "MonteCarloOptions", "samples");
  }
  if (threads > kMaxThreads) {
    return fail(ErrorCode::invalid_argument,
                "expected at most " + std::to_string(kMaxThreads) + " threads (0: all cores), got " + std::to_string(threads),
                "MonteCarloOptions", "threads");
  }
  if (!finite_non_negative(phi_mps)) {
    return fail(ErrorCode::invalid_argument, "expected a finite phi >= 0 (m/s)", "MonteCarloOptions", "phi_mps");
  }
  if (!finite_non_negative(theta_deg) || theta_deg > 180.0) {
    return fail(ErrorCode::invalid_argument, "expected a finite theta in [0, 180] degrees", "MonteCarloOptions",
                "theta_deg");
  }
  if (hazard_radius_m && !finite_non_negative(*hazard_radius_m)) {
    return fail(ErrorCode::invalid_argument, "expected a finite hazard radius >= 0 (m)", "MonteCarloOptions",
                "hazard_radius_m");
  }
  return {};
}

Expected<RealisationSampler> RealisationSampler::create(const Evaluator& evaluator, const MonteCarloOptions& options) {
  const FpEnvironmentGuard guard;
  if (auto ok = options.validate(); !ok) return Unexpected(ok.error());
  const CurrentModel& model = evaluator.currents();
  const CurrentGrid& grid = evaluator.environment().currents;
  const std::size_t spatial = model.cell_count();
  const std::size_t cells = spatial * model.snapshot_count();
  if (grid.nt() != model.snapshot_count() || grid.cells.size() != cells || grid.nx() != model.nx() ||
      grid.ny() != model.ny() || grid.nz() != model.nz()) {
    return fail(ErrorCode::invalid_argument, "the evaluator's current grid does not match its model",
                "RealisationSampler", "currents");
  }
  RealisationSampler s;
  s.spatial_cells_ = spatial;
  s.speed_mps_.resize(cells);
  s.direction_rad_.resize(cells);
  s.valid_.resize(cells);
  // Every snapshot: CurrentGrid index (t, k, j, i) equals t * spatial + CurrentModel::index(i, j, k),
  // the Realisation's layout; the nominal of each snapshot is perturbed (time-consistent field).
  for (std::size_t c = 0; c < cells; ++c) {
    const CurrentCell& cell = grid.cells[c];
    s.valid_[c] = (cell.valid && model.snapshot_box(c / spatial, c % spatial).valid) ? 1 : 0;
    s.speed_mps_[c] = std::hypot(cell.east_mps, cell.north_mps);
    s.direction_rad_[c] = std::atan2(cell.north_mps, cell.east_mps);
  }
  for (const Hazard& h : evaluator.environment().hazards) {
    s.centres_.push_back(h.centre);
    const double r = options.hazard_radius_m.value_or(h.uncertainty_radius_m);
    s.hazard_sigma_.push_back(r / 3.0);  // 3-sigma rule (docs/design/algorithms.md#z18)
  }
  s.speed_sigma_ = options.phi_mps / 3.0;
  s.direction_sigma_ = options.theta_deg * kDegToRad / 3.0;
  s.truncate_ = options.truncate;
  s.field_ = options.field;
  return s;
}

double RealisationSampler::perturbation(RandomStream& stream, double sigma) const {
  if (sigma == 0.0) return 0.0;
  if (!truncate_) return sigma * stream.normal();
  // Normal conditioned on |z| <= 3 (the box edge) by rejection: accepted with probability 0.9973.
  while (true) {
    const double z = stream.normal();
    if (std::abs(z) <= 3.0) return sigma * z;
  }
}

// Stream tags (third component of derive): cell c uses c itself (< 2^32), hazards and the global
// perturbation use tags above every cell index.
constexpr std::uint64_t kHazardTag = 1ULL << 40;
constexpr std::uint64_t kGlobalTag = 1ULL << 41;

void RealisationSampler::draw_common(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index,
                                     double& shared_speed, double& shared_direction, Realisation& realisation) const {
  const std::size_t cells = speed_mps_.size();
  if (realisation.current_east_mps.size() != cells) realisation.current_east_mps.assign(cells, 0.0);
  if (realisation.current_north_mps.size() != cells) realisation.current_north_mps.assign(cells, 0.0);
  realisation.hazard_positions.resize(centres_.size());
  shared_speed = 0.0;
  shared_direction = 0.0;
  if (field_ == FieldDraw::global) {
    RandomStream stream = RandomStream::derive(seed ^ kPurposeRealisation, stream_id, index, kGlobalTag);
    shared_speed = perturbation(stream, speed_sigma_);
    shared_direction = perturbation(stream, direction_sigma_);
  }
  for (std::size_t h = 0; h < centres_.size(); ++h) {
    const double sigma = hazard_sigma_[h];
    Vec3 d{0.0, 0.0, 0.0};
    if (sigma > 0.0) {
      RandomStream stream = RandomStream::derive(seed ^ kPurposeRealisation, stream_id, index, kHazardTag + h);
      while (true) {
        d = {stream.normal(), stream.normal(), stream.normal()};
        // Truncated: the isotropic normal conditioned on the ball of radius 3 sigma = r.
        if (!truncate_ || dot(d, d) <= 9.0) break;
      }
      d = {sigma * d.x, sigma * d.y, sigma * d.z};
    }
    const Vec3& o = centres_[h];
    realisation.hazard_positions[h] = {o.x + d.x, o.y + d.y, o.z + d.z};
  }
}

void RealisationSampler::draw_cell(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index,
                                   std::uint32_t c, double shared_speed, double shared_direction,
                                   Realisation& realisation) const {
  if (!valid_[c]) {
    realisation.current_east_mps[c] = 0.0;
    realisation.current_north_mps[c] = 0.0;
    return;
  }
  double de = shared_speed, dd = shared_direction;
  if (field_ == FieldDraw::per_cell) {
    RandomStream stream = RandomStream::derive(seed ^ kPurposeRealisation, stream_id, index, c);
    de = perturbation(stream, speed_sigma_);
    dd = perturbation(stream, direction_sigma_);
  }
  // The seed's clamp m = max(0, .) (docs/design/algorithms.md#sec-8-5); with truncation c_v + de stays inside
  // [c_v - phi, c_v + phi], and rounding to nearest is monotone, so it stays inside the box the
  // builder rounded outwards from the same c_v.
  const double m = std::max(0.0, speed_mps_[c] + de);
  const double alpha = direction_rad_[c] + dd;
  realisation.current_east_mps[c] = m * std::cos(alpha);
  realisation.current_north_mps[c] = m * std::sin(alpha);
}

void RealisationSampler::draw(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index,
                              Realisation& realisation) const {
  const FpEnvironmentGuard guard;
  double ds = 0.0, dd = 0.0;
  draw_common(seed, stream_id, index, ds, dd, realisation);
  for (std::size_t c = 0; c < speed_mps_.size(); ++c) {
    draw_cell(seed, stream_id, index, static_cast<std::uint32_t>(c), ds, dd, realisation);
  }
}

void RealisationSampler::draw_cells(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index,
                                    std::span<const std::uint32_t> cells, Realisation& realisation) const {
  const FpEnvironmentGuard guard;
  double ds = 0.0, dd = 0.0;
  draw_common(seed, stream_id, index, ds, dd, realisation);
  // `cells` are spatial: every snapshot of each is drawn (tag s * spatial + c: with one snapshot
  // the tags, hence the numbers, of the snapshot model).
  const std::size_t snapshots = spatial_cells_ == 0 ? 0 : speed_mps_.size() / spatial_cells_;
  for (std::uint32_t c : cells) {
    if (c >= spatial_cells_) continue;
    for (std::size_t s = 0; s < snapshots; ++s) {
      draw_cell(seed, stream_id, index, static_cast<std::uint32_t>(s * spatial_cells_ + c), ds, dd,
                realisation);
    }
  }
}

namespace {

// Cells i whose closed span [e_i, e_{i+1}] meets [a, b], clamped to the grid.
std::pair<std::size_t, std::size_t> span_cells(const std::vector<double>& e, double a, double b) {
  const std::size_t n = e.size() - 1;
  auto first = static_cast<std::size_t>(std::lower_bound(e.begin() + 1, e.end(), a) - (e.begin() + 1));
  auto past = static_cast<std::size_t>(std::upper_bound(e.begin(), e.end(), b) - e.begin());
  std::size_t last = past == 0 ? 0 : past - 1;
  first = std::min(first, n - 1);
  last = std::min(last, n - 1);
  if (last < first) last = first;
  return {first, last};
}

}  // namespace

std::vector<std::uint32_t> cells_near_route(const CurrentModel& model, std::span<const Vec3> points) {
  const FpEnvironmentGuard guard;
  std::vector<std::uint32_t> cells;
  if (model.nx() == 0 || model.ny() == 0 || model.nz() == 0) return cells;
  for (std::size_t k = 0; k + 1 < points.size() || (points.size() == 1 && k == 0); ++k) {
    const Vec3& p = points[k];
    const Vec3& q = points.size() == 1 ? points[k] : points[k + 1];
    const auto [i0, i1] = span_cells(model.x_edges_m(), std::min(p.x, q.x), std::max(p.x, q.x));
    const auto [j0, j1] = span_cells(model.y_edges_m(), std::min(p.y, q.y), std::max(p.y, q.y));
    const auto [k0, k1] = span_cells(model.z_edges_m(), std::min(p.z, q.z), std::max(p.z, q.z));
    for (std::size_t kk = k0; kk <= k1; ++kk) {
      for (std::size_t j = j0; j <= j1; ++j) {
        for (std::size_t i = i0; i <= i1; ++i) cells.push_back(static_cast<std::uint32_t>(model.index(i, j, kk)));
      }
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

namespace {

struct Worker {
  const Evaluator* evaluator = nullptr;
  const RealisationSampler* sampler = nullptr;
  std::span<const Vec3> free_points;
  std::span<const std::uint32_t> cells;
  std::uint64_t seed = 0, stream_id = 0;
  double departure_s = 0.0;
  std::vector<double>* time_s = nullptr;
  std::vector<double>* danger = nullptr;
  void run(std::size_t first, std::size_t last) const {
    const FpEnvironmentGuard guard;  // each helper thread computes in the default FP environment
    EvaluatorWorkspace ws = evaluator->make_workspace();
    Realisation realisation;
    for (std::size_t s = first; s < last; ++s) {
      sampler->draw_cells(seed, stream_id, s, cells, realisation);
      const RealisedValues v =
          evaluator->evaluate_realisation_free_points(free_points, departure_s, realisation, ws);
      (*time_s)[s] = v.passable && std::isfinite(v.time_s) ? v.time_s : std::numeric_limits<double>::infinity();
      (*danger)[s] = v.danger;
    }
  }
};

}  // namespace

Expected<RouteRobustness> assess_route(const Evaluator& evaluator, const RealisationSampler& sampler,
                                       std::span<const Vec3> free_points, const Interval& planned_time_s,
                                       const Interval& planned_danger, const MonteCarloOptions& options,
                                       std::uint64_t stream_id) {
  const FpEnvironmentGuard guard;
  if (auto ok = options.validate(); !ok) return Unexpected(ok.error());
  if (free_points.size() != evaluator.route().free_point_count()) {
    return fail(ErrorCode::invalid_argument,
                "expected " + std::to_string(evaluator.route().free_point_count()) + " free control points",
                "assess_route", "free_points");
  }
  if (sampler.cell_count() != evaluator.currents().cell_count() * evaluator.currents().snapshot_count()) {
    return fail(ErrorCode::invalid_argument, "the sampler was made for another current grid", "assess_route",
                "sampler");
  }
  const std::size_t m = options.samples;
  std::vector<double> times(m), dangers(m);
  // The cells the route can read: its sampled polyline is that of the plain evaluation.
  EvaluatorWorkspace probe = evaluator.make_workspace();
  const double departure_s = options.departure_s.value_or(evaluator.departure_earliest_s());
  if (!std::isfinite(departure_s)) {
    return fail(ErrorCode::invalid_argument, "expected a finite departure time (s since 1970 UTC)",
                "assess_route", "departure_s");
  }
  (void)evaluator.evaluate_free_points(free_points, departure_s, probe);
  const std::vector<std::uint32_t> cells = cells_near_route(evaluator.currents(), probe.points());
  Worker worker{&evaluator, &sampler,    free_points, cells,   options.seed,
                stream_id,  departure_s, &times,      &dangers};
  std::size_t threads = options.threads == 0 ? std::max<std::size_t>(1, std::thread::hardware_concurrency())
                                             : options.threads;
  threads = std::min(threads, m);
  if (threads <= 1) {
    worker.run(0, m);
  } else {
    // Contiguous blocks; each realisation's stream depends only on its index, so the split does
    // not change any number.
    std::vector<std::thread> pool;
    const std::size_t block = (m + threads - 1) / threads;
    for (std::size_t t = 0; t < threads; ++t) {
      const std::size_t first = t * block, last = std::min(m, first + block);
      if (first >= last) break;
      pool.emplace_back([&worker, first, last] { worker.run(first, last); });
    }
    for (auto& th : pool) th.join();
  }

  // Statistics in index order (deterministic summation).
  RouteRobustness r;
  r.samples = m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double t_sum = 0.0, h_sum = 0.0;
  r.time_min_s = std::numeric_limits<double>::infinity();
  r.time_max_s = -std::numeric_limits<double>::infinity();
  r.danger_min = std::numeric_limits<double>::infinity();
  r.danger_max = -std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < m; ++s) {
    const bool passable = std::isfinite(times[s]);
    const bool one = dangers[s] >= 1.0;
    if (passable) {
      ++r.passable;
      t_sum += times[s];
      r.time_min_s = std::min(r.time_min_s, times[s]);
      r.time_max_s = std::max(r.time_max_s, times[s]);
    } else {
      ++r.impassable;
    }
    if (one) ++r.danger_one;
    if (!passable || one) ++r.infeasible;
    h_sum += dangers[s];
    r.danger_min = std::min(r.danger_min, dangers[s]);
    r.danger_max = std::max(r.danger_max, dangers[s]);
    const bool time_inside = passable ? planned_time_s.contains(times[s]) : !std::isfinite(planned_time_s.hi());
    if (time_inside && planned_danger.contains(dangers[s])) ++r.inside_planned;
  }
  r.danger_mean = h_sum / static_cast<double>(m);
  // Two-pass population variance about the first sample (shifted data: equal samples give exactly 0).
  {
    const double x0 = dangers[0];
    double d_sum = 0.0;
    for (std::size_t s = 0; s < m; ++s) d_sum += dangers[s] - x0;
    const double d_mean = d_sum / static_cast<double>(m);
    double h_var = 0.0;
    for (std::size_t s = 0; s < m; ++s) h_var += (dangers[s] - x0 - d_mean) * (dangers[s] - x0 - d_mean);
    r.danger_variance = h_var / static_cast<double>(m);
  }
  if (r.passable == 0) {
    r.time_min_s = r.time_max_s = r.time_mean_s = r.time_variance_s2 = nan;
  } else {
    r.time_mean_s = t_sum / static_cast<double>(r.passable);
    double x0 = 0.0;
    for (std::size_t s = 0; s < m; ++s) {
      if (std::isfinite(times[s])) {
        x0 = times[s];
        break;
      }
    }
    double d_sum = 0.0;
    for (std::size_t s = 0; s < m; ++s) {
      if (std::isfinite(times[s])) d_sum += times[s] - x0;
    }
    const double d_mean = d_sum / static_cast<double>(r.passable);
    double t_var = 0.0;
    for (std::size_t s = 0; s < m; ++s) {
      if (std::isfinite(times[s])) t_var += (times[s] - x0 - d_mean) * (times[s] - x0 - d_mean);
    }
    r.time_variance_s2 = t_var / static_cast<double>(r.passable);
  }
  if (options.keep_samples) {
    r.time_samples_s = std::move(times);
    r.danger_samples = std::move(dangers);
  }
  return r;
}

Expected<RouteRobustness> assess_route(const Evaluator& evaluator, std::span<const Vec3> free_points,
                                       const Interval& planned_time_s, const Interval& planned_danger,
                                       const MonteCarloOptions& options, std::uint64_t stream_id) {
  const FpEnvironmentGuard guard;
  auto sampler = RealisationSampler::create(evaluator, options);
  if (!sampler) return Unexpected(sampler.error());
  return assess_route(evaluator, *sampler, free_points, planned_time_s, planned_danger, options, stream_id);
}

}  // namespace auvplan::robustness
