// Exact-rational oracle for cubic B-splines (GMP mpq_class): the Cox-de Boor recursion of
// docs/design/algorithms.md#sec-4 and the derivative of the basis functions (Piegl & Tiller, The NURBS Book,
// Eq. 2.9), evaluated without rounding from the double control points and knots.
#pragma once

#include <gmpxx.h>

#include <array>
#include <cstddef>
#include <vector>

#include "auvplan/geometry/bspline_enclosure.hpp"

namespace auvplan::testing {

struct ExactVec3 {
  mpq_class x;
  mpq_class y;
  mpq_class z;
};

// num / den in canonical form (gmpxx's two-argument constructor does not canonicalise, and
// arithmetic on non-canonical values is undefined).
inline mpq_class rational(long num, long den) {
  mpq_class q(num, den);
  q.canonicalize();
  return q;
}

inline ExactVec3 exact(const Vec3& v) { return {mpq_class(v.x), mpq_class(v.y), mpq_class(v.z)}; }

// True if the exact point lies in the box (the box bounds are doubles, compared exactly).
inline bool box_contains_exact(const IntervalVec3& box, const ExactVec3& p) {
  return cmp(p.x, box.x.lo()) >= 0 && cmp(p.x, box.x.hi()) <= 0 && cmp(p.y, box.y.lo()) >= 0 &&
         cmp(p.y, box.y.hi()) <= 0 && cmp(p.z, box.z.lo()) >= 0 && cmp(p.z, box.z.hi()) <= 0;
}

// The spline's data as exact rationals.
struct ExactSpline {
  std::vector<mpq_class> knots;
  std::vector<ExactVec3> points;

  explicit ExactSpline(const CubicBSpline& spline) {
    for (double u : spline.knots()) knots.emplace_back(u);
    for (const Vec3& p : spline.control_points()) points.push_back(exact(p));
  }
};

// Value, first and second derivative of the polynomial piece of knot span s (u_s < u_{s+1}) at the
// rational u (normally in [u_s, u_{s+1}]; the closed span, so that both end points of a span
// belong to it). Cox-de Boor with N_{i,0} = 1 exactly for i = s, restricted to the basis functions
// that are not identically zero on the span (the other terms of the recursion vanish).
struct ExactJet {
  ExactVec3 value;
  ExactVec3 first;
  ExactVec3 second;
};

inline ExactJet exact_jet(const ExactSpline& spline, std::size_t s, const mpq_class& u) {
  const auto& t = spline.knots;
  // n_q[q][i - (s - 3)]: N_{i,q}(u) for i = s-3 .. s (zero outside [s-q, s]).
  std::array<std::array<mpq_class, 5>, 4> n{};
  n[0][3] = 1;
  for (std::size_t q = 1; q <= 3; ++q) {
    for (std::size_t i = s - q; i <= s; ++i) {
      const std::size_t li = i - (s - 3);
      mpq_class value = 0;
      const mpq_class left_den = t[i + q] - t[i];
      if (sgn(left_den) != 0 && sgn(n[q - 1][li]) != 0) value += (u - t[i]) / left_den * n[q - 1][li];
      const mpq_class right_den = t[i + q + 1] - t[i + 1];
      if (sgn(right_den) != 0 && li + 1 <= 3 && sgn(n[q - 1][li + 1]) != 0) {
        value += (t[i + q + 1] - u) / right_den * n[q - 1][li + 1];
      }
      n[q][li] = value;
    }
  }
  // Derivatives of the basis: N'_{i,q} = q/(t_{i+q}-t_i) N_{i,q-1} - q/(t_{i+q+1}-t_{i+1}) N_{i+1,q-1}.
  auto d_basis = [&](const std::array<mpq_class, 5>& lower, std::size_t q, std::size_t i) {
    const std::size_t li = i - (s - 3);
    mpq_class value = 0;
    const mpq_class left_den = t[i + q] - t[i];
    if (sgn(left_den) != 0) value += mpq_class(static_cast<long>(q)) / left_den * lower[li];
    const mpq_class right_den = t[i + q + 1] - t[i + 1];
    if (sgn(right_den) != 0 && li + 1 <= 4) value -= mpq_class(static_cast<long>(q)) / right_den * lower[li + 1];
    return value;
  };
  std::array<mpq_class, 5> d1_q2{};  // N'_{i,2}
  for (std::size_t i = s - 3; i <= s; ++i) d1_q2[i - (s - 3)] = d_basis(n[1], 2, i);
  std::array<mpq_class, 5> d1{};
  std::array<mpq_class, 5> d2{};
  for (std::size_t i = s - 3; i <= s; ++i) {
    d1[i - (s - 3)] = d_basis(n[2], 3, i);
    d2[i - (s - 3)] = d_basis(d1_q2, 3, i);
  }
  ExactJet jet;
  for (std::size_t i = s - 3; i <= s; ++i) {
    const std::size_t li = i - (s - 3);
    const ExactVec3& p = spline.points[i];
    jet.value.x += n[3][li] * p.x;
    jet.value.y += n[3][li] * p.y;
    jet.value.z += n[3][li] * p.z;
    jet.first.x += d1[li] * p.x;
    jet.first.y += d1[li] * p.y;
    jet.first.z += d1[li] * p.z;
    jet.second.x += d2[li] * p.x;
    jet.second.y += d2[li] * p.y;
    jet.second.z += d2[li] * p.z;
  }
  return jet;
}

// Every basis function N_{i,3}(u), i = 0..n, by the full Cox-de Boor recursion with the half-open
// rule N_{i,0}(u) = 1 iff u_i <= u < u_{i+1}, 0/0 := 0, and at u = u_max the last non-empty span
// closed (docs/design/algorithms.md#sec-4: C(1) = P_n).
inline std::vector<mpq_class> cox_de_boor_basis(const std::vector<mpq_class>& t, std::size_t control_count,
                                                const mpq_class& u) {
  const std::size_t m = t.size() - 1;
  std::vector<mpq_class> n(m, 0);
  const mpq_class& u_max = t[control_count];
  for (std::size_t i = 0; i < m; ++i) {
    if (t[i] <= u && u < t[i + 1]) n[i] = 1;
  }
  if (u == u_max) {
    for (std::size_t i = m; i-- > 0;) {
      if (t[i] < t[i + 1] && t[i + 1] == u_max) {
        n[i] = 1;
        break;
      }
    }
  }
  for (std::size_t q = 1; q <= 3; ++q) {
    std::vector<mpq_class> next(m - q, 0);
    for (std::size_t i = 0; i + q < m; ++i) {
      mpq_class value = 0;
      const mpq_class left_den = t[i + q] - t[i];
      if (sgn(left_den) != 0) value += (u - t[i]) / left_den * n[i];
      const mpq_class right_den = t[i + q + 1] - t[i + 1];
      if (sgn(right_den) != 0) value += (t[i + q + 1] - u) / right_den * n[i + 1];
      next[i] = value;
    }
    n.swap(next);
  }
  n.resize(control_count);
  return n;
}

}  // namespace auvplan::testing
