// Clamped cubic B-spline route (docs/design/algorithms.md#sec-4; docs/evaluator.md "Route").
#include "auvplan/route/bspline_route.hpp"

#include <string>

#include "auvplan/geometry/fp_environment.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace auvplan {

Expected<void> BSplineRouteOptions::validate() const {
  if (free_points < 1) {
    return fail(ErrorCode::invalid_argument, "at least one free control point is required", "BSplineRouteOptions",
                "free_points");
  }
  if (samples < 2 || samples > 100000) {
    return fail(ErrorCode::invalid_argument, "sample count must be between 2 and 100000, got " + std::to_string(samples),
                "BSplineRouteOptions", "samples");
  }
  return {};
}

Expected<BSplineRoute> BSplineRoute::create(const BSplineRouteOptions& options) {
  const FpEnvironmentGuard guard;
  if (auto ok = options.validate(); !ok) return Unexpected(ok.error());
  BSplineRoute route;
  route.options_ = options;
  const std::size_t n = route.control_point_count() - 1;  // n + 1 control points
  // Clamped knots: degree + 1 zeros, n - degree uniform interior knots, degree + 1 ones.
  const std::size_t interior = n - kDegree;
  route.knots_.assign(kDegree + 1, 0.0);
  for (std::size_t i = 1; i <= interior; ++i) {
    route.knots_.push_back(static_cast<double>(i) / static_cast<double>(interior + 1));
  }
  route.knots_.insert(route.knots_.end(), kDegree + 1, 1.0);

  // The basis of C, C' and C'' at u (span and the four non-zero weights).
  auto tabulate = [&route](double u) {
    SampleBasis b;
    const std::size_t span = route.span_index(u);
    b.first_control = span - kDegree;
    const auto& k = route.knots_;
    for (std::size_t j = 0; j < 4; ++j) {
      const std::size_t i = b.first_control + j;
      b.w[j] = route.basis_recursive(i, 3, u);
      // N'_{i,3} = 3 N_{i,2}/(k[i+3]-k[i]) - 3 N_{i+1,2}/(k[i+4]-k[i+1]) (0/0 := 0).
      auto ratio = [](double num, double den) { return den == 0.0 ? 0.0 : num / den; };
      b.d1[j] = 3.0 * (ratio(route.basis_recursive(i, 2, u), k[i + 3] - k[i]) -
                       ratio(route.basis_recursive(i + 1, 2, u), k[i + 4] - k[i + 1]));
      // N'_{i,2} = 2 N_{i,1}/(k[i+2]-k[i]) - 2 N_{i+1,1}/(k[i+3]-k[i+1]).
      auto d_quadratic = [&](std::size_t m) {
        return 2.0 * (ratio(route.basis_recursive(m, 1, u), k[m + 2] - k[m]) -
                      ratio(route.basis_recursive(m + 1, 1, u), k[m + 3] - k[m + 1]));
      };
      b.d2[j] = 3.0 * (ratio(d_quadratic(i), k[i + 3] - k[i]) - ratio(d_quadratic(i + 1), k[i + 4] - k[i + 1]));
    }
    return b;
  };
  const std::size_t ns = options.samples;
  route.sample_u_.resize(ns);
  route.sample_basis_.resize(ns);
  for (std::size_t s = 0; s < ns; ++s) {
    const double u = s + 1 == ns ? 1.0 : static_cast<double>(s) / static_cast<double>(ns - 1);
    route.sample_u_[s] = u;
    route.sample_basis_[s] = tabulate(u);
  }
  for (std::size_t i = kDegree + 1; i + kDegree + 1 < route.knots_.size(); ++i) {
    route.interior_knots_.push_back(route.knots_[i]);
    route.knot_basis_.push_back(tabulate(route.knots_[i]));
  }
  return route;
}

std::size_t BSplineRoute::span_index(double u) const noexcept {
  const std::size_t n = control_point_count() - 1;
  if (u >= knots_[n + 1]) return n;  // u = 1: the last non-empty span (half-open convention)
  std::size_t s = kDegree;
  while (s < n && knots_[s + 1] <= u) ++s;
  return s;
}

