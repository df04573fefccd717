// Height-field seabed: validation, rigorous elevation and rigorous minimum vertical clearance of a
// segment (docs/numerics-heightfield.md; docs/design/conventions.md#seabed-clearance).
//
// Notation (docs/numerics-heightfield.md section 2): grid coordinates u = (x - x0) / hx,
// v = (y - y0) / hy, w = u - v. The triangulation is the arrangement of the lines u = m, v = j and
// w = k (integers): cell (m, j) is split by its diagonal w = m - j into
//   LR (nodes (m,j), (m+1,j), (m+1,j+1)):  u <= m+1,  v >= j,    w >= m - j
//   UL (nodes (m,j), (m,j+1), (m+1,j+1)):  u >= m,    v <= j+1,  w <= m - j.
// Along the segment P(t) = a + t (b - a), each triangle's plane gives a clearance that is linear in
// t: c_T(t) = C0 + t C1. The set of t for which P(t) lies in the closed triangle is an interval
// [alpha, beta] (convexity), so min c = min over triangles of min(c_T(alpha), c_T(beta)).
//
// Rigour without exact combinatorics: for every triangle that the segment may meet we compute a
// SUPERSET [s_lo, s_hi] of [alpha, beta] (from outward crossing-parameter enclosures); c_T is
// linear, so min(c_T(s_lo), c_T(s_hi)) <= min over [alpha, beta] of c_T: the minimum over all such
// triangles of the interval-evaluated lower bounds is a lower bound of the true minimum, whatever
// rounding did to the walk. For the upper bound we only use points t that are CERTAINLY on the
// segment and certainly in the triangle (a SUBSET range), where c(t) = c_T(t) exactly; or, where no
// such subset exists (segments along grid lines, through nodes), a box evaluation of the surface
// over every triangle that may contain P(t). Any c(t) is >= the minimum, so the least upper bound
// found is an upper bound of the minimum.
#include "auvplan/geometry/height_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace auvplan {

