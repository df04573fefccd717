// Certificate of a route over its entire continuous cubic B-spline (method and proofs in
// docs/certification.md). Every span of the curve is enclosed by Bezier boxes (bspline_enclosure),
// subdivided adaptively until each property is decided or the budget is spent.
//
// Guarantee: the exact real curve defined by the double control points and knots is the object
// certified. Proven: the property holds at every parameter u of the domain, rounding included.
// Refuted: an exactly enclosed point (or derivative) of the curve violates it (a witness). Unknown:
// neither within the budget; `unknown_pieces` says where.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "auvplan/config.hpp"
#include "auvplan/environment/environment.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/bspline_enclosure.hpp"
#include "auvplan/geometry/interval.hpp"
#include "auvplan/geometry/verdict.hpp"

namespace auvplan {

struct CertifyOptions {
  double hull_radius_m = 0.0;             // Euclidean clearance required between curve and seabed
  double clearance_margin_m = 0.0;        // required vertical seabed clearance (strict: > margin)
  double max_operating_depth_m = 6000.0;  // depth rating: depth <= this
  double min_depth_m = 0.0;               // depth >= this
  double max_pitch_deg = 30.0;            // |pitch| <= this wherever C' != 0
  double min_turning_radius_m = 50.0;     // curvature <= 1 / this (0: no limit)
  unsigned min_subdivision_depth = 2;     // every span is split at least this often (tighter T)
  unsigned max_subdivision_depth = 14;    // <= kMaxSubdivisionDepth
  std::size_t max_boxes = 1u << 16;       // total sub-span boxes examined, over all spans
  double distance_tolerance_m = 1.0;      // refine hazard distances until this close (danger interval)
  // Finite, >= 0 where it makes sense, 0 < max_pitch_deg <= 90, depths ordered, budget > 0.
  [[nodiscard]] Expected<void> validate() const;
};

enum class CertifiedProperty : std::uint8_t {
  seabed_clearance = 0,  // vertical clearance > clearance_margin_m everywhere
  hull_clearance = 1,    // Euclidean distance to the seabed surface >= hull_radius_m (and not below it)
  hazard_standoff = 2,   // every possible hazard position is farther than l_min_m (danger < 1)
  region = 3,            // inside the region box
  depth_limits = 4,      // min_depth_m <= depth <= max_operating_depth_m
  pitch = 5,             // |pitch| <= max_pitch_deg
  turning_radius = 6,    // 3-D and horizontal curvature <= 1 / min_turning_radius_m, tangent continuous
  passable = 7,          // every realisation of the current box field lets the AUV pass (T+ finite)
};
inline constexpr std::size_t kCertifiedPropertyCount = 8;
std::string_view certified_property_name(CertifiedProperty property) noexcept;
// The unit of a property's margin ("m", "rad", "1/m", "m/s").
std::string_view certified_property_unit(CertifiedProperty property) noexcept;

// A parameter range [u_lo, u_hi] of span `span` (CubicBSpline span numbering).
struct SpanRange {
  std::size_t span = 0;
  double u_lo = 0.0;
  double u_hi = 0.0;
};

struct PropertyCertificate {
  Verdict verdict = Verdict::Unknown;
  // Encloses the minimum over the whole curve of (quantity - limit), in the property's unit:
  // lo from the boxes (every piece), hi from exactly enclosed curve points (witnesses). For the
  // strict properties (seabed_clearance) Proven means margin.lo > 0, otherwise margin.lo >= 0.
  Interval margin_m = Interval::entire();
  SpanRange tightest;                  // the piece whose box gave margin.lo
  std::vector<SpanRange> unknown_pieces;  // undecided leaves (first kMaxReportedUnknownPieces)
  std::size_t unknown_piece_count = 0;    // all of them
  bool has_witness = false;            // Refuted: the parameter of the violating point
  double witness_u = 0.0;
};
inline constexpr std::size_t kMaxReportedUnknownPieces = 16;

// A leaf of the certificate's subdivision with the enclosure of the time the vehicle takes along
// it. The leaves tile the curve's domain in order, so the time to reach a parameter u is at least
// the sum of the lower ends of the leaves that end at or before u and at most the sum of the upper
// ends of the leaves that start before u (time_to_reach).
struct TimedPiece {
  double u_lo = 0.0;
  double u_hi = 0.0;
  Interval time_s = Interval(0.0);
};

struct RouteCertificate {
  std::array<PropertyCertificate, kCertifiedPropertyCount> properties{};
  Verdict overall = Verdict::Unknown;  // conjunction (Kleene) of every property
  Interval min_vertical_clearance_m = Interval::entire();   // +inf without bathymetry
  Interval min_euclidean_clearance_m = Interval::entire();  // lower bound min(hull radius, ...); see docs
  Interval danger = Interval(0.0, 1.0);                     // [H-, H+] over all hazards
  Interval time_s = Interval(0.0, interval_detail::infinity);  // navigation time over the curve
  Interval length_m = Interval(0.0, interval_detail::infinity);  // arc length of the curve
  std::size_t boxes = 0;            // sub-span boxes examined
  unsigned max_depth_reached = 0;   // deepest subdivision used
  bool budget_exhausted = false;    // max_boxes or max_subdivision_depth stopped some refinement
  std::vector<TimedPiece> timed_pieces;  // the leaves in curve order (see TimedPiece)

  [[nodiscard]] const PropertyCertificate& at(CertifiedProperty p) const noexcept {
    return properties[static_cast<std::size_t>(p)];
  }
};

// Pre-processed environment (current boxes with their trigonometry, seabed slope bounds), immutable
// and shareable between threads; certify() allocates only its own result and work list.
class Certifier {
 public:
  static Expected<Certifier> create(std::shared_ptr<const Environment> environment, const CertifyOptions& options);
  ~Certifier();
  Certifier(Certifier&&) noexcept;
  Certifier& operator=(Certifier&&) noexcept;
  Certifier(const Certifier&) = delete;
  Certifier& operator=(const Certifier&) = delete;

  [[nodiscard]] Expected<RouteCertificate> certify(const FpEnvironmentGuard& guard, const CubicBSpline& spline) const;
  [[nodiscard]] Expected<RouteCertificate> certify(const CubicBSpline& spline) const;
  // The route spline S,S,S, free points, E,E,E of the environment's start and end.
  [[nodiscard]] Expected<RouteCertificate> certify_free_points(const std::vector<Vec3>& free_points) const;

  [[nodiscard]] const CertifyOptions& options() const noexcept;
  [[nodiscard]] const Environment& environment() const noexcept;

 private:
  struct Impl;
  explicit Certifier(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

// Encloses the time from the curve's start to parameter u from the certificate's timed pieces
// (TimedPiece); [0, +inf] when the certificate has none.
Interval time_to_reach(const RouteCertificate& certificate, double u) noexcept;

// Convenience: create + certify.
Expected<RouteCertificate> certify_route(std::shared_ptr<const Environment> environment, const CubicBSpline& spline,
                                         const CertifyOptions& options);

// Rigorous seabed clearance at one exact curve point (for witnesses and tests): encloses
// C_z(u) - seabed(C_x(u), C_y(u)). position_outside_data off the grid.
Expected<Interval> exact_point_clearance(const FpEnvironmentGuard& guard, const HeightField& field,
                                         const CubicBSpline& spline, double u);

}  // namespace auvplan
