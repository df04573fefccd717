// LocalFrame: WGS84 geographic coordinates (lon, lat in degrees, depth in metres positive down) to
// auvplan's local metric frame (x east, y north, z up, metres; vec3.hpp) about a stated origin,
// and back. docs/frames.md derives the distortion bound and records the measured numbers.
//
// Horizontal: transverse Mercator on the WGS84 ellipsoid (GeographicLib::TransverseMercator, scale
// 1 on the central meridian), central meridian through the origin, northing shifted so that the
// origin maps to (0, 0). It is conformal, so the only error of a local distance is the point scale
// k >= 1, and directions only rotate by the meridian convergence gamma (both known in closed form
// at every point). Vertical: z = -depth exactly (the sea surface is z = 0 everywhere; a tangent
// plane would put the surface 3 km below z = 0 at 200 km from the origin).
#pragma once

#include <cstddef>
#include <string>

#include "auvplan/config.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan {

struct GeoPoint {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
  double depth_m = 0.0;  // positive down
};

// A lon/lat box (degrees), lon_min < lon_max, lat_min < lat_max, not crossing the antimeridian.
struct GeoBox {
  double lon_min_deg = 0.0, lon_max_deg = 0.0;
  double lat_min_deg = 0.0, lat_max_deg = 0.0;
};

// Distortion of the frame over a region: analytic bound from the point scale and the measured
// comparison of local Euclidean distances with geodesic distances (GeographicLib::Geodesic).
struct FrameDistortion {
  double scale_min = 1.0;                  // min point scale k over the region (sampled densely)
  double scale_max = 1.0;                  // max point scale k over the region
  double scale_bound = 0.0;                // max(scale_max - 1, 1 - scale_min): bounds |d_local/d_geo - 1|
  double measured_max_relative_error = 0;  // max |d_local/d_geo - 1| over the point pairs
  std::size_t pairs = 0;                   // point pairs compared
  double max_convergence_deg = 0.0;        // max |gamma| over the region (rotation of local x from east)
  double depth_scale_error_per_km = 0.0;   // extra relative horizontal error per km of depth (1/R)
};

class LocalFrame {
 public:
  // Validates the origin (finite, |lat| < 89.5 deg, lon in [-540, 540]).
  static Expected<LocalFrame> create(double origin_lon_deg, double origin_lat_deg);

  [[nodiscard]] double origin_lon_deg() const noexcept { return origin_lon_deg_; }
  [[nodiscard]] double origin_lat_deg() const noexcept { return origin_lat_deg_; }
  [[nodiscard]] static const char* method() noexcept;

  // Geographic -> local. Longitudes are taken modulo 360 relative to the origin.
  [[nodiscard]] Vec3 to_local(const GeoPoint& p) const;
  [[nodiscard]] GeoPoint to_geographic(const Vec3& p) const;
  // Meridian convergence at a geographic point (degrees): add it to a geographic direction
  // (counter-clockwise from east) to get the direction in the local frame.
  [[nodiscard]] double convergence_deg(double lon_deg, double lat_deg) const;
  // Point scale k at a geographic point (local length / ellipsoid length).
  [[nodiscard]] double point_scale(double lon_deg, double lat_deg) const;

  // The largest axis-aligned local rectangle inside the image of the lon/lat box (edges sampled
  // every 1/64 of the box side, then shrunk by 1 m so that curvature between samples stays inside).
  // min_z/max_z come from the depth range.
  [[nodiscard]] RegionBox inner_region(const GeoBox& box, double depth_min_m, double depth_max_m) const;

  // Distortion over a lon/lat box: the point scale on a grid_n x grid_n grid and the distances of
  // every pair of points of that grid (grid_n^2 (grid_n^2 - 1) / 2 pairs).
  [[nodiscard]] FrameDistortion distortion(const GeoBox& box, std::size_t grid_n = 9) const;

  [[nodiscard]] FrameInfo info(const GeoBox& box) const;

 private:
  LocalFrame() = default;
  double origin_lon_deg_ = 0.0;
  double origin_lat_deg_ = 0.0;
  double origin_northing_m_ = 0.0;
};

}  // namespace auvplan
