// Interval current boxes from gridded data (rules in docs/data.md, "Current envelopes").
#include "auvplan/environment/current_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval_math.hpp"

namespace auvplan {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Interval full_circle() noexcept {
  const double pi_hi = interval_pi().hi();
  return {-pi_hi, pi_hi};
}

// Rigorous speed and direction of one data vector.
struct PolarEnclosure {
  Interval speed;
  Interval direction;
};

PolarEnclosure polar(double east, double north) noexcept {
  PolarEnclosure p;
  p.speed = sqrt_of_nonnegative_part(square(Interval(east)) + square(Interval(north))).value;
  if (north == 0.0 && east < 0.0) {
    p.direction = interval_pi();  // exactly pi, on the branch cut of atan2
  } else if (north == 0.0 && east == 0.0) {
    p.direction = full_circle();
  } else {
    p.direction = atan2(Interval(north), Interval(east));
  }
  return p;
}

// [lo - w, hi + w] outward rounded; the full circle when the width reaches 2 pi.
Interval widen_direction(const Interval& d, double w) noexcept {
  const Interval widened(round_down(d.lo() - w), round_up(d.hi() + w));
  if (widened.hi() - widened.lo() >= kTwoPi) return full_circle();
  return widened;
}

Interval widen_speed(const Interval& s, double w) noexcept {
  const double lo = round_down(s.lo() - w);
  // The clamp at 0 is the physical domain of a magnitude (no current has a negative speed).
  return {lo < 0.0 ? 0.0 : lo, round_up(s.hi() + w)};
}

// Nominal vector at the box's centre: mid speed, mid direction (inside the box by construction).
void set_nominal(CurrentCell& c, double fallback_direction) noexcept {
  const double m = c.speed_mps.midpoint();
  const bool free_direction = c.direction_rad.hi() - c.direction_rad.lo() >= kTwoPi;
  const double d = free_direction ? fallback_direction : c.direction_rad.midpoint();
  c.east_mps = m * std::cos(d);
  c.north_mps = m * std::sin(d);
}

Expected<void> check_data(const GeoCurrentData& data) {
  const std::size_t n = data.grid.nx * data.grid.ny * data.depth_m.size() * data.time_s.size();
  if (n == 0) {
    return fail(ErrorCode::invalid_data, "current data are empty", data.provenance.path, "east_mps");
  }
  if (data.east_mps.size() != n || data.north_mps.size() != n) {
    return fail(ErrorCode::invalid_data, "current arrays do not have nt * nz * ny * nx values",
                data.provenance.path, "east_mps");
  }
  return {};
}

GeoCurrentEnvelope skeleton(const GeoCurrentData& data) {
  GeoCurrentEnvelope env;
  env.grid = data.grid;
  env.depth_m = data.depth_m;
  env.provenance = data.provenance;
  env.cells.assign(data.grid.nx * data.grid.ny * data.depth_m.size(), CurrentCell{});
  return env;
}

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

bool direction_in_interval(double angle_rad, const Interval& direction) noexcept {
  const FpEnvironmentGuard guard;
  if (!std::isfinite(angle_rad)) return false;
  if (direction.hi() - direction.lo() >= kTwoPi) return true;
  // Bring the angle to the first turn at or after the lower bound.
  double a = angle_rad;
  while (a < direction.lo()) a += kTwoPi;
  while (a - kTwoPi >= direction.lo()) a -= kTwoPi;
  return a <= direction.hi();
}

Expected<GeoCurrentEnvelope> current_box_at_time(const GeoCurrentData& data, std::size_t time_index,
                                                 const CurrentBoxOptions& options) {
  if (auto ok = check_data(data); !ok) return Unexpected(ok.error());
  if (time_index >= data.time_s.size()) {
    return fail(ErrorCode::invalid_argument,
                "time index " + std::to_string(time_index) + " is outside the " + std::to_string(data.time_s.size()) +
                    " times of the data",
                "current_box_at_time", "time_index");
  }
  for (double v : {options.speed_halfwidth_mps, options.direction_halfwidth_rad, options.calm_speed_mps}) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      return fail(ErrorCode::invalid_argument, "half-widths and calm speed must be finite and >= 0",
                  "current_box_at_time", "options");
    }
  }
  const FpEnvironmentGuard guard;
  GeoCurrentEnvelope env = skeleton(data);
  env.time_s = {data.time_s[time_index]};
  const std::size_t per_time = env.cells.size();
  for (std::size_t c = 0; c < per_time; ++c) {
    const double e = data.east_mps[time_index * per_time + c];
    const double n = data.north_mps[time_index * per_time + c];
    CurrentCell& cell = env.cells[c];
    if (std::isnan(e) || std::isnan(n)) continue;  // invalid
    const PolarEnclosure p = polar(e, n);
    cell.valid = true;
    cell.speed_mps = widen_speed(p.speed, options.speed_halfwidth_mps);
    cell.direction_rad = p.speed.lo() <= options.calm_speed_mps
                             ? full_circle()
                             : widen_direction(p.direction, options.direction_halfwidth_rad);
    // The nominal vector is the data vector itself (the centre of the paper's box).
    cell.east_mps = e;
    cell.north_mps = n;
  }
  env.method = "paper box at time index " + std::to_string(time_index) + ": speed |c| +- " +
               number_text(options.speed_halfwidth_mps) + " m/s (lower bound clamped at 0), direction +- " +
               number_text(options.direction_halfwidth_rad) + " rad; full circle at or below " +
               number_text(options.calm_speed_mps) + " m/s";
  return env;
}

