// LocalFrame: transverse Mercator about the origin's meridian + z = -depth (local_frame.hpp,
// docs/frames.md).
#include "auvplan/environment/local_frame.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/TransverseMercator.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {

const GeographicLib::TransverseMercator& projection() {
  // Scale 1 on the central meridian (not UTM's 0.9996): distances are then never shortened, and
  // the error grows only as (x / R)^2 / 2 away from the meridian.
  static const GeographicLib::TransverseMercator tm(GeographicLib::Constants::WGS84_a(),
                                                    GeographicLib::Constants::WGS84_f(), 1.0);
  return tm;
}

// Longitude relative to the central meridian, reduced to [-180, 180).
double relative_lon(double lon_deg, double lon0_deg) {
  double d = std::remainder(lon_deg - lon0_deg, 360.0);
  if (d >= 180.0) d -= 360.0;
  return d;
}

}  // namespace

Expected<LocalFrame> LocalFrame::create(double origin_lon_deg, double origin_lat_deg) {
  // Every public function of the frame runs in the default FP environment (docs/numerics.md): the
  // projection is plain double arithmetic, and a caller's rounding mode would move every point by
  // ulps (and, on the first call, the coefficients GeographicLib computes once for the process).
  const FpEnvironmentGuard guard;

  if (!std::isfinite(origin_lon_deg) || !std::isfinite(origin_lat_deg)) {
    return fail(ErrorCode::non_finite_input, "frame origin must be finite", "LocalFrame::create", "origin");
  }
  if (std::fabs(origin_lat_deg) >= 89.5 || std::fabs(origin_lon_deg) > 540.0) {
    return fail(ErrorCode::out_of_domain, "frame origin latitude must be within (-89.5, 89.5) degrees",
                "LocalFrame::create", "origin.lat_deg");
  }
  LocalFrame frame;
  frame.origin_lon_deg_ = origin_lon_deg;
  frame.origin_lat_deg_ = origin_lat_deg;
  double x = 0.0;
  double y = 0.0;
  projection().Forward(0.0, origin_lat_deg, 0.0, x, y);
  frame.origin_northing_m_ = y;
  return frame;
}

const char* LocalFrame::method() noexcept {
  return "GeographicLib TransverseMercator (WGS84, k0 = 1) about the origin meridian, z = -depth";
}

Vec3 LocalFrame::to_local(const GeoPoint& p) const {
  const FpEnvironmentGuard guard;

  double x = 0.0;
  double y = 0.0;
  projection().Forward(0.0, p.lat_deg, relative_lon(p.lon_deg, origin_lon_deg_), x, y);
  return {x, y - origin_northing_m_, -p.depth_m};
}

GeoPoint LocalFrame::to_geographic(const Vec3& p) const {
  const FpEnvironmentGuard guard;

  double lat = 0.0;
  double lon = 0.0;
  projection().Reverse(0.0, p.x, p.y + origin_northing_m_, lat, lon);
  return {lon + origin_lon_deg_, lat, -p.z};
}

double LocalFrame::convergence_deg(double lon_deg, double lat_deg) const {
  const FpEnvironmentGuard guard;

  double x = 0.0, y = 0.0, gamma = 0.0, k = 0.0;
  projection().Forward(0.0, lat_deg, relative_lon(lon_deg, origin_lon_deg_), x, y, gamma, k);
  // GeographicLib's gamma is the bearing of grid north clockwise from true north; a direction
  // counter-clockwise from east therefore gains gamma in the grid (docs/frames.md).
  return gamma;
}

double LocalFrame::point_scale(double lon_deg, double lat_deg) const {
  const FpEnvironmentGuard guard;

  double x = 0.0, y = 0.0, gamma = 0.0, k = 0.0;
  projection().Forward(0.0, lat_deg, relative_lon(lon_deg, origin_lon_deg_), x, y, gamma, k);
  return k;
}

