// Certification of a route over its whole continuous B-spline (docs/certification.md).
//
// Per span: Bezier boxes of C, C', C'' (bspline_enclosure, docs/design/algorithms.md#sec-4), examined as a
// depth-first work list; a piece is split at its midpoint while some property is undecided on it
// and the budget allows. Lower bounds of every margin come from piece boxes (valid at every u of
// the piece); upper bounds come from exactly enclosed curve points at piece midpoints (witnesses).
#include "auvplan/certification/route_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include "auvplan/evaluation/current_model.hpp"
#include "auvplan/evaluation/ground_speed.hpp"
#include "auvplan/geometry/interval_math.hpp"
#include "auvplan/geometry/triangle_mesh.hpp"

namespace auvplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

constexpr std::size_t idx(CertifiedProperty p) noexcept { return static_cast<std::size_t>(p); }

// Lower bound of the Euclidean distance from point c to box b (per-axis gaps, rounded down).
double box_point_distance_lo(const IntervalVec3& b, const Vec3& c) noexcept {
  auto gap = [](const Interval& x, double v) {
    if (v < x.lo()) return round_down(x.lo() - v);
    if (v > x.hi()) return round_down(v - x.hi());
    return 0.0;
  };
  const double gx = std::max(0.0, gap(b.x, c.x));
  const double gy = std::max(0.0, gap(b.y, c.y));
  const double gz = std::max(0.0, gap(b.z, c.z));
  const double sq = round_down(round_down(round_down(gx * gx) + round_down(gy * gy)) + round_down(gz * gz));
  return sq > 0.0 ? std::max(0.0, round_down(std::sqrt(sq))) : 0.0;
}

// Upper bound of the distance from c to the farthest point of box b.
double box_point_distance_hi(const IntervalVec3& b, const Vec3& c) noexcept {
  auto far = [](const Interval& x, double v) { return std::max(round_up(v - x.lo()), round_up(x.hi() - v)); };
  const double fx = std::max(0.0, far(b.x, c.x));
  const double fy = std::max(0.0, far(b.y, c.y));
  const double fz = std::max(0.0, far(b.z, c.z));
  return round_up(std::sqrt(round_up(round_up(round_up(fx * fx) + round_up(fy * fy)) + round_up(fz * fz))));
}

// H(d) of paper Eq. 8-10 bounded from above at a lower bound of d, and from below at an upper one.
double danger_upper(double d_lo, double l_min, double l_max) noexcept {
  if (d_lo <= l_min) return 1.0;
  if (d_lo >= l_max) return 0.0;
  return std::min(1.0, ((Interval(l_max) - Interval(d_lo)) / (Interval(l_max) - Interval(l_min))).hi());
}
double danger_lower(double d_hi, double l_min, double l_max) noexcept {
  if (d_hi <= l_min) return 1.0;
  if (d_hi >= l_max) return 0.0;
  return std::max(0.0, ((Interval(l_max) - Interval(d_hi)) / (Interval(l_max) - Interval(l_min))).lo());
}

// Cells [first, last] of sorted edges that the closed range [lo, hi] can meet (a value on an edge
// counts for both neighbours); false if the range leaves [edges.front(), edges.back()].
bool edge_range(const std::vector<double>& edges, double lo, double hi, std::size_t& first, std::size_t& last) noexcept {
  if (edges.size() < 2 || lo < edges.front() || hi > edges.back()) return false;
  const auto n_cells = edges.size() - 1;
  const auto lb = static_cast<std::size_t>(std::lower_bound(edges.begin(), edges.end(), lo) - edges.begin());
  const auto ub = static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), hi) - edges.begin());
  first = lb == 0 ? 0 : lb - 1;
  last = std::min(ub == 0 ? 0 : ub - 1, n_cells - 1);
  return true;
}

// The direction frame of the tangent over a piece: every C'(u) on it is a non-negative
// combination of the hodograph's control points, so (leaving out exactly zero ones, which add
// nothing) its direction is that of a point of the hull of the others. The LegFrame below
// encloses, for every vector d of that hull box, the unit direction d / |d| and |d_h| / |d|, which
// is all ground_speed_bounds reads on its interval path (docs/certification.md, "Time").
LegFrame tangent_frame(const FirstDerivativePiece& first) noexcept {
  bool any = false;
  IntervalVec3 d{};
  for (const IntervalVec3& q : first.control) {
    const bool zero = q.x.lo() == 0.0 && q.x.hi() == 0.0 && q.y.lo() == 0.0 && q.y.hi() == 0.0 && q.z.lo() == 0.0 &&
                      q.z.hi() == 0.0;
    if (zero) continue;
    d = any ? hull(d, q) : q;
    any = true;
  }
  LegFrame leg;
  leg.narrow_direction = false;  // always the interval path
  const Interval horizontal_sq = (square(d.x) + square(d.y)).nonnegative_by_construction();
  const Interval length_sq = (horizontal_sq + square(d.z)).nonnegative_by_construction();
  if (!any || length_sq.lo() <= 0.0) {
    // Direction unknown: every unit vector.
    leg.dx = leg.dy = leg.ex = leg.ey = Interval(-1.0, 1.0);
    leg.dz = Interval(-1.0, 1.0);
    leg.horizontal_fraction = Interval(0.0, 1.0);
    leg.length_m = Interval(0.0, kInf);
    leg.horizontal_m = Interval(0.0, kInf);
    return leg;
  }
  leg.dx = d.x;
  leg.dy = d.y;
  leg.dz = d.z;
  const double l_lo = std::max(0.0, round_down(std::sqrt(length_sq.lo())));
  const double l_hi = round_up(std::sqrt(length_sq.hi()));
  const double h_lo = horizontal_sq.lo() > 0.0 ? std::max(0.0, round_down(std::sqrt(horizontal_sq.lo()))) : 0.0;
  const double h_hi = round_up(std::sqrt(horizontal_sq.hi()));
  leg.length_m = Interval(l_lo, l_hi);
  leg.horizontal_m = Interval(h_lo, h_hi);
  if (l_lo > 0.0) {
    const Interval inverse_length(round_down(1.0 / l_hi), round_up(1.0 / l_lo));
    leg.ex = intersection(d.x * inverse_length, Interval(-1.0, 1.0)).value_or(Interval(-1.0, 1.0));
    leg.ey = intersection(d.y * inverse_length, Interval(-1.0, 1.0)).value_or(Interval(-1.0, 1.0));
    const double k_lo = round_down(h_lo * inverse_length.lo());
    const double k_hi = round_up(h_hi * inverse_length.hi());
    leg.horizontal_fraction = Interval(std::clamp(k_lo, 0.0, 1.0), std::clamp(k_hi, 0.0, 1.0));
  } else {
    leg.ex = leg.ey = Interval(-1.0, 1.0);
    leg.horizontal_fraction = Interval(0.0, 1.0);
  }
  leg.ex_mid = leg.ex.midpoint();
  leg.ey_mid = leg.ey.midpoint();
  return leg;
}