double BSplineRoute::basis_recursive(std::size_t i, std::size_t degree, double u) const noexcept {
  if (degree == 0) {
    if (u >= 1.0) return i == span_index(1.0) ? 1.0 : 0.0;  // closed last span at u = 1
    return knots_[i] <= u && u < knots_[i + 1] ? 1.0 : 0.0;
  }
  double value = 0.0;
  const double left_den = knots_[i + degree] - knots_[i];
  if (left_den != 0.0) value += (u - knots_[i]) / left_den * basis_recursive(i, degree - 1, u);
  const double right_den = knots_[i + degree + 1] - knots_[i + 1];
  if (right_den != 0.0) value += (knots_[i + degree + 1] - u) / right_den * basis_recursive(i + 1, degree - 1, u);
  return value;
}

double BSplineRoute::basis(std::size_t i, double u) const noexcept {
  const FpEnvironmentGuard guard;
  return basis_recursive(i, 3, u);
}

void BSplineRoute::assemble_control_points(const Vec3& start, const Vec3& end, std::span<const Vec3> free_points,
                                           std::span<Vec3> control) const noexcept {
  control[0] = control[1] = control[2] = start;
  for (std::size_t i = 0; i < options_.free_points; ++i) control[3 + i] = free_points[i];
  const std::size_t last = control_point_count() - 1;
  control[last] = control[last - 1] = control[last - 2] = end;
}

namespace {
// sum_j w[j] p_j, evaluated left to right: ((w0 p0 + w1 p1) + w2 p2) + w3 p3 per coordinate. With
// SSE2, x and y share a register: each lane's multiply and add is the correctly rounded IEEE-754
// result, so the lanes are bit for bit the scalar expressions (the B-spline tests compare them).
template <class Weights>
void combine(std::span<const Vec3> control, std::size_t first, const Weights& w, Vec3& out) noexcept {
  const Vec3& p0 = control[first];
  const Vec3& p1 = control[first + 1];
  const Vec3& p2 = control[first + 2];
  const Vec3& p3 = control[first + 3];
#if defined(__SSE2__)
  __m128d xy = _mm_mul_pd(_mm_set1_pd(w[0]), _mm_loadu_pd(&p0.x));
  xy = _mm_add_pd(xy, _mm_mul_pd(_mm_set1_pd(w[1]), _mm_loadu_pd(&p1.x)));
  xy = _mm_add_pd(xy, _mm_mul_pd(_mm_set1_pd(w[2]), _mm_loadu_pd(&p2.x)));
  xy = _mm_add_pd(xy, _mm_mul_pd(_mm_set1_pd(w[3]), _mm_loadu_pd(&p3.x)));
  _mm_storeu_pd(&out.x, xy);
#else
  out.x = w[0] * p0.x + w[1] * p1.x + w[2] * p2.x + w[3] * p3.x;
  out.y = w[0] * p0.y + w[1] * p1.y + w[2] * p2.y + w[3] * p3.y;
#endif
  out.z = w[0] * p0.z + w[1] * p1.z + w[2] * p2.z + w[3] * p3.z;
}
}  // namespace

void BSplineRoute::sample(std::span<const Vec3> control, std::span<Vec3> points) const noexcept {
  const FpEnvironmentGuard guard;
  const std::size_t ns = sample_basis_.size();
  for (std::size_t s = 0; s < ns; ++s) combine(control, sample_basis_[s].first_control, sample_basis_[s].w, points[s]);
  // The curve interpolates S and E exactly (clamped knots): use the exact end points so that the
  // route starts and ends where the scenario says, free of the rounding of the weighted sum.
  points[0] = control[0];
  points[ns - 1] = control[control_point_count() - 1];
}