RegionBox LocalFrame::inner_region(const GeoBox& box, double depth_min_m, double depth_max_m) const {
  const FpEnvironmentGuard guard;

  constexpr int samples = 64;
  double west = -std::numeric_limits<double>::infinity();
  double east = std::numeric_limits<double>::infinity();
  double south = -std::numeric_limits<double>::infinity();
  double north = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= samples; ++s) {
    const double f = static_cast<double>(s) / samples;
    const double lat = box.lat_min_deg + f * (box.lat_max_deg - box.lat_min_deg);
    const double lon = box.lon_min_deg + f * (box.lon_max_deg - box.lon_min_deg);
    west = std::max(west, to_local({box.lon_min_deg, lat, 0.0}).x);
    east = std::min(east, to_local({box.lon_max_deg, lat, 0.0}).x);
    south = std::max(south, to_local({lon, box.lat_min_deg, 0.0}).y);
    north = std::min(north, to_local({lon, box.lat_max_deg, 0.0}).y);
  }
  // Between samples (<= 7 km apart on a 4 degree box) an edge deviates from its chord by far less
  // than a metre (curvature radius > 10^4 km), so a 1 m inset keeps the rectangle inside.
  RegionBox r;
  r.min_x_m = west + 1.0;
  r.max_x_m = east - 1.0;
  r.min_y_m = south + 1.0;
  r.max_y_m = north - 1.0;
  r.min_z_m = -depth_max_m;
  r.max_z_m = -depth_min_m;
  return r;
}

FrameDistortion LocalFrame::distortion(const GeoBox& box, std::size_t grid_n) const {
  const FpEnvironmentGuard guard;

  FrameDistortion d;
  d.scale_min = std::numeric_limits<double>::infinity();
  d.scale_max = -std::numeric_limits<double>::infinity();
  // Point scale on a dense grid (scale varies smoothly, as 1 + x^2 / (2 R^2)); its extremes over
  // the box sit on the east or west edge, which the grid contains.
  constexpr int dense = 32;
  for (int j = 0; j <= dense; ++j) {
    for (int i = 0; i <= dense; ++i) {
      const double lon = box.lon_min_deg + (box.lon_max_deg - box.lon_min_deg) * i / dense;
      const double lat = box.lat_min_deg + (box.lat_max_deg - box.lat_min_deg) * j / dense;
      double x = 0.0, y = 0.0, gamma = 0.0, k = 0.0;
      projection().Forward(0.0, lat, relative_lon(lon, origin_lon_deg_), x, y, gamma, k);
      d.scale_min = std::min(d.scale_min, k);
      d.scale_max = std::max(d.scale_max, k);
      d.max_convergence_deg = std::max(d.max_convergence_deg, std::fabs(gamma));
    }
  }
  d.scale_bound = std::max(d.scale_max - 1.0, 1.0 - d.scale_min);
  d.depth_scale_error_per_km = 1000.0 / GeographicLib::Constants::WGS84_a();

  const std::size_t n = std::max<std::size_t>(grid_n, 2);
  std::vector<GeoPoint> points;
  std::vector<Vec3> local;
  points.reserve(n * n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      const double lon = box.lon_min_deg + (box.lon_max_deg - box.lon_min_deg) * static_cast<double>(i) /
                                               static_cast<double>(n - 1);
      const double lat = box.lat_min_deg + (box.lat_max_deg - box.lat_min_deg) * static_cast<double>(j) /
                                               static_cast<double>(n - 1);
      points.push_back({lon, lat, 0.0});
      local.push_back(to_local(points.back()));
    }
  }
  const GeographicLib::Geodesic& geod = GeographicLib::Geodesic::WGS84();
  for (std::size_t a = 0; a < points.size(); ++a) {
    for (std::size_t b = a + 1; b < points.size(); ++b) {
      double s12 = 0.0;
      geod.Inverse(points[a].lat_deg, points[a].lon_deg, points[b].lat_deg, points[b].lon_deg, s12);
      const double dx = local[a].x - local[b].x;
      const double dy = local[a].y - local[b].y;
      const double dl = std::sqrt(dx * dx + dy * dy);
      d.measured_max_relative_error = std::max(d.measured_max_relative_error, std::fabs(dl / s12 - 1.0));
      ++d.pairs;
    }
  }
  return d;
}

FrameInfo LocalFrame::info(const GeoBox& box) const {
  const FpEnvironmentGuard guard;

  FrameInfo fi;
  fi.origin_lon_deg = origin_lon_deg_;
  fi.origin_lat_deg = origin_lat_deg_;
  fi.method = method();
  const FrameDistortion d = distortion(box, 5);
  fi.max_distance_distortion = std::max(d.scale_bound, d.measured_max_relative_error);
  return fi;
}

}  // namespace auvplan