Expected<GeoCurrentEnvelope> current_envelope_over_times(const GeoCurrentData& data,
                                                         const CurrentEnvelopeOptions& options) {
  if (auto ok = check_data(data); !ok) return Unexpected(ok.error());
  const std::size_t nt = data.time_s.size();
  if (options.first_time_index >= nt) {
    return fail(ErrorCode::invalid_argument, "first time index is outside the data's times",
                "current_envelope_over_times", "first_time_index");
  }
  const std::size_t count = options.time_count.value_or(nt - options.first_time_index);
  if (count == 0 || options.first_time_index + count > nt) {
    return fail(ErrorCode::invalid_argument, "the time window is empty or runs past the data's times",
                "current_envelope_over_times", "time_count");
  }
  for (double v : {options.speed_widening_mps, options.direction_widening_rad, options.calm_speed_mps}) {
    if (!(std::isfinite(v) && v >= 0.0)) {
      return fail(ErrorCode::invalid_argument, "widenings and calm speed must be finite and >= 0",
                  "current_envelope_over_times", "options");
    }
  }
  const FpEnvironmentGuard guard;
  GeoCurrentEnvelope env = skeleton(data);
  env.time_s.assign(data.time_s.begin() + static_cast<std::ptrdiff_t>(options.first_time_index),
                    data.time_s.begin() + static_cast<std::ptrdiff_t>(options.first_time_index + count));
  const std::size_t per_time = env.cells.size();
  std::vector<double> mids(count);
  for (std::size_t c = 0; c < per_time; ++c) {
    CurrentCell& cell = env.cells[c];
    bool valid = true, calm = false;
    double speed_lo = 0.0, speed_hi = 0.0, radius = 0.0, sum_e = 0.0, sum_n = 0.0;
    for (std::size_t a = 0; a < count && valid; ++a) {
      const std::size_t idx = (options.first_time_index + a) * per_time + c;
      const double e = data.east_mps[idx];
      const double n = data.north_mps[idx];
      if (std::isnan(e) || std::isnan(n)) {
        valid = false;
        break;
      }
      sum_e += e;
      sum_n += n;
      const PolarEnclosure p = polar(e, n);
      speed_lo = a == 0 ? p.speed.lo() : std::min(speed_lo, p.speed.lo());
      speed_hi = a == 0 ? p.speed.hi() : std::max(speed_hi, p.speed.hi());
      if (p.speed.lo() <= options.calm_speed_mps) calm = true;
      mids[a] = calm ? 0.0 : p.direction.midpoint();
      // Half-width of the enclosure about its midpoint, rounded up.
      radius = std::max(radius, round_up(std::max(p.direction.hi() - mids[a], mids[a] - p.direction.lo())));
    }
    if (!valid) continue;  // missing at some time: the cell is invalid
    cell.valid = true;
    cell.speed_mps = widen_speed(Interval(speed_lo, speed_hi), options.speed_widening_mps);
    if (calm) {
      cell.direction_rad = full_circle();
    } else {
      // Smallest arc holding every direction: the complement of the largest gap between
      // consecutive sorted directions, the gap across +-pi included.
      std::vector<double> sorted(mids.begin(), mids.begin() + static_cast<std::ptrdiff_t>(count));
      std::sort(sorted.begin(), sorted.end());
      double largest_gap = sorted.front() + kTwoPi - sorted.back();
      double arc_lo = sorted.front(), arc_hi = sorted.back();
      for (std::size_t a = 0; a + 1 < sorted.size(); ++a) {
        const double gap = sorted[a + 1] - sorted[a];
        if (gap > largest_gap) {
          largest_gap = gap;
          arc_lo = sorted[a + 1];
          arc_hi = sorted[a] + kTwoPi;
        }
      }
      // The arc's ends are directions of data vectors; widen by the enclosure radius and theta.
      cell.direction_rad = widen_direction(Interval(arc_lo, arc_hi), radius + options.direction_widening_rad);
      if (cell.direction_rad.lo() > std::numbers::pi) {
        cell.direction_rad = Interval(cell.direction_rad.lo() - kTwoPi, cell.direction_rad.hi() - kTwoPi);
      }
    }
    set_nominal(cell, std::atan2(sum_n, sum_e));
  }
  env.method = "envelope over " + std::to_string(count) + " times from index " +
               std::to_string(options.first_time_index) + ": speed [min, max] widened by " +
               number_text(options.speed_widening_mps) + " m/s (lower bound clamped at 0), direction the smallest arc "
               "holding every time's direction widened by " + number_text(options.direction_widening_rad) +
               " rad; full circle if some time is at or below " + number_text(options.calm_speed_mps) +
               " m/s; invalid if missing at any time; nominal = box centre";
  return env;
}

}  // namespace auvplan
