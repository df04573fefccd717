// Monte Carlo robustness of planned routes (docs/design/algorithms.md#sec-8-5, paper Tables 5-7; docs/reproduction.md).
//
// A route is flown through M random realisations of the uncertainty and evaluated plainly in each
// (the seed's "set the uncertainty as 0"): per cell, magnitude m = max(0, c_v + N(0, (phi/3)^2)) and
// direction alpha = c_d + N(0, (theta/3)^2) about the cell's nominal current (3-sigma rule, docs/design/algorithms.md#z18);
// per hazard, D = O + N(0, (r/3)^2 I3). Defaults: per-cell independent, untruncated draws (docs/design/algorithms.md#z19);
// options: truncation to the box / ball (then every realisation lies inside the planned
// uncertainty when phi, theta, r are the planned ones), one draw for the whole field.
//
// Determinism: the value of cell c (hazard h) in realisation s is drawn from its own stream
// RandomStream::derive(seed, stream_id, s, c), so a realisation is one random field, the same for
// every route assessed with the same (seed, stream_id) (common random numbers: routes are compared
// on the same scenarios, as the seed's "run 1000 scenarios and evaluate each path"), and results do
// not depend on the number of threads, the order of evaluation, or which cells a route visits.
// Only the cells a route can touch are drawn (cells_near_route), which makes a realisation cost
// O(route) instead of O(grid).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/vec3.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::robustness {

enum class FieldDraw : std::uint8_t {
  per_cell = 0,  // every cell its own perturbation (docs/design/algorithms.md#z19: the only choice matching Table 5's variances)
  global = 1,    // one perturbation of magnitude and direction shared by every cell of a realisation
};

struct MonteCarloOptions {
  // The most realisations one assessment takes: every realised time and danger is kept (16 bytes
  // each) for the statistics in index order, so 10^8 need 1.6 GB per route (and take hours).
  static constexpr std::size_t kMaxSamples = 100000000;
  std::size_t samples = 1000;     // M (seed: 1000), 1..kMaxSamples
  std::uint64_t seed = 1;
  double phi_mps = 0.05;          // tested half-width of the current speed (sigma = phi / 3)
  double theta_deg = 10.0;        // tested half-width of the current direction (sigma = theta / 3)
  // Tested hazard radius (sigma = r / 3); absent: each hazard's own uncertainty_radius_m.
  std::optional<double> hazard_radius_m;
  bool truncate = false;          // draws conditioned on |perturbation| <= 3 sigma (box, ball)
  FieldDraw field = FieldDraw::per_cell;
  // Worker threads over realisations; 0 = hardware concurrency; at most kMaxThreads (each is a
  // std::thread: --threads 100000 would have tried to start one per realisation, up to that many).
  static constexpr std::size_t kMaxThreads = 256;
  std::size_t threads = 1;
  bool keep_samples = true;       // keep every realised time and danger (histograms)
  // When the route leaves (seconds since 1970-01-01T00:00:00Z); absent: the evaluator's fixed or
  // earliest departure. Matters only for time-varying currents.
  std::optional<double> departure_s;
  // 1 <= samples <= kMaxSamples, threads <= kMaxThreads, finite non-negative half-widths and radius.
  [[nodiscard]] Expected<void> validate() const;
};

// Draws realisations for one evaluator's current grid and hazards: every snapshot of every cell is
// perturbed about its own nominal (time-varying grids: a time-consistent field, docs/evaluator.md).
class RealisationSampler {
 public:
  static Expected<RealisationSampler> create(const Evaluator& evaluator, const MonteCarloOptions& options);
  // Fills every cell and hazard of `realisation` (resized on first use) for realisation index
  // `index`. Invalid cells get a zero current.
  void draw(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index, Realisation& realisation) const;
  // The same values, but only for the spatial `cells` (all their snapshots) and every hazard; other
  // cells are left as they are. cell_count() is snapshots x spatial cells.
  void draw_cells(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index, std::span<const std::uint32_t> cells,
                  Realisation& realisation) const;
  [[nodiscard]] std::size_t cell_count() const noexcept { return speed_mps_.size(); }
  [[nodiscard]] double nominal_speed_mps(std::size_t cell) const noexcept { return speed_mps_[cell]; }
  [[nodiscard]] double nominal_direction_rad(std::size_t cell) const noexcept { return direction_rad_[cell]; }
  [[nodiscard]] bool cell_valid(std::size_t cell) const noexcept { return valid_[cell] != 0; }
  [[nodiscard]] double speed_sigma_mps() const noexcept { return speed_sigma_; }
  [[nodiscard]] double direction_sigma_rad() const noexcept { return direction_sigma_; }
  [[nodiscard]] const std::vector<Vec3>& hazard_centres() const noexcept { return centres_; }
  [[nodiscard]] const std::vector<double>& hazard_sigmas_m() const noexcept { return hazard_sigma_; }

