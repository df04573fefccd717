// Fuzzes the route certifier (include/auvplan/certification/route_certificate.hpp,
// docs/certification.md) over the built-in paper-map1 environment (built once).
//
// Input: an options byte (1 in 4 inputs build a Certifier with options decoded from the input,
// each a raw double 1 in 8 so that validate() sees NaN, +-Inf, negative and huge values, with the
// box budget capped at 2048 to keep an input fast); a route byte choosing either 1-6 free points
// (each coordinate a raw double 1 in 8, else a 16-bit fraction of the region widened by 5 % on each
// side) or arbitrary control points with arbitrary knots (CubicBSpline::create); then parameters u
// at which the curve is checked, and the caller's FP environment in the last byte.
//
// Checks: no crash, no exception, errors carry a message; every interval of a certificate is
// well-formed, danger in [0, 1], time and length >= 0; overall is the Kleene conjunction of the
// properties; Proven => margin lo >= 0 (> 0 for the strict seabed clearance); Refuted => a witness
// and margin hi <= 0; the hostile-environment certificate equals the default-environment one bit
// for bit (the guard must make the caller's FP state irrelevant). Soundness as
// tests/property/certifier_soundness_test.cpp: at rigorously enclosed curve points the region,
// depth and seabed margins are not exceeded by the certified lower bounds, and a Proven seabed,
// hull or region property is not contradicted.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/certification/route_certificate.hpp"
#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace auvplan;
using fuzzing::FuzzInput;

std::shared_ptr<const Environment> environment() {
  static const std::shared_ptr<const Environment> env = [] {
    auto scenario = builtin_scenario("paper-map1");
    if (!scenario) std::abort();
    auto built = build_environment(*scenario);
    if (!built) std::abort();
    return std::make_shared<const Environment>(std::move(*built));
  }();
  return env;
}

CertifyOptions fast_defaults() {
  CertifyOptions o;
  o.hull_radius_m = 10.0;
  o.max_subdivision_depth = 8;
  o.max_boxes = 1024;
  return o;
}

const Certifier& default_certifier() {
  static const Certifier instance = [] {
    auto c = Certifier::create(environment(), fast_defaults());
    if (!c) std::abort();
    return std::move(*c);
  }();
  return instance;
}

// A raw double 1 in 8, else `typical` scaled by a 16-bit fraction in [0, 2].
double take_option(FuzzInput& in, double typical) {
  const auto mode = in.take<std::uint8_t>();
  if (mode % 8U == 7U) return in.take<double>();
  return typical * 2.0 * (static_cast<double>(in.take<std::uint16_t>()) / 65535.0);
}

CertifyOptions take_options(FuzzInput& in) {
  CertifyOptions o;
  o.hull_radius_m = take_option(in, 20.0);
  o.clearance_margin_m = take_option(in, 10.0);
  o.max_operating_depth_m = take_option(in, 3000.0);
  o.min_depth_m = take_option(in, 5.0);
  o.max_pitch_deg = take_option(in, 30.0);
  o.min_turning_radius_m = take_option(in, 50.0);
  o.distance_tolerance_m = take_option(in, 1.0);
  o.min_subdivision_depth = in.take<std::uint8_t>() % 6U;
  o.max_subdivision_depth = in.take<std::uint8_t>() % 24U;  // > 20 is invalid on purpose
  o.max_boxes = in.take<std::uint16_t>() % 2049U;          // 0 is invalid on purpose
  return o;
}

double take_coordinate(FuzzInput& in, double lo, double hi) {
  const auto mode = in.take<std::uint8_t>();
  if (mode % 8U == 7U) return in.take<double>();
  const double fraction = static_cast<double>(in.take<std::uint16_t>()) / 65535.0;
  const double span = hi - lo;
  return lo - 0.05 * span + 1.1 * span * fraction;
}

Vec3 take_point(FuzzInput& in, const RegionBox& r) {
  const double x = take_coordinate(in, r.min_x_m, r.max_x_m);
  const double y = take_coordinate(in, r.min_y_m, r.max_y_m);
  const double z = take_coordinate(in, r.min_z_m, r.max_z_m);
  return {x, y, z};
}

bool well_formed(const Interval& x) { return !std::isnan(x.lo()) && !std::isnan(x.hi()) && x.lo() <= x.hi(); }

bool same_interval(const Interval& a, const Interval& b) {
  return (a.lo() == b.lo() || (std::isnan(a.lo()) && std::isnan(b.lo()))) &&
         (a.hi() == b.hi() || (std::isnan(a.hi()) && std::isnan(b.hi())));
}