namespace {

constexpr const char* kCreateSource = "HeightField::create";

// Largest grid dimension: indices stay exact in doubles and in int64 arithmetic.
constexpr std::size_t kMaxNodesPerAxis = std::size_t{1} << 26;

Expected<void> check_coordinate(double value, const char* field) {
  if (!std::isfinite(value)) {
    return fail(ErrorCode::non_finite_input,
                std::string("expected a finite number, got ") + std::to_string(value), kCreateSource, field);
  }
  if (std::fabs(value) > kMaxCoordinateMagnitude_m) {
    return fail(ErrorCode::out_of_domain,
                std::string("expected |value| <= 1e7 m (the input domain), got ") + std::to_string(value),
                kCreateSource, field);
  }
  return {};
}

Expected<void> check_spacing(double value, const char* field) {
  if (!std::isfinite(value)) {
    return fail(ErrorCode::non_finite_input, "expected a finite grid spacing, got " + std::to_string(value),
                kCreateSource, field);
  }
  if (!(value > 0.0)) {
    return fail(ErrorCode::invalid_argument, "expected a grid spacing > 0 m, got " + std::to_string(value),
                kCreateSource, field);
  }
  if (value > kMaxCoordinateMagnitude_m) {
    return fail(ErrorCode::out_of_domain, "expected a grid spacing <= 1e7 m, got " + std::to_string(value),
                kCreateSource, field);
  }
  return {};
}

// ---- small interval helpers specialised for the walk (all outward rounded) -----------------

// t * c for a point t >= 0 (t in [0, 1]): one product per bound.
inline Interval times_nonnegative(double t, const Interval& c) noexcept {
  return {round_down(t * c.lo()), round_up(t * c.hi())};
}

// Upper bound of C0 + t C1 at a point t in [0, 1].
inline double linear_hi(const Interval& c0, const Interval& c1, double t) noexcept {
  return round_up(c0.hi() + round_up(t * c1.hi()));
}

// The exact difference of two doubles, enclosed.
inline Interval diff(double a, double b) noexcept {
  return Interval(a) - Interval(b);
}

inline std::int64_t floor_index(double x) noexcept {
  // Callers pass values proven to lie within the grid's index range up to rounding; the clamp
  // only keeps the conversion defined.
  const double f = std::floor(x);
  if (!(f > -1e15)) return std::int64_t{-1000000000000000};
  if (f > 1e15) return std::int64_t{1000000000000000};
  return static_cast<std::int64_t>(f);
}

inline std::int64_t clamp_index(std::int64_t i, std::int64_t lo, std::int64_t hi) noexcept {
  return i < lo ? lo : (i > hi ? hi : i);
}

// The sign of a difference b - a of two doubles is exact (floating subtraction of distinct
// doubles never yields zero under gradual underflow, and preserves order).
inline int exact_sign_of_difference(double b, double a) noexcept {
  return b > a ? 1 : (b < a ? -1 : 0);
}

// Per-segment data: grid coordinates of the start point and their rates along t, enclosed.
struct SegmentInGrid {
  Interval u0, v0, w0, u1, v1;
  Interval du, dv, dw;
  Interval z0, dz;
  int du_sign = 0;  // exact signs of du and dv; dw_sign 2 means "not decided"
  int dv_sign = 0;
  int dw_sign = 0;
};

// x / h for a positive point h: the quotient is monotone in x.
inline Interval divide_by_positive(const Interval& x, double h) noexcept {
  return {round_down(x.lo() / h), round_up(x.hi() / h)};
}

SegmentInGrid prepare(const HeightField& f, const Segment3& s) noexcept {
  SegmentInGrid g;
  const double hx = f.spacing_x_m();
  const double hy = f.spacing_y_m();
  g.u0 = divide_by_positive(diff(s.a.x, f.origin_x_m()), hx);
  g.v0 = divide_by_positive(diff(s.a.y, f.origin_y_m()), hy);
  g.u1 = divide_by_positive(diff(s.b.x, f.origin_x_m()), hx);
  g.v1 = divide_by_positive(diff(s.b.y, f.origin_y_m()), hy);
  g.du = divide_by_positive(diff(s.b.x, s.a.x), hx);
  g.dv = divide_by_positive(diff(s.b.y, s.a.y), hy);
  g.w0 = g.u0 - g.v0;
  g.dw = g.du - g.dv;
  g.z0 = Interval(s.a.z);
  g.dz = diff(s.b.z, s.a.z);
  g.du_sign = exact_sign_of_difference(s.b.x, s.a.x);
  g.dv_sign = exact_sign_of_difference(s.b.y, s.a.y);
  if (g.dw.lo() > 0.0) {
    g.dw_sign = 1;
  } else if (g.dw.hi() < 0.0) {
    g.dw_sign = -1;
  } else if (g.du_sign == 0 && g.dv_sign == 0) {
    g.dw_sign = 0;
  } else {
    g.dw_sign = 2;
  }
  return g;
}

// Superset and subset of the t-range in [0, 1] where a linear constraint holds.
struct TRange {
  double sup_lo = 0.0, sup_hi = 1.0;  // contains every t where the constraints hold
  double sub_lo = 0.0, sub_hi = 1.0;  // every t in here certainly satisfies the constraints
  [[nodiscard]] bool possibly_nonempty() const noexcept { return sup_lo <= sup_hi; }
  [[nodiscard]] bool certainly_nonempty() const noexcept { return sub_lo <= sub_hi; }
};

// Enclosure of the crossing parameter of q(t) = q0 + t dq with the line q = level (dq != 0).
// The divisor's sign is known from its bounds, so each bound needs one quotient; a divisor whose
// enclosure touches zero takes the general division (whole line).
inline Interval crossing(const Interval& q0, const Interval& dq, double level) noexcept {
  const double n_lo = round_down(level - q0.hi());
  const double n_hi = round_up(level - q0.lo());
  if (dq.lo() > 0.0) {
    return {round_down(n_lo / (n_lo >= 0.0 ? dq.hi() : dq.lo())),
            round_up(n_hi / (n_hi >= 0.0 ? dq.lo() : dq.hi()))};
  }
  if (dq.hi() < 0.0) {
    // n / d = (-n) / (-d) with -d > 0.
    const double m_lo = -n_hi, m_hi = -n_lo, d_lo = -dq.hi(), d_hi = -dq.lo();
    return {round_down(m_lo / (m_lo >= 0.0 ? d_hi : d_lo)), round_up(m_hi / (m_hi >= 0.0 ? d_lo : d_hi))};
  }
  return Interval(n_lo, n_hi) / dq;
}

// Bounds of a product of two finite intervals, one bound at a time (the walk needs lower bounds
// first and upper bounds only when they can improve the result).
inline double product_hi(const Interval& a, const Interval& b) noexcept {
  return round_up(
      std::max(std::max(a.lo() * b.lo(), a.lo() * b.hi()), std::max(a.hi() * b.lo(), a.hi() * b.hi())));
}
inline double product_lo(const Interval& a, const Interval& b) noexcept {
  return round_down(
      std::min(std::min(a.lo() * b.lo(), a.lo() * b.hi()), std::min(a.hi() * b.lo(), a.hi() * b.hi())));
}

// Crossing parameters of one family of lines q = level along the segment, by multiplication with
// an enclosure of 1 / dq (a multiplication is several times cheaper than a division, and each
// cell needs two crossings). For dq in [a, b] not containing zero, 1/dq lies in [1/b, 1/a].
struct CrossingSolver {
  Interval q0;
  Interval dq;
  Interval inverse;
  bool use_inverse = false;
  CrossingSolver() = default;
  CrossingSolver(const Interval& start, const Interval& rate) noexcept : q0(start), dq(rate) {
    if (rate.lo() > 0.0 || rate.hi() < 0.0) {
      inverse = Interval(round_down(1.0 / rate.hi()), round_up(1.0 / rate.lo()));
      use_inverse = true;
    }
  }
  [[nodiscard]] Interval at(double level) const noexcept {
    if (!use_inverse) return crossing(q0, dq, level);
    const Interval n(round_down(level - q0.hi()), round_up(level - q0.lo()));
    return {product_lo(n, inverse), product_hi(n, inverse)};
  }
};

// Applies "q(t) >= level" (at_least) or "q(t) <= level" to r. `sign` is the exact sign of dq (0:
// constant; 2: undecided); `cross` encloses the crossing parameter when the sign is +-1; q0 and q1
// enclose q(0) and q(1).
inline void apply_constraint(TRange& r, bool at_least, int sign, const Interval& cross, const Interval& q0,
                             const Interval& q1, double level) noexcept {
  if (sign == 1 || sign == -1) {
    // q increasing and q >= level, or q decreasing and q <= level: t >= t*.
    if ((sign == 1) == at_least) {
      r.sup_lo = std::max(r.sup_lo, cross.lo());
      r.sub_lo = std::max(r.sub_lo, cross.hi());
    } else {
      r.sup_hi = std::min(r.sup_hi, cross.hi());
      r.sub_hi = std::min(r.sub_hi, cross.lo());
    }
    return;
  }
  // Constant or nearly parallel: decide from the two end values (q is linear in t).
  const bool end0_certain = at_least ? q0.lo() >= level : q0.hi() <= level;
  const bool end1_certain = at_least ? q1.lo() >= level : q1.hi() <= level;
  const bool end0_impossible = at_least ? q0.hi() < level : q0.lo() > level;
  const bool end1_impossible = at_least ? q1.hi() < level : q1.lo() > level;
  if (end0_impossible && end1_impossible) {
    r.sup_lo = 1.0;
    r.sup_hi = 0.0;
  }
  if (!(end0_certain && end1_certain)) {
    r.sub_lo = 1.0;
    r.sub_hi = 0.0;
  }
}

// Plane of one triangle in local cell coordinates: S = h00 + g1 (u - m) + g2 (v - j).
struct TrianglePlane {
  Interval h00, g1, g2;
};

inline TrianglePlane plane_lr(const HeightField& f, std::size_t m, std::size_t j) noexcept {
  const double h00 = f.node_elevation_m(m, j);
  const double h10 = f.node_elevation_m(m + 1, j);
  const double h11 = f.node_elevation_m(m + 1, j + 1);
  return {Interval(h00), diff(h10, h00), diff(h11, h10)};
}
inline TrianglePlane plane_ul(const HeightField& f, std::size_t m, std::size_t j) noexcept {
  const double h00 = f.node_elevation_m(m, j);
  const double h01 = f.node_elevation_m(m, j + 1);
  const double h11 = f.node_elevation_m(m + 1, j + 1);
  return {Interval(h00), diff(h11, h01), diff(h01, h00)};
}

// Surface elevation over a box of grid coordinates: the hull of the planes of every triangle whose
// closure may meet the box (the true point lies in one of them, whose plane gives S there).
Interval surface_over_box(const HeightField& f, const Interval& u, const Interval& v) noexcept {
  const auto last_m = static_cast<std::int64_t>(f.nx()) - 2;
  const auto last_j = static_cast<std::int64_t>(f.ny()) - 2;
  const std::int64_t m_lo = clamp_index(floor_index(u.lo()), 0, last_m);
  const std::int64_t m_hi = clamp_index(floor_index(u.hi()), 0, last_m);
  const std::int64_t j_lo = clamp_index(floor_index(v.lo()), 0, last_j);
  const std::int64_t j_hi = clamp_index(floor_index(v.hi()), 0, last_j);
  bool have = false;
  Interval result;
  for (std::int64_t m = m_lo; m <= m_hi; ++m) {
    const Interval um = u - Interval(static_cast<double>(m));
    for (std::int64_t j = j_lo; j <= j_hi; ++j) {
      const Interval vj = v - Interval(static_cast<double>(j));
      const Interval side = um - vj;  // >= 0 in LR, <= 0 in UL
      const auto mi = static_cast<std::size_t>(m);
      const auto ji = static_cast<std::size_t>(j);
      if (side.hi() >= 0.0) {
        const TrianglePlane p = plane_lr(f, mi, ji);
        const Interval s = p.h00 + p.g1 * um + p.g2 * vj;
        result = have ? hull(result, s) : s;
        have = true;
      }
      if (side.lo() <= 0.0) {
        const TrianglePlane p = plane_ul(f, mi, ji);
        const Interval s = p.h00 + p.g1 * um + p.g2 * vj;
        result = have ? hull(result, s) : s;
        have = true;
      }
    }
  }
  return result;
}

// Upper bound of the clearance c(t) at a point t in [0, 1] by box evaluation.
double clearance_hi_at(const HeightField& f, const SegmentInGrid& g, double t) noexcept {
  const Interval u = g.u0 + times_nonnegative(t, g.du);
  const Interval v = g.v0 + times_nonnegative(t, g.dv);
  const Interval z = g.z0 + times_nonnegative(t, g.dz);
  return (z - surface_over_box(f, u, v)).hi();
}

Expected<void> check_segment(const HeightField& f, const Segment3& s, const SegmentInGrid& g,
                             const char* source) {
  const struct {
    double value;
    const char* name;
  } coordinates[] = {{s.a.x, "segment.a.x"}, {s.a.y, "segment.a.y"}, {s.a.z, "segment.a.z"},
                     {s.b.x, "segment.b.x"}, {s.b.y, "segment.b.y"}, {s.b.z, "segment.b.z"}};
  for (const auto& c : coordinates) {
    if (!std::isfinite(c.value)) {
      return fail(ErrorCode::non_finite_input, "expected a finite coordinate, got " + std::to_string(c.value),
                  source, c.name);
    }
    if (std::fabs(c.value) > kMaxCoordinateMagnitude_m) {
      return fail(ErrorCode::out_of_domain, "expected |coordinate| <= 1e7 m, got " + std::to_string(c.value),
                  source, c.name);
    }
  }
  const double last_u = static_cast<double>(f.nx() - 1);
  const double last_v = static_cast<double>(f.ny() - 1);
  // Rejected only when certainly outside; within rounding of the border the edge cells' planes
  // are used (docs/numerics-heightfield.md, "Limits").
  const struct {
    Interval grid;
    double last;
    const char* name;
    double value;
    bool is_x;
  } checks[] = {{g.u0, last_u, "segment.a.x", s.a.x, true},
                {g.v0, last_v, "segment.a.y", s.a.y, false},
                {g.u1, last_u, "segment.b.x", s.b.x, true},
                {g.v1, last_v, "segment.b.y", s.b.y, false}};
  for (const auto& c : checks) {
    if (c.grid.hi() < 0.0 || c.grid.lo() > c.last) {
      // The extent is computed only for the message (max_*_m() takes a guard of its own).
      const double lo = c.is_x ? f.origin_x_m() : f.origin_y_m();
      const double hi = c.is_x ? f.max_x_m() : f.max_y_m();
      return fail(ErrorCode::position_outside_data,
                  "expected a coordinate inside the height field [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "] m, got " + std::to_string(c.value),
                  source, c.name);
    }
  }
  return {};
}

