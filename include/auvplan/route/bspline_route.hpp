// BSplineRoute: the route model of docs/design/algorithms.md#sec-4, a clamped ("quasi-uniform") cubic
// B-spline whose control polygon is (S, S, S, F1..Fn, E, E, E), sampled at uniform parameters into
// the polyline the evaluator works on (seed Eq. 5-6).
//
// The sampling basis (span and the four non-zero basis weights of C, C' and C'' at every sample
// parameter) is tabulated once at set-up, so that sampling a route is 4 multiply-adds per
// coordinate per sample and allocates nothing (docs/evaluator.md, "Route").
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/vec3.hpp"

namespace auvplan {

struct BSplineRouteOptions {
  std::size_t free_points = 4;  // free control points F1..Fn (the decision vector has 3n entries)
  std::size_t samples = 100;    // n_s sample points at u_i = i / (n_s - 1) (docs/design/algorithms.md#z14)
  // Checks free_points >= 1 and 2 <= samples <= 100000.
  [[nodiscard]] Expected<void> validate() const;
};

class BSplineRoute {
 public:
  static constexpr std::size_t kDegree = 3;

  static Expected<BSplineRoute> create(const BSplineRouteOptions& options);

  [[nodiscard]] const BSplineRouteOptions& options() const noexcept { return options_; }
  [[nodiscard]] std::size_t free_point_count() const noexcept { return options_.free_points; }
  [[nodiscard]] std::size_t control_point_count() const noexcept { return options_.free_points + 6; }
  [[nodiscard]] std::size_t sample_count() const noexcept { return options_.samples; }
  [[nodiscard]] std::size_t decision_size() const noexcept { return 3 * options_.free_points; }
  // The clamped knot vector [0,0,0,0, 1/(n-2), ..., (n-3)/(n-2), 1,1,1,1] (n + 1 control points).
  [[nodiscard]] const std::vector<double>& knots() const noexcept { return knots_; }
  // Sample parameters u_i = i / (n_s - 1).
  [[nodiscard]] const std::vector<double>& sample_parameters() const noexcept { return sample_u_; }

  // (S, S, S, F1..Fn, E, E, E) into `control` (size control_point_count()).
  void assemble_control_points(const Vec3& start, const Vec3& end, std::span<const Vec3> free_points,
                               std::span<Vec3> control) const noexcept;

  // The curve at the tabulated sample parameters (size sample_count() each), from the control points.
  void sample(std::span<const Vec3> control, std::span<Vec3> points) const noexcept;
  void sample_first_derivative(std::span<const Vec3> control, std::span<Vec3> derivative) const noexcept;
  void sample_second_derivative(std::span<const Vec3> control, std::span<Vec3> derivative) const noexcept;
  // Both derivatives in one pass (the same values as the two calls above).
  void sample_derivatives(std::span<const Vec3> control, std::span<Vec3> first, std::span<Vec3> second) const noexcept;

  // The interior knots 1/(n-2), ..., (n-3)/(n-2) in increasing order (the breaks of the curve's
  // cubic pieces), and C, C' there (sizes interior_knots().size()), tabulated like the samples: the
  // evaluator's checks between the samples split a sample interval at the knots inside it
  // (docs/evaluator.md, "Between the samples").
  [[nodiscard]] std::span<const double> interior_knots() const noexcept { return interior_knots_; }
  void sample_interior_knots(std::span<const Vec3> control, std::span<Vec3> points, std::span<Vec3> first) const noexcept;

  // C(u) for any u in [0, 1] by de Boor's algorithm (docs/design/algorithms.md#sec-4); u = 1 gives E.
  [[nodiscard]] Vec3 evaluate(std::span<const Vec3> control, double u) const noexcept;
  // N_{i,3}(u) by the Cox-de Boor recursion (0/0 := 0), for tests of the tabulated basis.
  [[nodiscard]] double basis(std::size_t i, double u) const noexcept;
  // Index s of the span with knots[s] <= u < knots[s+1], degree <= s <= n (u = 1 -> last span).
  [[nodiscard]] std::size_t span_index(double u) const noexcept;

 private:
  BSplineRoute() = default;
  struct SampleBasis {
    std::size_t first_control = 0;  // index of the first of the 4 control points with non-zero weight
    double w[4] = {0, 0, 0, 0};     // N_{first+j,3}(u)
    double d1[4] = {0, 0, 0, 0};    // N'_{first+j,3}(u)
    double d2[4] = {0, 0, 0, 0};    // N''_{first+j,3}(u)
  };
  double basis_recursive(std::size_t i, std::size_t degree, double u) const noexcept;
  BSplineRouteOptions options_;
  std::vector<double> knots_;
  std::vector<double> sample_u_;
  std::vector<SampleBasis> sample_basis_;
  std::vector<double> interior_knots_;
  std::vector<SampleBasis> knot_basis_;
};

// The optimiser's decision frame (docs/design/algorithms.md#sec-2-12, decision docs/design/algorithms.md#z32): every coordinate has
// lower bound 0. Decision coordinate d maps to the local point region.min + d, so the bounds are
// [0, max - min] per axis. The route evaluated is the one through the mapped (rounded) local points.
class DecisionFrame {
 public:
  DecisionFrame(double min_x_m, double min_y_m, double min_z_m, double max_x_m, double max_y_m, double max_z_m,
                std::size_t free_points) noexcept;
  [[nodiscard]] std::size_t decision_size() const noexcept { return 3 * free_points_; }
  // [0, extent] per coordinate, ordered (F1x, F1y, F1z, F2x, ...).
  [[nodiscard]] std::vector<double> lower_bounds() const;
  [[nodiscard]] std::vector<double> upper_bounds() const;
  void to_local(std::span<const double> decision, std::span<Vec3> free_points) const noexcept;
  void to_decision(std::span<const Vec3> free_points, std::span<double> decision) const noexcept;

 private:
  Vec3 min_;
  Vec3 extent_;
  std::size_t free_points_;
};

}  // namespace auvplan