void BSplineRoute::sample_first_derivative(std::span<const Vec3> control, std::span<Vec3> derivative) const noexcept {
  const FpEnvironmentGuard guard;
  for (std::size_t s = 0; s < sample_basis_.size(); ++s) {
    combine(control, sample_basis_[s].first_control, sample_basis_[s].d1, derivative[s]);
  }
}

void BSplineRoute::sample_derivatives(std::span<const Vec3> control, std::span<Vec3> first,
                                      std::span<Vec3> second) const noexcept {
  const FpEnvironmentGuard guard;
  for (std::size_t s = 0; s < sample_basis_.size(); ++s) {
    combine(control, sample_basis_[s].first_control, sample_basis_[s].d1, first[s]);
    combine(control, sample_basis_[s].first_control, sample_basis_[s].d2, second[s]);
  }
}

void BSplineRoute::sample_interior_knots(std::span<const Vec3> control, std::span<Vec3> points,
                                         std::span<Vec3> first) const noexcept {
  for (std::size_t k = 0; k < knot_basis_.size(); ++k) {
    combine(control, knot_basis_[k].first_control, knot_basis_[k].w, points[k]);
    combine(control, knot_basis_[k].first_control, knot_basis_[k].d1, first[k]);
  }
}

void BSplineRoute::sample_second_derivative(std::span<const Vec3> control, std::span<Vec3> derivative) const noexcept {
  const FpEnvironmentGuard guard;
  for (std::size_t s = 0; s < sample_basis_.size(); ++s) {
    combine(control, sample_basis_[s].first_control, sample_basis_[s].d2, derivative[s]);
  }
}

Vec3 BSplineRoute::evaluate(std::span<const Vec3> control, double u) const noexcept {
  const FpEnvironmentGuard guard;
  const std::size_t s = span_index(u);
  Vec3 d[4];
  for (std::size_t j = 0; j <= kDegree; ++j) d[j] = control[s - kDegree + j];
  for (std::size_t r = 1; r <= kDegree; ++r) {
    for (std::size_t j = kDegree; j >= r; --j) {
      const double lo = knots_[s - kDegree + j];
      const double den = knots_[s + 1 + j - r] - lo;
      const double alpha = den == 0.0 ? 0.0 : (u - lo) / den;
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[kDegree];
}

DecisionFrame::DecisionFrame(double min_x_m, double min_y_m, double min_z_m, double max_x_m, double max_y_m,
                             double max_z_m, std::size_t free_points) noexcept
    : min_{min_x_m, min_y_m, min_z_m}, free_points_(free_points) {
  const FpEnvironmentGuard guard;  // the bounds of the search space, whatever the caller's FP state
  extent_ = {max_x_m - min_x_m, max_y_m - min_y_m, max_z_m - min_z_m};
}

std::vector<double> DecisionFrame::lower_bounds() const { return std::vector<double>(decision_size(), 0.0); }

std::vector<double> DecisionFrame::upper_bounds() const {
  std::vector<double> ub(decision_size());
  for (std::size_t i = 0; i < free_points_; ++i) {
    ub[3 * i] = extent_.x;
    ub[3 * i + 1] = extent_.y;
    ub[3 * i + 2] = extent_.z;
  }
  return ub;
}

void DecisionFrame::to_local(std::span<const double> decision, std::span<Vec3> free_points) const noexcept {
  const FpEnvironmentGuard guard;
  for (std::size_t i = 0; i < free_points_; ++i) {
    free_points[i] = {min_.x + decision[3 * i], min_.y + decision[3 * i + 1], min_.z + decision[3 * i + 2]};
  }
}

void DecisionFrame::to_decision(std::span<const Vec3> free_points, std::span<double> decision) const noexcept {
  const FpEnvironmentGuard guard;
  for (std::size_t i = 0; i < free_points_; ++i) {
    decision[3 * i] = free_points[i].x - min_.x;
    decision[3 * i + 1] = free_points[i].y - min_.y;
    decision[3 * i + 2] = free_points[i].z - min_.z;
  }
}

}  // namespace auvplan