// a - b is exact iff the TwoSum error term of a + (-b) is zero (Knuth, TAOCP vol. 2, 4.2.2;
// valid in round-to-nearest without overflow).
bool difference_is_exact(double a, double b) noexcept {
  const double s = a - b;
  const double bb = s - a;
  const double err = (a - (s - bb)) + (-b - bb);
  return err == 0.0;
}

bool all_node_differences_exact(const HeightField& f) noexcept {
  const FpEnvironmentGuard guard;
  for (std::size_t j = 0; j + 1 < f.ny(); ++j) {
    for (std::size_t i = 0; i + 1 < f.nx(); ++i) {
      const double h00 = f.node_elevation_m(i, j), h10 = f.node_elevation_m(i + 1, j);
      const double h01 = f.node_elevation_m(i, j + 1), h11 = f.node_elevation_m(i + 1, j + 1);
      if (!difference_is_exact(h10, h00) || !difference_is_exact(h11, h10) ||
          !difference_is_exact(h11, h01) || !difference_is_exact(h01, h00)) {
        return false;
      }
    }
  }
  return true;
}

// Upper bound of g * x for a point g.
inline double point_product_hi(double g, const Interval& x) noexcept {
  return round_up(std::max(g * x.lo(), g * x.hi()));
}

}  // namespace

