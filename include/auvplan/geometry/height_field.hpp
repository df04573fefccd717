// HeightField: a seabed given as a regular grid of elevations (z up, metres, negative below the sea
// surface), triangulated with two triangles per cell, and rigorous clearance of segments above it.
// Implemented in geometry/height_field.cpp.
//
// Grid: node (i, j) is at (origin_x_m + i * spacing_x_m, origin_y_m + j * spacing_y_m), elevation
// elevation_m[j * nx + i]. Cell (i, j) spans nodes i..i+1, j..j+1 and is split along the diagonal
// from node (i, j) to node (i+1, j+1) into two planar triangles. The surface is the union of those
// triangles; everything below is seabed.
#pragma once

#include <cstddef>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/vec3.hpp"
#include "auvplan/geometry/verdict.hpp"

namespace auvplan {

class HeightField {
 public:
  // Validates: nx, ny >= 2, spacings > 0 and finite, every value finite and in the input domain,
  // elevation_m.size() == nx * ny. Errors name the offending argument.
  static Expected<HeightField> create(double origin_x_m, double origin_y_m, double spacing_x_m, double spacing_y_m,
                                      std::size_t nx, std::size_t ny, std::vector<double> elevation_m);

  [[nodiscard]] double origin_x_m() const noexcept { return origin_x_m_; }
  [[nodiscard]] double origin_y_m() const noexcept { return origin_y_m_; }
  [[nodiscard]] double spacing_x_m() const noexcept { return spacing_x_m_; }
  [[nodiscard]] double spacing_y_m() const noexcept { return spacing_y_m_; }
  [[nodiscard]] std::size_t nx() const noexcept { return nx_; }
  [[nodiscard]] std::size_t ny() const noexcept { return ny_; }
  [[nodiscard]] double node_elevation_m(std::size_t i, std::size_t j) const noexcept { return elevation_m_[j * nx_ + i]; }
  [[nodiscard]] const std::vector<double>& elevations_m() const noexcept { return elevation_m_; }
  [[nodiscard]] double max_x_m() const noexcept;
  [[nodiscard]] double max_y_m() const noexcept;
  // True if, in every cell, the differences of node elevations that form the two triangles' slopes
  // are exact in binary64 (integer data, or neighbours within a factor 2: Sterbenz). The walk then
  // uses point slopes, which is faster; the result is rigorous either way.
  [[nodiscard]] bool exact_node_differences() const noexcept { return exact_node_differences_; }

 private:
  HeightField() = default;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double spacing_x_m_ = 1.0;
  double spacing_y_m_ = 1.0;
  std::size_t nx_ = 0;
  std::size_t ny_ = 0;
  std::vector<double> elevation_m_;
  bool exact_node_differences_ = false;
};

// Minimum over the segment of (segment elevation - seabed elevation) below it, enclosed.
struct VerticalClearance {
  Interval min_clearance_m;        // encloses the exact minimum vertical clearance
  double parameter_at_minimum = 0; // t in [0, 1] along the segment where the minimum is attained
                                   // (to within the enclosure: the exact clearance there is <= hi)
  std::size_t cells_crossed = 0;   // grid cells the segment's horizontal projection visits (may meet)
};

// Rigorous seabed elevation under (x, y); out_of_domain outside the grid.
Expected<Interval> seabed_elevation(const FpEnvironmentGuard& guard, const HeightField& field, double x_m, double y_m);
Expected<Interval> seabed_elevation(const HeightField& field, double x_m, double y_m);

// Exact (enclosed) minimum vertical clearance of a segment whose horizontal projection lies inside
// the grid; position_outside_data if any part of it is outside.
Expected<VerticalClearance> vertical_clearance(const FpEnvironmentGuard& guard, const HeightField& field,
                                               const Segment3& segment);
Expected<VerticalClearance> vertical_clearance(const HeightField& field, const Segment3& segment);

// "certainly above the seabed by at least margin_m": Proven if min_clearance.lo >= margin,
// Refuted if min_clearance.hi < margin, Unknown otherwise.
Verdict certainly_clear_by(const VerticalClearance& clearance, double margin_m) noexcept;

// Enclosure of the Euclidean distance from the segment to the triangulated surface (0 if they
// touch or cross), for final checks and hull-radius certification.
Expected<Interval> surface_distance(const FpEnvironmentGuard& guard, const HeightField& field, const Segment3& segment);
Expected<Interval> surface_distance(const HeightField& field, const Segment3& segment);

}  // namespace auvplan