// A point inside the curve's domain where the tangent direction may jump (docs/certification.md,
// "Turning radius"): Refuted when it provably does (a corner or a reversal: no finite turning
// radius), Unknown when that cannot be decided, Proven when the two directions are provably equal.
struct TangentBreak {
  double u = 0.0;
  SpanRange where;
  Verdict verdict = Verdict::Unknown;
};

// Compares an arriving direction a and a leaving direction b (interval enclosures).
Verdict same_direction(const IntervalVec3& a, const IntervalVec3& b) noexcept {
  const IntervalVec3 c = cross(a, b);
  const auto certainly_nonzero = [](const Interval& x) { return x.lo() > 0.0 || x.hi() < 0.0; };
  const auto exactly_zero = [](const Interval& x) { return x.lo() == 0.0 && x.hi() == 0.0; };
  const Interval d = a.x * b.x + a.y * b.y + a.z * b.z;
  if (certainly_nonzero(c.x) || certainly_nonzero(c.y) || certainly_nonzero(c.z) || d.hi() < 0.0) {
    return Verdict::Refuted;
  }
  if (exactly_zero(c.x) && exactly_zero(c.y) && exactly_zero(c.z) && d.lo() > 0.0) return Verdict::Proven;
  return Verdict::Unknown;
}

IntervalVec3 difference(const Vec3& to, const Vec3& from) noexcept {
  return {Interval(to.x) - Interval(from.x), Interval(to.y) - Interval(from.y), Interval(to.z) - Interval(from.z)};
}

// (1) Three equal control points P_i = P_{i+1} = P_{i+2} inside the polygon: C' = 0 at the knot
//     u_{i+3}, where the curve arrives along P_i - A and leaves along B - P_i (A, B the nearest
//     control points that differ from P_i). With no such A or B the curve rests at a clamped end.
// (2) An interior knot of multiplicity >= 3: the curve is only C0 there, and C'(u-) and C'(u+)
//     (the end control points of the neighbouring spans' hodographs) may point different ways.
std::vector<TangentBreak> tangent_breaks(const FpEnvironmentGuard& guard, const CubicBSpline& spline) {
  std::vector<TangentBreak> out;
  const std::vector<Vec3>& P = spline.control_points();
  const std::vector<double>& U = spline.knots();
  const auto same = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  const auto span_at = [&](double u) {
    auto span = spline.find_span(u);
    const std::size_t k = span ? *span : 0;
    return SpanRange{k, u, u};
  };
  for (std::size_t i = 1; i + 3 < P.size(); ++i) {
    if (!same(P[i], P[i + 1]) || !same(P[i + 1], P[i + 2])) continue;
    std::size_t a = i;
    while (a > 0 && same(P[a - 1], P[i])) --a;
    std::size_t b = i + 2;
    while (b + 1 < P.size() && same(P[b + 1], P[i])) ++b;
    if (a == 0 || b + 1 == P.size()) continue;  // resting at a clamped end: no direction before or after
    const double u = U[i + 3];
    if (!(u > spline.u_min() && u < spline.u_max())) continue;
    out.push_back({u, span_at(u), same_direction(difference(P[i], P[a - 1]), difference(P[b + 1], P[i]))});
  }
  for (std::size_t span = 0; span + 1 < spline.span_count(); ++span) {
    const double u = spline.span_u_hi(span);
    const std::size_t multiplicity = static_cast<std::size_t>(std::count(U.begin(), U.end(), u));
    if (multiplicity < 3) continue;
    auto left = span_bezier(guard, spline, span);
    auto right = span_bezier(guard, spline, span + 1);
    if (!left || !right) {
      out.push_back({u, span_at(u), Verdict::Unknown});
      continue;
    }
    out.push_back({u, span_at(u), same_direction(left->first_derivative.control.back(), right->first_derivative.control.front())});
  }
  return out;
}

struct Work {
  SpanBezier piece;
  unsigned depth = 0;
};

// Running state of one property.
struct Tally {
  double lo = kInf;  // min over examined leaves of the box lower bound
  double hi = kInf;  // min over witnesses of the upper bound
  SpanRange tightest;
  std::vector<SpanRange> unknown;
  std::size_t unknown_count = 0;
  bool refuted = false;
  double witness_u = 0.0;
  bool strict = false;
  bool active = true;  // false: not applicable (no bathymetry / no hazards / no limit)