// ---- HeightField -------------------------------------------------------------------------------

Expected<HeightField> HeightField::create(double origin_x_m, double origin_y_m, double spacing_x_m,
                                          double spacing_y_m, std::size_t nx, std::size_t ny,
                                          std::vector<double> elevation_m) {
  if (auto ok = check_coordinate(origin_x_m, "origin_x_m"); !ok) return Unexpected(ok.error());
  if (auto ok = check_coordinate(origin_y_m, "origin_y_m"); !ok) return Unexpected(ok.error());
  if (auto ok = check_spacing(spacing_x_m, "spacing_x_m"); !ok) return Unexpected(ok.error());
  if (auto ok = check_spacing(spacing_y_m, "spacing_y_m"); !ok) return Unexpected(ok.error());
  if (nx < 2 || nx > kMaxNodesPerAxis) {
    return fail(
        ErrorCode::invalid_argument,
        "expected 2 <= nx <= " + std::to_string(kMaxNodesPerAxis) + " grid nodes, got " + std::to_string(nx),
        kCreateSource, "nx");
  }
  if (ny < 2 || ny > kMaxNodesPerAxis) {
    return fail(
        ErrorCode::invalid_argument,
        "expected 2 <= ny <= " + std::to_string(kMaxNodesPerAxis) + " grid nodes, got " + std::to_string(ny),
        kCreateSource, "ny");
  }
  if (elevation_m.size() != nx * ny) {
    return fail(ErrorCode::invalid_argument,
                "expected nx * ny = " + std::to_string(nx * ny) + " elevations, got " +
                    std::to_string(elevation_m.size()),
                kCreateSource, "elevation_m");
  }
  {
    const FpEnvironmentGuard guard;
    // The far edge, outward rounded, must stay inside the input domain.
    const Interval far_x =
        Interval(origin_x_m) + Interval(static_cast<double>(nx - 1)) * Interval(spacing_x_m);
    const Interval far_y =
        Interval(origin_y_m) + Interval(static_cast<double>(ny - 1)) * Interval(spacing_y_m);
    if (far_x.magnitude() > kMaxCoordinateMagnitude_m) {
      return fail(ErrorCode::out_of_domain,
                  "expected the grid to end within |x| <= 1e7 m; origin_x_m + (nx - 1) * spacing_x_m = " +
                      std::to_string(far_x.hi()),
                  kCreateSource, "spacing_x_m");
    }
    if (far_y.magnitude() > kMaxCoordinateMagnitude_m) {
      return fail(ErrorCode::out_of_domain,
                  "expected the grid to end within |y| <= 1e7 m; origin_y_m + (ny - 1) * spacing_y_m = " +
                      std::to_string(far_y.hi()),
                  kCreateSource, "spacing_y_m");
    }
  }
  for (std::size_t k = 0; k < elevation_m.size(); ++k) {
    const double e = elevation_m[k];
    if (!std::isfinite(e) || std::fabs(e) > kMaxCoordinateMagnitude_m) {
      const std::string where = "elevation_m[" + std::to_string(k) + "]";
      const std::string node = " (node i=" + std::to_string(k % nx) + ", j=" + std::to_string(k / nx) + ")";
      if (!std::isfinite(e)) {
        return fail(ErrorCode::non_finite_input,
                    "expected a finite elevation" + node + ", got " + std::to_string(e), kCreateSource,
                    where);
      }
      return fail(ErrorCode::out_of_domain,
                  "expected |elevation| <= 1e7 m" + node + ", got " + std::to_string(e), kCreateSource,
                  where);
    }
  }
  HeightField field;
  field.origin_x_m_ = origin_x_m;
  field.origin_y_m_ = origin_y_m;
  field.spacing_x_m_ = spacing_x_m;
  field.spacing_y_m_ = spacing_y_m;
  field.nx_ = nx;
  field.ny_ = ny;
  field.elevation_m_ = std::move(elevation_m);
  field.exact_node_differences_ = all_node_differences_exact(field);
  return field;
}