bool same_certificate(const RouteCertificate& a, const RouteCertificate& b) {
  if (a.overall != b.overall || a.boxes != b.boxes || a.budget_exhausted != b.budget_exhausted) return false;
  if (!same_interval(a.danger, b.danger) || !same_interval(a.time_s, b.time_s) || !same_interval(a.length_m, b.length_m) ||
      !same_interval(a.min_vertical_clearance_m, b.min_vertical_clearance_m) ||
      !same_interval(a.min_euclidean_clearance_m, b.min_euclidean_clearance_m)) {
    return false;
  }
  for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
    const PropertyCertificate& x = a.properties[p];
    const PropertyCertificate& y = b.properties[p];
    if (x.verdict != y.verdict || !same_interval(x.margin_m, y.margin_m) || x.has_witness != y.has_witness ||
        x.unknown_piece_count != y.unknown_piece_count || (x.has_witness && x.witness_u != y.witness_u)) {
      return false;
    }
  }
  return true;
}

void check_certificate(const RouteCertificate& c) {
  if (!(well_formed(c.time_s) && well_formed(c.length_m) && well_formed(c.danger)) || c.time_s.lo() < 0.0 ||
      c.length_m.lo() < 0.0) {
    std::fprintf(stderr, "time [%a, %a], length [%a, %a], danger [%a, %a], boxes %zu\n", c.time_s.lo(), c.time_s.hi(),
                 c.length_m.lo(), c.length_m.hi(), c.danger.lo(), c.danger.hi(), c.boxes);
  }
  AUVPLAN_FUZZ_CHECK(well_formed(c.danger) && c.danger.lo() >= 0.0 && c.danger.hi() <= 1.0);
  AUVPLAN_FUZZ_CHECK(well_formed(c.time_s) && c.time_s.lo() >= 0.0);
  AUVPLAN_FUZZ_CHECK(well_formed(c.length_m) && c.length_m.lo() >= 0.0);
  AUVPLAN_FUZZ_CHECK(well_formed(c.min_vertical_clearance_m) && well_formed(c.min_euclidean_clearance_m));
  Verdict overall = Verdict::Proven;
  for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
    const PropertyCertificate& pc = c.properties[p];
    AUVPLAN_FUZZ_CHECK(well_formed(pc.margin_m));
    AUVPLAN_FUZZ_CHECK(pc.unknown_pieces.size() <= kMaxReportedUnknownPieces &&
                       pc.unknown_pieces.size() <= pc.unknown_piece_count);
    const bool strict = static_cast<CertifiedProperty>(p) == CertifiedProperty::seabed_clearance;
    if (pc.verdict == Verdict::Proven) {
      AUVPLAN_FUZZ_CHECK(strict ? pc.margin_m.lo() > 0.0 : pc.margin_m.lo() >= 0.0);
      AUVPLAN_FUZZ_CHECK(pc.unknown_piece_count == 0);
    }
    if (pc.verdict == Verdict::Refuted) AUVPLAN_FUZZ_CHECK(pc.has_witness && pc.margin_m.hi() <= 0.0);
    overall = verdict_and(overall, pc.verdict);
  }
  AUVPLAN_FUZZ_CHECK(c.overall == overall);
}