  [[nodiscard]] bool piece_decided(double piece_lo) const noexcept {
    return refuted || !active || (strict ? piece_lo > 0.0 : piece_lo >= 0.0);
  }
  void witness(double value_hi, double u) noexcept {
    if (value_hi < hi) hi = value_hi;
    if (!refuted && (strict ? value_hi <= 0.0 : value_hi < 0.0)) {
      refuted = true;
      witness_u = u;
    }
  }
};

}  // namespace

std::string_view certified_property_name(CertifiedProperty property) noexcept {
  switch (property) {
    case CertifiedProperty::seabed_clearance: return "seabed_clearance";
    case CertifiedProperty::hull_clearance: return "hull_clearance";
    case CertifiedProperty::hazard_standoff: return "hazard_standoff";
    case CertifiedProperty::region: return "region";
    case CertifiedProperty::depth_limits: return "depth_limits";
    case CertifiedProperty::pitch: return "pitch";
    case CertifiedProperty::turning_radius: return "turning_radius";
    case CertifiedProperty::passable: return "passable";
  }
  return "unknown";
}

std::string_view certified_property_unit(CertifiedProperty property) noexcept {
  switch (property) {
    case CertifiedProperty::pitch: return "rad";
    case CertifiedProperty::turning_radius: return "1/m";
    case CertifiedProperty::passable: return "m/s";
    default: return "m";
  }
}

Expected<void> CertifyOptions::validate() const {
  auto bad = [](const char* field, const char* what) {
    return fail(ErrorCode::invalid_argument, what, "CertifyOptions", field);
  };
  if (!std::isfinite(hull_radius_m) || hull_radius_m < 0.0) return bad("hull_radius_m", "must be finite and >= 0");
  if (!std::isfinite(clearance_margin_m) || clearance_margin_m < 0.0) {
    return bad("clearance_margin_m", "must be finite and >= 0");
  }
  if (!std::isfinite(max_operating_depth_m) || max_operating_depth_m <= 0.0) {
    return bad("max_operating_depth_m", "must be finite and > 0");
  }
  if (!std::isfinite(min_depth_m) || min_depth_m < 0.0 || min_depth_m >= max_operating_depth_m) {
    return bad("min_depth_m", "must be finite, >= 0 and below max_operating_depth_m");
  }
  if (!std::isfinite(max_pitch_deg) || max_pitch_deg <= 0.0 || max_pitch_deg > 90.0) {
    return bad("max_pitch_deg", "must be in (0, 90]");
  }
  if (!std::isfinite(min_turning_radius_m) || min_turning_radius_m < 0.0) {
    return bad("min_turning_radius_m", "must be finite and >= 0");
  }
  if (max_subdivision_depth > kMaxSubdivisionDepth || min_subdivision_depth > max_subdivision_depth) {
    return bad("max_subdivision_depth", "must be <= 20 and >= min_subdivision_depth");
  }
  if (max_boxes == 0) return bad("max_boxes", "must be > 0");
  if (!std::isfinite(distance_tolerance_m) || distance_tolerance_m <= 0.0) {
    return bad("distance_tolerance_m", "must be finite and > 0");
  }
  return {};
}

namespace {

void seabed_lipschitz(const HeightField& f, double& lx, double& ly) noexcept {
  // Every triangle's x-slope is a difference of two x-neighbour nodes over spacing_x (likewise y;
  // height_field.hpp's triangulation), so along any axis-parallel path |ds| <= L |dx|.
  double dx_max = 0.0, dy_max = 0.0;
  for (std::size_t j = 0; j < f.ny(); ++j) {
    for (std::size_t i = 0; i < f.nx(); ++i) {
      if (i + 1 < f.nx()) {
        dx_max = std::max(dx_max, round_up(std::fabs(f.node_elevation_m(i + 1, j) - f.node_elevation_m(i, j))));
      }
      if (j + 1 < f.ny()) {
        dy_max = std::max(dy_max, round_up(std::fabs(f.node_elevation_m(i, j + 1) - f.node_elevation_m(i, j))));
      }
    }
  }
  lx = round_up(dx_max / f.spacing_x_m());
  ly = round_up(dy_max / f.spacing_y_m());
}

Expected<Interval> point_clearance(const FpEnvironmentGuard& guard, const HeightField& field, const IntervalVec3& p,
                                   double lx, double ly) {
  const double px = p.x.midpoint();
  const double py = p.y.midpoint();
  auto s = seabed_elevation(guard, field, px, py);
  if (!s) return fail(ErrorCode::position_outside_data, "curve point off the height field", "exact_point_clearance");
  // The exact point lies within the box's half width of (px, py); the surface moves by at most
  // L_x |dx| + L_y |dy| (Lipschitz bound of the triangulation) over that offset.
  const double wx = std::max(round_up(p.x.hi() - px), round_up(px - p.x.lo()));
  const double wy = std::max(round_up(p.y.hi() - py), round_up(py - p.y.lo()));
  const double slack = round_up(round_up(lx * wx) + round_up(ly * wy));
  const Interval seabed(round_down(s->lo() - slack), round_up(s->hi() + slack));
  return p.z - seabed;
}

}  // namespace

struct Certifier::Impl {
  std::shared_ptr<const Environment> environment;
  CertifyOptions options;
  std::optional<CurrentModel> currents;
  double seabed_lipschitz_x = 0.0;  // |ds/dx| <= this on every triangle (per metre)
  double seabed_lipschitz_y = 0.0;
  Interval max_pitch_rad;
  double max_curvature_per_m = kInf;  // 1 / min_turning_radius_m rounded down