double HeightField::max_x_m() const noexcept {
  const FpEnvironmentGuard guard;
  return origin_x_m_ + static_cast<double>(nx_ - 1) * spacing_x_m_;
}

double HeightField::max_y_m() const noexcept {
  const FpEnvironmentGuard guard;
  return origin_y_m_ + static_cast<double>(ny_ - 1) * spacing_y_m_;
}

// ---- queries -----------------------------------------------------------------------------------

Expected<Interval> seabed_elevation(const FpEnvironmentGuard& /*guard*/, const HeightField& field, double x_m,
                                    double y_m) {
  constexpr const char* source = "seabed_elevation";
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) {
    return fail(ErrorCode::non_finite_input, "expected finite coordinates", source,
                std::isfinite(x_m) ? "y_m" : "x_m");
  }
  const Interval u = diff(x_m, field.origin_x_m()) / Interval(field.spacing_x_m());
  const Interval v = diff(y_m, field.origin_y_m()) / Interval(field.spacing_y_m());
  if (u.hi() < 0.0 || u.lo() > static_cast<double>(field.nx() - 1)) {
    return fail(ErrorCode::out_of_domain,
                "expected x inside the height field [" + std::to_string(field.origin_x_m()) + ", " +
                    std::to_string(field.max_x_m()) + "] m, got " + std::to_string(x_m),
                source, "x_m");
  }
  if (v.hi() < 0.0 || v.lo() > static_cast<double>(field.ny() - 1)) {
    return fail(ErrorCode::out_of_domain,
                "expected y inside the height field [" + std::to_string(field.origin_y_m()) + ", " +
                    std::to_string(field.max_y_m()) + "] m, got " + std::to_string(y_m),
                source, "y_m");
  }
  return surface_over_box(field, u, v);
}