// Soundness at one exactly enclosed curve point (the oracle of certifier_soundness_test.cpp).
void check_point(const RouteCertificate& c, const CertifyOptions& opt, const Environment& env,
                 const CubicBSpline& spline, double u) {
  const FpEnvironmentGuard guard;
  auto p = evaluate_enclosure(guard, spline, u, 0);
  if (!p) return;
  const RegionBox& r = env.region;
  const double region_hi = std::min({p->x.hi() - r.min_x_m, r.max_x_m - p->x.lo(), p->y.hi() - r.min_y_m,
                                     r.max_y_m - p->y.lo(), p->z.hi() - r.min_z_m, r.max_z_m - p->z.lo()});
  const auto& region = c.at(CertifiedProperty::region);
  if (std::isfinite(region_hi)) {
    AUVPLAN_FUZZ_CHECK(region.margin_m.lo() <= region_hi + 1e-9 * (1.0 + std::fabs(region_hi)));
    if (region.verdict == Verdict::Proven) AUVPLAN_FUZZ_CHECK(region_hi >= 0.0);
  }
  const double depth_hi = std::min(p->z.hi() + opt.max_operating_depth_m, -opt.min_depth_m - p->z.lo());
  if (std::isfinite(depth_hi)) {
    AUVPLAN_FUZZ_CHECK(c.at(CertifiedProperty::depth_limits).margin_m.lo() <= depth_hi + 1e-9 * (1.0 + std::fabs(depth_hi)));
  }
  if (!env.seabed) return;
  auto clearance = exact_point_clearance(guard, *env.seabed, spline, u);
  if (!clearance) return;
  const auto& seabed = c.at(CertifiedProperty::seabed_clearance);
  AUVPLAN_FUZZ_CHECK(seabed.margin_m.lo() <= clearance->hi() - opt.clearance_margin_m);
  AUVPLAN_FUZZ_CHECK(c.min_vertical_clearance_m.lo() <= clearance->hi());
  if (seabed.verdict == Verdict::Proven) AUVPLAN_FUZZ_CHECK(clearance->hi() > opt.clearance_margin_m);
  if (!(opt.hull_radius_m > 0.0)) return;  // hull clearance is vacuous (inactive) without a hull radius
  const auto& hull = c.at(CertifiedProperty::hull_clearance);
  AUVPLAN_FUZZ_CHECK(hull.margin_m.lo() <= clearance->hi() - opt.hull_radius_m);
  if (hull.verdict == Verdict::Proven) AUVPLAN_FUZZ_CHECK(clearance->hi() > opt.hull_radius_m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const std::shared_ptr<const Environment> env = environment();
  const auto options_byte = in.take<std::uint8_t>();
  std::optional<Certifier> custom;
  const Certifier* certifier = &default_certifier();
  if (options_byte % 4U == 3U) {
    const CertifyOptions o = take_options(in);
    auto created = Certifier::create(env, o);
    const auto valid = o.validate();
    AUVPLAN_FUZZ_CHECK(created.has_value() == valid.has_value());
    if (!created) {
      AUVPLAN_FUZZ_CHECK(!created.error().message.empty());
      return 0;
    }
    custom.emplace(std::move(*created));
    certifier = &*custom;
  }
  const CertifyOptions& opt = certifier->options();

  // The route.
  const auto route_byte = in.take<std::uint8_t>();
  std::optional<CubicBSpline> spline;
  std::vector<Vec3> free_points;
  const bool arbitrary_knots = route_byte % 4U == 3U;
  if (arbitrary_knots) {
    const std::size_t n = 4 + route_byte / 4U % 5U;  // 4..8 control points
    std::vector<Vec3> control;
    for (std::size_t i = 0; i < n; ++i) control.push_back(take_point(in, env->region));
    std::vector<double> knots;
    double knot = 0.0;
    for (std::size_t i = 0; i < n + 4; ++i) {
      const auto step = in.take<std::uint8_t>();
      knot += step % 8U == 7U ? in.take<double>() : (step % 4U) * 0.25;  // repeated knots, raw values
      knots.push_back(knot);
    }
    auto created = CubicBSpline::create(control, knots);
    if (!created) {
      AUVPLAN_FUZZ_CHECK(!created.error().message.empty());
      return 0;
    }
    spline.emplace(std::move(*created));
  } else {
    const std::size_t n = 1 + route_byte / 4U % 6U;
    for (std::size_t i = 0; i < n; ++i) free_points.push_back(take_point(in, env->region));
    auto created = route_spline(env->start, free_points, env->end);
    if (!created) {
      AUVPLAN_FUZZ_CHECK(!created.error().message.empty());
      return 0;
    }
    spline.emplace(std::move(*created));
  }

  Expected<RouteCertificate> hostile_result = [&] {
    const fuzzing::HostileFpScope hostile(fuzzing::last_byte(data, size));
    return arbitrary_knots ? certifier->certify(*spline) : certifier->certify_free_points(free_points);
  }();
  const Expected<RouteCertificate> plain_result = certifier->certify(*spline);
  AUVPLAN_FUZZ_CHECK(hostile_result.has_value() == plain_result.has_value());
  if (!plain_result) {
    AUVPLAN_FUZZ_CHECK(!plain_result.error().message.empty() && !hostile_result.error().message.empty());
    AUVPLAN_FUZZ_CHECK(plain_result.error().code == hostile_result.error().code);
    return 0;
  }
  if (!same_certificate(*plain_result, *hostile_result)) {
    const RouteCertificate& a = *plain_result;
    const RouteCertificate& b = *hostile_result;
    std::fprintf(stderr, "default vs hostile: overall %d %d, boxes %zu %zu, time [%a, %a] [%a, %a], danger [%a, %a] [%a, %a]\n",
                 static_cast<int>(a.overall), static_cast<int>(b.overall), a.boxes, b.boxes, a.time_s.lo(), a.time_s.hi(),
                 b.time_s.lo(), b.time_s.hi(), a.danger.lo(), a.danger.hi(), b.danger.lo(), b.danger.hi());
    for (std::size_t p = 0; p < kCertifiedPropertyCount; ++p) {
      std::fprintf(stderr, "  %s: %d %d, margin [%a, %a] [%a, %a]\n",
                   std::string(certified_property_name(static_cast<CertifiedProperty>(p))).c_str(),
                   static_cast<int>(a.properties[p].verdict), static_cast<int>(b.properties[p].verdict),
                   a.properties[p].margin_m.lo(), a.properties[p].margin_m.hi(), b.properties[p].margin_m.lo(),
                   b.properties[p].margin_m.hi());
    }
  }
  AUVPLAN_FUZZ_CHECK(same_certificate(*plain_result, *hostile_result));
  check_certificate(*plain_result);
  for (int s = 0; s < 4; ++s) {
    const double fraction = static_cast<double>(in.take<std::uint16_t>()) / 65535.0;
    const double u = spline->u_min() + fraction * (spline->u_max() - spline->u_min());
    if (std::isfinite(u)) check_point(*plain_result, opt, *env, *spline, std::clamp(u, spline->u_min(), spline->u_max()));
  }
  return 0;
}