  // Upper bound of the seabed elevation over the footprint [x] x [y]: the triangulated surface in
  // a cell never exceeds the cell's highest node, so the maximum over the nodes of every cell the
  // footprint can meet (widened by one node for the rounding of the index) bounds it. false off
  // the grid.
  bool seabed_max(const FpEnvironmentGuard& guard, const Interval& x, const Interval& y, double& out) const {
    const HeightField& f = *environment->seabed;
    if (x.lo() < f.origin_x_m() || y.lo() < f.origin_y_m() || x.hi() > f.max_x_m() || y.hi() > f.max_y_m()) {
      return false;
    }
    const auto nx = static_cast<std::int64_t>(f.nx());
    const auto ny = static_cast<std::int64_t>(f.ny());
    // Fractional node coordinates enclosed in interval arithmetic; the cells met are
    // floor(q-) .. floor(q+), their nodes floor(q-) .. floor(q+) + 1.
    auto coord = [](double v, double origin, double spacing) {
      return (Interval(v) - Interval(origin)) / Interval(spacing);
    };
    const auto first = [](const Interval& q) { return static_cast<std::int64_t>(std::floor(q.lo())); };
    const auto last = [](const Interval& q) { return static_cast<std::int64_t>(std::floor(q.hi())) + 1; };
    const std::int64_t i0 = std::clamp<std::int64_t>(first(coord(x.lo(), f.origin_x_m(), f.spacing_x_m())), 0, nx - 1);
    const std::int64_t i1 = std::clamp<std::int64_t>(last(coord(x.hi(), f.origin_x_m(), f.spacing_x_m())), 0, nx - 1);
    const std::int64_t j0 = std::clamp<std::int64_t>(first(coord(y.lo(), f.origin_y_m(), f.spacing_y_m())), 0, ny - 1);
    const std::int64_t j1 = std::clamp<std::int64_t>(last(coord(y.hi(), f.origin_y_m(), f.spacing_y_m())), 0, ny - 1);
    double m = -kInf;
    const std::vector<double>& e = f.elevations_m();
    for (std::int64_t j = j0; j <= j1; ++j) {
      const double* row = e.data() + static_cast<std::size_t>(j) * f.nx();
      for (std::int64_t i = i0; i <= i1; ++i) m = std::max(m, row[i]);
    }
    // Second bound, which shrinks with the footprint: the surface at the footprint's centre plus
    // the Lipschitz bound over the half widths.
    const double cx = x.midpoint();
    const double cy = y.midpoint();
    if (auto sc = seabed_elevation(guard, f, cx, cy)) {
      const double wx = std::max(round_up(x.hi() - cx), round_up(cx - x.lo()));
      const double wy = std::max(round_up(y.hi() - cy), round_up(cy - y.lo()));
      m = std::min(m, round_up(sc->hi() + round_up(round_up(seabed_lipschitz_x * wx) + round_up(seabed_lipschitz_y * wy))));
    }
    out = m;
    return true;
  }
};