Expected<Interval> seabed_elevation(const HeightField& field, double x_m, double y_m) {
  const FpEnvironmentGuard guard;
  return seabed_elevation(guard, field, x_m, y_m);
}

Expected<VerticalClearance> vertical_clearance(const FpEnvironmentGuard& /*guard*/, const HeightField& field,
                                               const Segment3& segment) {
  constexpr const char* source = "vertical_clearance";
  const SegmentInGrid g = prepare(field, segment);
  if (auto ok = check_segment(field, segment, g, source); !ok) return Unexpected(ok.error());

  const auto last_m = static_cast<std::int64_t>(field.nx()) - 2;
  const auto last_j = static_cast<std::int64_t>(field.ny()) - 2;
  const std::int64_t m_first = clamp_index(floor_index(std::min(g.u0.lo(), g.u1.lo())), 0, last_m);
  const std::int64_t m_last = clamp_index(floor_index(std::max(g.u0.hi(), g.u1.hi())), 0, last_m);
  const Interval w1 = g.u1 - g.v1;

  const bool exact_slopes = field.exact_node_differences();
  double best_lo = std::numeric_limits<double>::infinity();
  double best_hi = std::numeric_limits<double>::infinity();
  double best_t = 0.0;
  std::size_t cells = 0;

  struct Candidate {
    double lo = std::numeric_limits<double>::infinity();
    std::size_t m = 0, j = 0;
    int half = 0;
    TRange range;
    Interval um, vj;
  } best_candidate;
  auto offer_upper = [&](double value_hi, double t) {
    if (value_hi < best_hi) {
      best_hi = value_hi;
      best_t = t;
    }
  };

  // Crossing parameters of the column lines u = m and u = m + 1 (when the segment is not parallel).
  const CrossingSolver u_solver(g.u0, g.du), v_solver(g.v0, g.dv), w_solver(g.w0, g.dw);
  auto u_cross = [&](std::int64_t m) { return u_solver.at(static_cast<double>(m)); };
  const bool forward_u = g.du_sign >= 0;
  const std::int64_t m_step = forward_u ? 1 : -1;
  const std::int64_t m_begin = forward_u ? m_first : m_last;
  const std::int64_t m_end = forward_u ? m_last + 1 : m_first - 1;
  // Upper bound of one triangle's clearance at certified points of its range (or, for a sliver or
  // boundary contact, by box evaluation at its superset's ends).
  auto offer_triangle_upper = [&](std::size_t mi, std::size_t ji, int half, const TRange& r,
                                  const Interval& um, const Interval& vj) {
    TrianglePlane p;
    if (exact_slopes) {
      const double h00 = field.node_elevation_m(mi, ji);
      const double h11 = field.node_elevation_m(mi + 1, ji + 1);
      const double corner =
          half == 0 ? field.node_elevation_m(mi + 1, ji) : field.node_elevation_m(mi, ji + 1);
      p = {Interval(h00), Interval(half == 0 ? corner - h00 : h11 - corner),
           Interval(half == 0 ? h11 - corner : corner - h00)};
    } else {
      p = half == 0 ? plane_lr(field, mi, ji) : plane_ul(field, mi, ji);
    }
    const Interval c0 = g.z0 - (p.h00 + p.g1 * um + p.g2 * vj);
    const Interval c1 = g.dz - (p.g1 * g.du + p.g2 * g.dv);
    if (r.certainly_nonempty()) {
      offer_upper(linear_hi(c0, c1, r.sub_lo), r.sub_lo);
      offer_upper(linear_hi(c0, c1, r.sub_hi), r.sub_hi);
    } else {
      offer_upper(clearance_hi_at(field, g, r.sup_lo), r.sup_lo);
      offer_upper(clearance_hi_at(field, g, r.sup_hi), r.sup_hi);
    }
  };

  // The walk. With in_loop_upper, every triangle whose lower bound beats the current upper bound
  // also offers its upper bound (the slower, always tight variant).
  auto walk = [&](bool in_loop_upper) {
    Interval cross_m;
    Interval cross_m1;
    if (g.du_sign != 0) cross_m = u_cross(forward_u ? m_begin : m_begin + 1);

    for (std::int64_t m = m_begin; m != m_end; m += m_step) {
      // Column slab u in [m, m+1]: superset t-range of the segment inside it.
      double col_lo = 0.0;
      double col_hi = 1.0;
      Interval cross_left;   // crossing with u = m
      Interval cross_right;  // crossing with u = m + 1
      if (g.du_sign != 0) {
        cross_m1 = u_cross(forward_u ? m + 1 : m);  // the far line of this column in travel order
        if (forward_u) {
          cross_left = cross_m;
          cross_right = cross_m1;
          col_lo = std::max(0.0, cross_left.lo());
          col_hi = std::min(1.0, cross_right.hi());
        } else {
          cross_right = cross_m;
          cross_left = cross_m1;
          col_lo = std::max(0.0, cross_right.lo());
          col_hi = std::min(1.0, cross_left.hi());
        }
        cross_m = cross_m1;
      }
      if (col_lo > col_hi) continue;
      // Rows met by the segment over that t-range (v is linear in t).
      const Interval v_a = g.v0 + times_nonnegative(col_lo, g.dv);
      const Interval v_b = g.v0 + times_nonnegative(col_hi, g.dv);
      const std::int64_t j_first = clamp_index(floor_index(std::min(v_a.lo(), v_b.lo())), 0, last_j);
      const std::int64_t j_last = clamp_index(floor_index(std::max(v_a.hi(), v_b.hi())), 0, last_j);
      const bool forward_v = g.dv_sign >= 0;
      const std::int64_t j_step = forward_v ? 1 : -1;
      const std::int64_t j_begin = forward_v ? j_first : j_last;
      const std::int64_t j_end = forward_v ? j_last + 1 : j_first - 1;

      const auto md = static_cast<double>(m);
      const Interval um = g.u0 - Interval(md);
      const Interval u_left0 = g.u0, u_left1 = g.u1;  // u at the ends, for the constant case
      Interval cross_v_next;
      if (g.dv_sign != 0) cross_v_next = v_solver.at(static_cast<double>(forward_v ? j_begin : j_begin + 1));
      for (std::int64_t j = j_begin; j != j_end; j += j_step) {
        const auto jd = static_cast<double>(j);
        Interval cross_bottom;  // v = j
        Interval cross_top;     // v = j + 1
        if (g.dv_sign != 0) {
          const Interval far = v_solver.at(forward_v ? jd + 1.0 : jd);
          if (forward_v) {
            cross_bottom = cross_v_next;
            cross_top = far;
          } else {
            cross_top = cross_v_next;
            cross_bottom = far;
          }
          cross_v_next = far;
        }
        const double k = md - jd;  // the cell's diagonal w = k
        Interval cross_diag;
        if (g.dw_sign == 1 || g.dw_sign == -1) cross_diag = w_solver.at(k);

        // Lower-right triangle: u <= m+1, v >= j, w >= k. Upper-left: u >= m, v <= j+1, w <= k.
        TRange lr;
        TRange ul;
        apply_constraint(lr, false, g.du_sign, cross_right, u_left0, u_left1, md + 1.0);
        apply_constraint(lr, true, g.dv_sign, cross_bottom, g.v0, g.v1, jd);
        apply_constraint(lr, true, g.dw_sign, cross_diag, g.w0, w1, k);
        apply_constraint(ul, true, g.du_sign, cross_left, u_left0, u_left1, md);
        apply_constraint(ul, false, g.dv_sign, cross_top, g.v0, g.v1, jd + 1.0);
        apply_constraint(ul, false, g.dw_sign, cross_diag, g.w0, w1, k);
        if (!lr.possibly_nonempty() && !ul.possibly_nonempty()) continue;
        ++cells;

        const auto mi = static_cast<std::size_t>(m);
        const auto ji = static_cast<std::size_t>(j);
        // Branch and bound: on this cell c(t) >= (lowest segment z over the cell's t-range) - (highest
        // node of the cell), since each plane stays between its vertices' elevations. A cell whose
        // bound is not below the best lower bound so far cannot lower it, nor hold a minimum that the
        // current [best_lo, best_hi] misses (docs/numerics-heightfield.md, section 3, "Cost").
        {
          const double t_first =
              std::min(lr.possibly_nonempty() ? lr.sup_lo : 1.0, ul.possibly_nonempty() ? ul.sup_lo : 1.0);
          const double t_last =
              std::max(lr.possibly_nonempty() ? lr.sup_hi : 0.0, ul.possibly_nonempty() ? ul.sup_hi : 0.0);
          const double seg_z_lo = std::min(round_down(g.z0.lo() + round_down(t_first * g.dz.lo())),
                                           round_down(g.z0.lo() + round_down(t_last * g.dz.lo())));
          const double cell_top =
              std::max(std::max(field.node_elevation_m(mi, ji), field.node_elevation_m(mi + 1, ji)),
                       std::max(field.node_elevation_m(mi, ji + 1), field.node_elevation_m(mi + 1, ji + 1)));
          if (round_down(seg_z_lo - cell_top) >= (in_loop_upper ? best_hi : best_lo)) continue;
        }
        const Interval vj = g.v0 - Interval(jd);
        for (int half = 0; half < 2; ++half) {
          const TRange& r = half == 0 ? lr : ul;
          // Computed even for a certainly empty range and then discarded by a select: the branch
          // would be mispredicted about half the time (many cells are met in one triangle only).
          // c_T(t) = C0 + t C1 with C0 = z0 - S(P(0)) on this plane, C1 = dz - g1 du - g2 dv.
          // Lower bounds first: C0.lo = z0 - (h00 + g1 um + g2 vj).hi, C1.lo likewise.
          double s0_hi = 0.0, s1_hi = 0.0;
          const double h00 = field.node_elevation_m(mi, ji);
          TrianglePlane p;
          double g1 = 0.0, g2 = 0.0;
          if (exact_slopes) {
            // Point slopes (exact differences, checked at creation).
            const double h11 = field.node_elevation_m(mi + 1, ji + 1);
            const double corner =
                half == 0 ? field.node_elevation_m(mi + 1, ji) : field.node_elevation_m(mi, ji + 1);
            g1 = half == 0 ? corner - h00 : h11 - corner;
            g2 = half == 0 ? h11 - corner : corner - h00;
            s0_hi = round_up(round_up(h00 + point_product_hi(g1, um)) + point_product_hi(g2, vj));
            s1_hi = round_up(point_product_hi(g1, g.du) + point_product_hi(g2, g.dv));
          } else {
            p = half == 0 ? plane_lr(field, mi, ji) : plane_ul(field, mi, ji);
            s0_hi = round_up(round_up(p.h00.hi() + product_hi(p.g1, um)) + product_hi(p.g2, vj));
            s1_hi = round_up(product_hi(p.g1, g.du) + product_hi(p.g2, g.dv));
          }
          const double c0_lo = round_down(g.z0.lo() - s0_hi);
          const double c1_lo = round_down(g.dz.lo() - s1_hi);
          const double lo_value = std::min(round_down(c0_lo + round_down(r.sup_lo * c1_lo)),
                                           round_down(c0_lo + round_down(r.sup_hi * c1_lo)));
          const double lo = r.possibly_nonempty() ? lo_value : std::numeric_limits<double>::infinity();
          best_lo = std::min(best_lo, lo);
          if (lo < best_candidate.lo) best_candidate = {lo, mi, ji, half, r, um, vj};
          if (in_loop_upper && lo < best_hi) offer_triangle_upper(mi, ji, half, r, um, vj);
        }
      }
    }
  };

  walk(false);
  // Upper bound from the triangle that gave the least lower bound: its clearance at certified
  // points of its range is normally within rounding of that lower bound, and the upper-bound work
  // is then done once per segment. When its range is poorly known (segments almost along a
  // diagonal, slivers) the interval can come out loose; the walk is then repeated with every
  // record-low triangle offering its upper bound.
  if (std::isfinite(best_candidate.lo)) {
    const Candidate& c = best_candidate;
    offer_triangle_upper(c.m, c.j, c.half, c.range, c.um, c.vj);
  }
  const double tight = 1e-9 * (1.0 + std::fabs(segment.a.z) + std::fabs(segment.b.z) + std::fabs(best_lo));
  if (!(best_hi - best_lo <= tight)) {
    cells = 0;
    walk(true);
  }
  if (!std::isfinite(best_hi)) {
    // No certified point was found (cannot happen for a segment inside the grid, but the end
    // points always give a valid upper bound).
    offer_upper(clearance_hi_at(field, g, 0.0), 0.0);
    offer_upper(clearance_hi_at(field, g, 1.0), 1.0);
  }
  if (!std::isfinite(best_lo) || best_lo > best_hi) {
    return fail(ErrorCode::internal, "vertical clearance walk found no triangle under the segment", source);
  }
  VerticalClearance result;
  result.min_clearance_m = Interval(best_lo, best_hi);
  result.parameter_at_minimum = best_t;
  result.cells_crossed = cells;
  return result;
}

Expected<VerticalClearance> vertical_clearance(const HeightField& field, const Segment3& segment) {
  const FpEnvironmentGuard guard;
  return vertical_clearance(guard, field, segment);
}

Verdict certainly_clear_by(const VerticalClearance& clearance, double margin_m) noexcept {
  if (std::isnan(margin_m)) return Verdict::Unknown;
  if (clearance.min_clearance_m.lo() >= margin_m) return Verdict::Proven;
  if (clearance.min_clearance_m.hi() < margin_m) return Verdict::Refuted;
  return Verdict::Unknown;
}

}  // namespace auvplan