 private:
  RealisationSampler() = default;
  double perturbation(RandomStream& stream, double sigma) const;
  void draw_cell(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index, std::uint32_t cell,
                 double shared_speed, double shared_direction, Realisation& realisation) const;
  void draw_common(std::uint64_t seed, std::uint64_t stream_id, std::uint64_t index, double& shared_speed,
                   double& shared_direction, Realisation& realisation) const;
  std::size_t spatial_cells_ = 0;
  std::vector<double> speed_mps_, direction_rad_;
  std::vector<unsigned char> valid_;
  std::vector<Vec3> centres_;
  std::vector<double> hazard_sigma_;
  double speed_sigma_ = 0.0, direction_sigma_ = 0.0;
  bool truncate_ = false;
  FieldDraw field_ = FieldDraw::per_cell;
};

// Statistics of one route over the realisations (times in seconds; tables print 10^3 s).
struct RouteRobustness {
  std::size_t samples = 0;
  std::size_t passable = 0;        // realisations with a finite time
  std::size_t impassable = 0;      // some leg cannot be flown (T = inf)
  std::size_t danger_one = 0;      // danger reaches 1 (a hazard within l_min), passable or not
  std::size_t infeasible = 0;      // impassable or danger 1 (docs/design/algorithms.md#z20), each realisation counted once
  // Over the passable realisations (NaN when there are none); population variance (divide by count).
  double time_min_s = 0.0, time_max_s = 0.0, time_mean_s = 0.0, time_variance_s2 = 0.0;
  // Over all realisations (danger is defined even where the route is impassable).
  double danger_min = 0.0, danger_max = 0.0, danger_mean = 0.0, danger_variance = 0.0;
  // Share of realisations whose time and danger lie inside the planned intervals.
  std::size_t inside_planned = 0;
  [[nodiscard]] double infeasible_frequency() const noexcept {
    return samples ? static_cast<double>(infeasible) / static_cast<double>(samples) : 0.0;
  }
  [[nodiscard]] double inside_share() const noexcept {
    return samples ? static_cast<double>(inside_planned) / static_cast<double>(samples) : 0.0;
  }
  std::vector<double> time_samples_s;   // per realisation (inf where impassable), if kept
  std::vector<double> danger_samples;
};

// Every current cell whose closed box meets the axis-aligned bounding box of some leg of the
// polyline `points` (a superset of the cells the evaluator reads for that route), sorted.
std::vector<std::uint32_t> cells_near_route(const CurrentModel& model, std::span<const Vec3> points);

// Monte Carlo robustness of the route through `free_points` (local frame). `planned_time_s` and
// `planned_danger` are the route's planned intervals (for inside_planned); `stream_id` selects the
// set of realisations (equal ids: the same scenarios). Errors: invalid options, wrong point count.
Expected<RouteRobustness> assess_route(const Evaluator& evaluator, std::span<const Vec3> free_points,
                                       const Interval& planned_time_s, const Interval& planned_danger,
                                       const MonteCarloOptions& options, std::uint64_t stream_id);

// The same with a sampler built once (sweeps over many routes with the same options).
Expected<RouteRobustness> assess_route(const Evaluator& evaluator, const RealisationSampler& sampler,
                                       std::span<const Vec3> free_points, const Interval& planned_time_s,
                                       const Interval& planned_danger, const MonteCarloOptions& options,
                                       std::uint64_t stream_id);

}  // namespace auvplan::robustness