Certifier::Certifier(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
Certifier::~Certifier() = default;
Certifier::Certifier(Certifier&&) noexcept = default;
Certifier& Certifier::operator=(Certifier&&) noexcept = default;
const CertifyOptions& Certifier::options() const noexcept { return impl_->options; }
const Environment& Certifier::environment() const noexcept { return *impl_->environment; }

Expected<Certifier> Certifier::create(std::shared_ptr<const Environment> environment, const CertifyOptions& options) {
  if (!environment) return fail(ErrorCode::invalid_argument, "expected an environment", "Certifier::create");
  if (auto ok = options.validate(); !ok) return Unexpected(ok.error());
  // The same checks as Evaluator::create: a NaN hazard or region bound must be an error, not a
  // property "proven" with the margin [inf, inf].
  if (auto ok = validate_environment(*environment); !ok) return Unexpected(ok.error());
  const FpEnvironmentGuard guard;
  auto impl = std::make_unique<Impl>();
  auto model = CurrentModel::create(environment->currents);
  if (!model) return Unexpected(model.error());
  impl->currents.emplace(std::move(*model));
  if (environment->seabed) {
    seabed_lipschitz(*environment->seabed, impl->seabed_lipschitz_x, impl->seabed_lipschitz_y);
  }
  impl->max_pitch_rad = Interval(options.max_pitch_deg) * interval_pi() / Interval(180.0);
  if (options.min_turning_radius_m > 0.0) impl->max_curvature_per_m = round_down(1.0 / options.min_turning_radius_m);
  impl->environment = std::move(environment);
  impl->options = options;
  return Certifier(std::move(impl));
}

Expected<Interval> exact_point_clearance(const FpEnvironmentGuard& guard, const HeightField& field,
                                         const CubicBSpline& spline, double u) {
  auto p = evaluate_enclosure(guard, spline, u, 0);
  if (!p) return Unexpected(p.error());
  double lx = 0.0, ly = 0.0;
  seabed_lipschitz(field, lx, ly);
  return point_clearance(guard, field, *p, lx, ly);
}

Expected<RouteCertificate> Certifier::certify(const CubicBSpline& spline) const {
  const FpEnvironmentGuard guard;
  return certify(guard, spline);
}

Expected<RouteCertificate> Certifier::certify_free_points(const std::vector<Vec3>& free_points) const {
  auto spline = route_spline(impl_->environment->start, free_points, impl_->environment->end);
  if (!spline) return Unexpected(spline.error());
  return certify(*spline);
}

Expected<RouteCertificate> Certifier::certify(const FpEnvironmentGuard& guard, const CubicBSpline& spline) const {
  const Impl& im = *impl_;
  const Environment& env = *im.environment;
  const CertifyOptions& opt = im.options;
  const bool has_grid = env.seabed.has_value();
  const bool has_mesh = env.seabed_mesh.has_value();
  const bool has_seabed = has_grid || has_mesh;
  const double R = opt.hull_radius_m;

  std::array<Tally, kCertifiedPropertyCount> t{};
  t[idx(CertifiedProperty::seabed_clearance)].strict = true;
  t[idx(CertifiedProperty::seabed_clearance)].active = has_seabed;
  t[idx(CertifiedProperty::hull_clearance)].active = has_seabed && R > 0.0;
  t[idx(CertifiedProperty::hull_clearance)].strict = true;
  t[idx(CertifiedProperty::hazard_standoff)].strict = true;
  t[idx(CertifiedProperty::hazard_standoff)].active = !env.hazards.empty();
  t[idx(CertifiedProperty::turning_radius)].active = opt.min_turning_radius_m > 0.0;
  t[idx(CertifiedProperty::pitch)].active = opt.max_pitch_deg < 90.0;

  const std::size_t nh = env.hazards.size();
  std::vector<double> rho_lo(nh, kInf);  // min over leaves of box distance to the centre
  std::vector<double> rho_hi(nh, kInf);  // min over witnesses of the distance to the centre
  double vclear_lo = kInf, vclear_hi = kInf, eclear_lo = kInf;
  Interval time = Interval(0.0);
  Interval length = Interval(0.0);
  RouteCertificate cert;
  std::size_t boxes = 0;

  std::vector<Work> stack;
  for (std::size_t span = 0; span < spline.span_count(); ++span) {
    // A span whose control points P_{s-3..s-1} or P_{s-2..s} coincide exactly is the straight
    // segment P + N(u) (Q - P): curvature 0 wherever C' != 0 (the clamped ends of a route).
    const std::size_t s = spline.span_knot_index(span);
    const auto& P = spline.control_points();
    const auto same = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
    const bool straight = (same(P[s - 3], P[s - 2]) && same(P[s - 2], P[s - 1])) ||
                          (same(P[s - 2], P[s - 1]) && same(P[s - 1], P[s]));
    auto root = span_bezier(guard, spline, span);
    if (!root) return Unexpected(root.error());
    stack.clear();
    stack.push_back({*root, 0});
    while (!stack.empty()) {
      Work w = std::move(stack.back());
      stack.pop_back();
      ++boxes;
      cert.max_depth_reached = std::max(cert.max_depth_reached, w.depth);
      const SpanBezier& pc = w.piece;
      const IntervalVec3 box = hull_box(pc.curve);
      const SpanRange where{span, pc.curve.u_lo, pc.curve.u_hi};
      std::array<double, kCertifiedPropertyCount> lo{};
      lo.fill(kInf);
      // This piece's lower bounds of the vertical and Euclidean clearance: they count in the
      // reported minimum only if the piece is a leaf (a parent's box is looser than its children's,
      // which cover it), so that the reported clearance agrees with the proven seabed margin.
      double piece_vclear_lo = kInf;
      double piece_eclear_lo = kInf;

      // ---- witnesses at the piece's midpoint (exact point enclosures) ----
      const double um = pc.curve.u_lo + 0.5 * (pc.curve.u_hi - pc.curve.u_lo);
      auto pm = evaluate_enclosure(guard, spline, um, 0);
      if (!pm) return Unexpected(pm.error());

      // (a) seabed: vertical lower bound z- minus the highest node under the footprint.
      if (has_grid) {
        double smax = 0.0;
        if (im.seabed_max(guard, box.x, box.y, smax)) {
          const double vlo = round_down(box.z.lo() - smax);
          piece_vclear_lo = std::min(piece_vclear_lo, vlo);
          lo[idx(CertifiedProperty::seabed_clearance)] = round_down(vlo - opt.clearance_margin_m);
        } else {
          piece_vclear_lo = -kInf;
          lo[idx(CertifiedProperty::seabed_clearance)] = -kInf;
        }
        // Euclidean (R > 0): with the footprint inflated by R2 = 2R, every surface point within
        // xy-distance R2 of the curve is at most the maximum M2 over it, and any other is farther
        // than R2, so the distance is >= min(R2, z- - M2) (docs/certification.md, "Hull").
        if (R > 0.0) {
          const double R2 = round_up(2.0 * R);
          double smax_r = 0.0;
          const Interval xr(round_down(box.x.lo() - R2), round_up(box.x.hi() + R2));
          const Interval yr(round_down(box.y.lo() - R2), round_up(box.y.hi() + R2));
          if (im.seabed_max(guard, xr, yr, smax_r)) {
            const double dist_lo = std::min(R2, round_down(box.z.lo() - smax_r));
            piece_eclear_lo = std::min(piece_eclear_lo, dist_lo);
            lo[idx(CertifiedProperty::hull_clearance)] = round_down(dist_lo - R);
          } else {
            piece_eclear_lo = -kInf;
            lo[idx(CertifiedProperty::hull_clearance)] = -kInf;
          }
        }
        auto c = point_clearance(guard, *env.seabed, *pm, im.seabed_lipschitz_x, im.seabed_lipschitz_y);
        if (c) {
          vclear_hi = std::min(vclear_hi, c->hi());
          t[idx(CertifiedProperty::seabed_clearance)].witness(round_up(c->hi() - opt.clearance_margin_m), um);
          // The vertical gap bounds the Euclidean distance from above.
          t[idx(CertifiedProperty::hull_clearance)].witness(round_up(c->hi() - R), um);
        }
      }

      // (a') mesh seabed / structures: the Euclidean distance (docs/certification.md, "Mesh").
      // Every curve point of the piece lies in its box, within the half-diagonal r of the box's
      // centre c, so its distance to the mesh is >= dist(c, mesh) - r; the witness is the
      // midpoint's enclosure, whose points are within its own half-diagonal of its centre.
      double box_mesh_lo = kInf;
      if (has_mesh) {
        auto centre_and_radius = [](const IntervalVec3& b, Vec3& c) {
          c = {b.x.midpoint(), b.y.midpoint(), b.z.midpoint()};
          const Interval dx = Interval(std::max(c.x - b.x.lo(), b.x.hi() - c.x));
          const Interval dy = Interval(std::max(c.y - b.y.lo(), b.y.hi() - c.y));
          const Interval dz = Interval(std::max(c.z - b.z.lo(), b.z.hi() - c.z));
          // The differences above are rounded to nearest: widen each by one ulp-scale term.
          const double slack = 4.0 * std::numeric_limits<double>::epsilon() *
                               std::max({std::fabs(c.x), std::fabs(c.y), std::fabs(c.z), 1.0});
          const Interval rr = square(dx + Interval(slack)) + square(dy + Interval(slack)) + square(dz + Interval(slack));
          return sqrt_of_nonnegative_part(rr).value.hi();
        };
        Vec3 c;
        const double r = centre_and_radius(box, c);
        const auto d = segment_mesh_distance(guard, *env.seabed_mesh, Segment3{c, c});
        const double mesh_lo = d ? round_down(d->distance_m.lo() - r) : -kInf;
        box_mesh_lo = mesh_lo;  // counts in the reported clearance only if the box is a leaf
        lo[idx(CertifiedProperty::seabed_clearance)] =
            std::min(lo[idx(CertifiedProperty::seabed_clearance)], round_down(mesh_lo - opt.clearance_margin_m));
        if (R > 0.0) {
          lo[idx(CertifiedProperty::hull_clearance)] =
              std::min(lo[idx(CertifiedProperty::hull_clearance)], round_down(mesh_lo - R));
        }
        Vec3 mid;
        const double rw = centre_and_radius(*pm, mid);
        const auto dw = segment_mesh_distance(guard, *env.seabed_mesh, Segment3{mid, mid});
        if (dw) {
          const double mesh_hi = round_up(dw->distance_m.hi() + rw);
          vclear_hi = std::min(vclear_hi, mesh_hi);
          t[idx(CertifiedProperty::seabed_clearance)].witness(round_up(mesh_hi - opt.clearance_margin_m), um);
          t[idx(CertifiedProperty::hull_clearance)].witness(round_up(mesh_hi - R), um);
        }
      }

      // (b) hazards: distance from the piece box to each centre, against r + l_min.
      double hz_lo = kInf;
      bool refine_distance = false;
      for (std::size_t h = 0; h < nh; ++h) {
        const Hazard& hz = env.hazards[h];
        const double d_lo = box_point_distance_lo(box, hz.centre);
        const double d_hi = box_point_distance_hi(*pm, hz.centre);
        rho_hi[h] = std::min(rho_hi[h], d_hi);
        const double keep = round_up(hz.uncertainty_radius_m + hz.l_min_m);
        hz_lo = std::min(hz_lo, round_down(d_lo - keep));
        t[idx(CertifiedProperty::hazard_standoff)].witness(round_up(d_hi - keep), um);
        // Refine while the box could still hold a closer approach than the best witness by more
        // than the tolerance and the hazard matters (within l_max + r).
        if (d_lo < round_down(hz.l_max_m + hz.uncertainty_radius_m) && d_lo < rho_hi[h] - opt.distance_tolerance_m) {
          refine_distance = true;
        }
      }
      lo[idx(CertifiedProperty::hazard_standoff)] = hz_lo;

      // (d) region and depth.
      {
        const RegionBox& r = env.region;
        lo[idx(CertifiedProperty::region)] =
            std::min({round_down(box.x.lo() - r.min_x_m), round_down(r.max_x_m - box.x.hi()),
                      round_down(box.y.lo() - r.min_y_m), round_down(r.max_y_m - box.y.hi()),
                      round_down(box.z.lo() - r.min_z_m), round_down(r.max_z_m - box.z.hi())});
        t[idx(CertifiedProperty::region)].witness(
            std::min({round_up(pm->x.hi() - r.min_x_m), round_up(r.max_x_m - pm->x.lo()),
                      round_up(pm->y.hi() - r.min_y_m), round_up(r.max_y_m - pm->y.lo()),
                      round_up(pm->z.hi() - r.min_z_m), round_up(r.max_z_m - pm->z.lo())}),
            um);
        // depth = -z: -z <= D_max  <=>  z + D_max >= 0;  -z >= d_min  <=>  -d_min - z >= 0.
        lo[idx(CertifiedProperty::depth_limits)] = std::min(round_down(box.z.lo() + opt.max_operating_depth_m),
                                                            round_down(-opt.min_depth_m - box.z.hi()));
        t[idx(CertifiedProperty::depth_limits)].witness(
            std::min(round_up(pm->z.hi() + opt.max_operating_depth_m), round_up(-opt.min_depth_m - pm->z.lo())), um);
      }

      // (e) pitch and curvature from the derivative pieces.
      {
        const Interval pitch = pitch_enclosure_rad(guard, pc.first_derivative);
        lo[idx(CertifiedProperty::pitch)] = round_down(im.max_pitch_rad.lo() - pitch.magnitude());
        auto d1 = evaluate_enclosure(guard, spline, um, 1);
        if (d1) {
          const Interval h = sqrt_of_nonnegative_part(square(d1->x) + square(d1->y)).value;
          const Interval pw = atan2(d1->z, h);
          if (pw.is_finite()) t[idx(CertifiedProperty::pitch)].witness(round_up(im.max_pitch_rad.hi() - pw.mignitude()), um);
          if (!straight && opt.min_turning_radius_m > 0.0) {
            auto d2 = evaluate_enclosure(guard, spline, um, 2);
            if (d2) {
              const Interval speed_sq = squared_norm(*d1);
              if (speed_sq.lo() > 0.0) {
                const Interval cr = sqrt_of_nonnegative_part(squared_norm(cross(*d1, *d2))).value;
                const Interval sp = sqrt_of_nonnegative_part(speed_sq).value;
                const Interval kappa = cr / (sp * sp * sp);
                // The plan view's curvature |x'y'' - y'x''| / |C'_h|^3 at the same exact point.
                double kappa_lo = kappa.is_finite() ? kappa.lo() : -kInf;
                const Interval h_sq = (square(d1->x) + square(d1->y)).nonnegative_by_construction();
                if (h_sq.lo() > 0.0) {
                  const Interval hs = sqrt_of_nonnegative_part(h_sq).value;
                  const Interval turn = d1->x * d2->y - d1->y * d2->x;
                  const Interval kappa_h = Interval(turn.mignitude()) / (hs * hs * hs);
                  if (kappa_h.is_finite()) kappa_lo = std::max(kappa_lo, kappa_h.lo());
                }
                if (std::isfinite(kappa_lo)) {
                  t[idx(CertifiedProperty::turning_radius)].witness(
                      round_up(round_up(1.0 / opt.min_turning_radius_m) - kappa_lo), um);
                }
              }
            }
          }
        }
        if (straight) {
          lo[idx(CertifiedProperty::turning_radius)] = im.max_curvature_per_m;
        } else {
          // Both the 3-D curvature and the plan view's: |x'y'' - y'x''| <= |C' x C''| and
          // |C'_h| = |C'| cos(pitch), so the horizontal curvature is at most kappa / cos^3(pitch)
          // (docs/certification.md, "Turning radius"), which bounds both (cos <= 1).
          const Interval kappa = curvature_enclosure(guard, pc.first_derivative, pc.second_derivative);
          const double cos_lo = cos(Interval(pitch.magnitude())).lo();
          double bound = kInf;
          if (cos_lo > 0.0 && kappa.is_finite()) {
            const Interval c(cos_lo);
            bound = (Interval(kappa.hi()) / (c * c * c)).hi();
          }
          lo[idx(CertifiedProperty::turning_radius)] = round_down(im.max_curvature_per_m - bound);
        }
      }

      // (c) time: the piece's length over the ground speeds of every cell its box can meet, for
      // every tangent direction the piece can have.
      const Interval len = length_enclosure(guard, pc.curve);
      Interval piece_time(0.0, kInf);
      {
        const CurrentGrid& g = env.currents;
        std::size_t i0 = 0, i1 = 0, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
        const bool inside = edge_range(g.x_edges_m, box.x.lo(), box.x.hi(), i0, i1) &&
                            edge_range(g.y_edges_m, box.y.lo(), box.y.hi(), j0, j1) &&
                            edge_range(g.z_edges_m, box.z.lo(), box.z.hi(), k0, k1);
        double g_min = kInf, g_max = 0.0;
        bool passable = inside;
        if (inside) {
          const LegFrame leg = tangent_frame(pc.first_derivative);
          for (std::size_t k = k0; k <= k1; ++k) {
            for (std::size_t j = j0; j <= j1; ++j) {
              for (std::size_t i = i0; i <= i1; ++i) {
                const GroundSpeedBounds gs =
                    ground_speed_bounds(leg, im.currents->trig(im.currents->index(i, j, k)), env.auv_speed_mps);
                g_max = std::max(g_max, gs.max_upper_mps);
                if (!gs.all_passable) passable = false;
                g_min = std::min(g_min, gs.min_lower_mps);
              }
            }
          }
        }
        lo[idx(CertifiedProperty::passable)] = passable ? g_min : -kInf;
        const double t_lo = inside && g_max > 0.0 && std::isfinite(g_max) ? round_down(len.lo() / g_max) : 0.0;
        const double t_hi = passable && g_min > 0.0 ? round_up(len.hi() / g_min) : kInf;
        piece_time = Interval(std::max(0.0, t_lo), t_hi);
        // Witness of "not passable": the exact midpoint strictly inside an invalid cell or off the grid.
        std::size_t a0 = 0, a1 = 0, b0 = 0, b1 = 0, c0 = 0, c1 = 0;
        const bool p_inside = edge_range(g.x_edges_m, pm->x.lo(), pm->x.hi(), a0, a1) &&
                              edge_range(g.y_edges_m, pm->y.lo(), pm->y.hi(), b0, b1) &&
                              edge_range(g.z_edges_m, pm->z.lo(), pm->z.hi(), c0, c1);
        const bool p_off = pm->x.hi() < g.x_edges_m.front() || pm->x.lo() > g.x_edges_m.back() ||
                           pm->y.hi() < g.y_edges_m.front() || pm->y.lo() > g.y_edges_m.back() ||
                           pm->z.hi() < g.z_edges_m.front() || pm->z.lo() > g.z_edges_m.back();
        if (p_off || (p_inside && a0 == a1 && b0 == b1 && c0 == c1 &&
                      !im.currents->box(im.currents->index(a0, b0, c0)).valid)) {
          t[idx(CertifiedProperty::passable)].witness(-1.0, um);
        }
      }

      // ---- decide: split or settle the piece ----
      bool undecided = false;
      for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
        if (!t[p].piece_decided(lo[p])) undecided = true;
      }
      const bool want_split = undecided || refine_distance || w.depth < opt.min_subdivision_depth;
      const bool can_split = w.depth < opt.max_subdivision_depth && boxes + stack.size() + 2 <= opt.max_boxes;
      if (want_split && can_split) {
        auto children = split_midpoint(guard, pc);
        if (children) {
          // Right child first so that the left one is examined next (curve order).
          stack.push_back({std::move(children->second), w.depth + 1});
          stack.push_back({std::move(children->first), w.depth + 1});
          continue;
        }
      }
      if (want_split && (undecided || refine_distance) && w.depth >= opt.min_subdivision_depth) {
        cert.budget_exhausted = true;
      }
      // A leaf: its bounds count.
      vclear_lo = std::min({vclear_lo, piece_vclear_lo, box_mesh_lo});
      if (R > 0.0) eclear_lo = std::min({eclear_lo, piece_eclear_lo, box_mesh_lo});
      cert.timed_pieces.push_back({pc.curve.u_lo, pc.curve.u_hi, piece_time});
      for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
        Tally& tp = t[p];
        if (!tp.active) continue;
        if (lo[p] < tp.lo) {
          tp.lo = lo[p];
          tp.tightest = where;
        }
        if (!tp.piece_decided(lo[p])) {
          if (tp.unknown.size() < kMaxReportedUnknownPieces) tp.unknown.push_back(where);
          ++tp.unknown_count;
        }
      }
      for (std::size_t h = 0; h < nh; ++h) {
        rho_lo[h] = std::min(rho_lo[h], box_point_distance_lo(box, env.hazards[h].centre));
      }
      time += piece_time;
      length += len;
    }
  }

  // Where the tangent may turn without curvature: the subdivision's pieces cannot see it.
  if (t[idx(CertifiedProperty::turning_radius)].active) {
    Tally& turning = t[idx(CertifiedProperty::turning_radius)];
    for (const TangentBreak& b : tangent_breaks(guard, spline)) {
      if (b.verdict == Verdict::Refuted) {
        turning.witness(-kInf, b.u);
      } else if (b.verdict == Verdict::Unknown) {
        turning.lo = -kInf;
        turning.tightest = b.where;
        if (turning.unknown.size() < kMaxReportedUnknownPieces) turning.unknown.push_back(b.where);
        ++turning.unknown_count;
      }
    }
  }

  cert.boxes = boxes;
  cert.overall = Verdict::Proven;
  for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
    const Tally& tp = t[p];
    PropertyCertificate& pc = cert.properties[p];
    if (!tp.active) {
      pc.verdict = Verdict::Proven;  // vacuous: nothing to check (reported as such in the JSON)
      pc.margin_m = Interval(kInf, kInf);
      continue;
    }
    pc.margin_m = Interval(std::min(tp.lo, tp.hi), tp.hi);
    pc.tightest = tp.tightest;
    pc.unknown_pieces = tp.unknown;
    pc.unknown_piece_count = tp.unknown_count;
    if (tp.refuted) {
      pc.verdict = Verdict::Refuted;
      pc.has_witness = true;
      pc.witness_u = tp.witness_u;
    } else if (tp.unknown_count == 0) {
      pc.verdict = Verdict::Proven;
    } else {
      pc.verdict = Verdict::Unknown;
    }
    cert.overall = verdict_and(cert.overall, pc.verdict);
  }
  if (has_seabed) {
    cert.min_vertical_clearance_m = Interval(std::min(vclear_lo, vclear_hi), vclear_hi);
    cert.min_euclidean_clearance_m =
        R > 0.0 ? Interval(std::min(std::max(eclear_lo, 0.0), vclear_hi), std::max(vclear_hi, 0.0)) : Interval(0.0, kInf);
  } else {
    cert.min_vertical_clearance_m = Interval(kInf, kInf);
    cert.min_euclidean_clearance_m = Interval(kInf, kInf);
  }
  double h_lo = 0.0, h_hi = 0.0;
  for (std::size_t h = 0; h < nh; ++h) {
    const Hazard& hz = env.hazards[h];
    const double near_lo = std::max(0.0, round_down(rho_lo[h] - hz.uncertainty_radius_m));
    const double near_hi = round_up(rho_hi[h] + hz.uncertainty_radius_m);
    h_hi = std::max(h_hi, danger_upper(near_lo, hz.l_min_m, hz.l_max_m));
    h_lo = std::max(h_lo, danger_lower(near_hi, hz.l_min_m, hz.l_max_m));
  }
  cert.danger = Interval(std::min(h_lo, h_hi), h_hi);
  // Sums of non-negative pieces: the outward rounding of summing zero-length pieces (degenerate
  // knot spans) had left lower bounds of -2^-1014 (fuzz/certifier finding C2, docs/fuzzing.md).
  cert.time_s = time.nonnegative_by_construction();
  cert.length_m = length.nonnegative_by_construction();
  return cert;
}

Interval time_to_reach(const RouteCertificate& certificate, double u) noexcept {
  if (certificate.timed_pieces.empty()) return Interval(0.0, kInf);
  const FpEnvironmentGuard guard;
  // lo: the lower ends of the pieces wholly before u; hi: the upper ends of every piece that starts
  // before u (the one that holds u contributes at most its whole time). Sums rounded outwards; a
  // rounded step never lowers lo (the exact sum only grows) and adding 0 leaves a sum exact.
  double lo = 0.0, hi = 0.0;
  for (const TimedPiece& p : certificate.timed_pieces) {
    if (!(p.u_lo < u)) continue;
    if (p.u_hi <= u && p.time_s.lo() > 0.0) lo = std::max(lo, round_down(lo + p.time_s.lo()));
    if (p.time_s.hi() > 0.0) hi = round_up(hi + p.time_s.hi());
  }
  return Interval(lo, std::max(lo, hi));
}

Expected<RouteCertificate> certify_route(std::shared_ptr<const Environment> environment, const CubicBSpline& spline,
                                         const CertifyOptions& options) {
  auto certifier = Certifier::create(std::move(environment), options);
  if (!certifier) return Unexpected(certifier.error());
  return certifier->certify(spline);
}

}  // namespace auvplan
