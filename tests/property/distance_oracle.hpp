// Exact squared point-segment distance (GMP rationals) and hostile geometry generators for the
// distance property tests (docs/numerics-intervals.md, "Point-segment distance").
#pragma once

#include <cmath>

#include "auvplan/geometry/vec3.hpp"
#include "property/exact_oracle.hpp"

namespace auvplan::oracle {

// rho^2 = |p - q|^2 with q the nearest point of the closed segment [a, b], exactly:
// t* = clamp(D.E / D.D, 0, 1) (docs/design/algorithms.md#sec-6), written without division except in the
// interior piece: |E|^2 - (D.E)^2 / |D|^2.
class ExactSegmentDistance {
 public:
  // Sets `rho2` to the exact squared distance.
  void squared(const Vec3& p, const Vec3& a, const Vec3& b, Rational& rho2) {
    diff(e_, p, a);
    dot(rho2, e_, e_);
    if (a == b) return;
    diff(d_, b, a);
    dot(along_, d_, e_);
    if (along_.sign() <= 0) return;
    dot(dd_, d_, d_);
    if (mpq_cmp(along_.get(), dd_.get()) >= 0) {
      diff(f_, p, b);
      dot(rho2, f_, f_);
      return;
    }
    mul(t1_, along_, along_);
    div(t2_, t1_, dd_);
    sub(t1_, rho2, t2_);
    mpq_set(rho2.get(), t1_.get());
  }

 private:
  struct Q3 {
    Rational x, y, z;
  };
  static void diff(Q3& out, const Vec3& p, const Vec3& q) {
    Rational t;
    out.x.set(p.x);
    t.set(q.x);
    sub(out.x, out.x, t);
    out.y.set(p.y);
    t.set(q.y);
    sub(out.y, out.y, t);
    out.z.set(p.z);
    t.set(q.z);
    sub(out.z, out.z, t);
  }
  void dot(Rational& out, const Q3& u, const Q3& v) {
    mul(out, u.x, v.x);
    mul(s_, u.y, v.y);
    add(out, out, s_);
    mul(s_, u.z, v.z);
    add(out, out, s_);
  }
  Q3 d_, e_, f_;
  Rational along_, dd_, t1_, t2_, s_;
};

// lo <= rho <= hi for rho = sqrt(rho2) >= 0, decided exactly on squares (lo, hi doubles).
inline bool encloses_sqrt(const Interval& r, const Rational& rho2) {
  if (std::isnan(r.lo()) || std::isnan(r.hi()) || r.lo() > r.hi()) return false;
  if (r.hi() < 0.0) return false;
  Rational b, b2;
  if (r.lo() > 0.0) {
    b.set(r.lo());
    mul(b2, b, b);
    if (mpq_cmp(b2.get(), rho2.get()) > 0) return false;
  }
  if (r.hi() != kInf) {
    b.set(r.hi());
    mul(b2, b, b);
    if (mpq_cmp(b2.get(), rho2.get()) < 0) return false;
  }
  return true;
}

// Encloses [max(0, rho - radius), rho + radius] (radius >= 0), decided exactly.
inline bool encloses_ball_range(const Interval& r, const Rational& rho2, double radius) {
  if (std::isnan(r.lo()) || std::isnan(r.hi()) || r.lo() > r.hi() || r.lo() < 0.0) return false;
  Rational rad(radius), b, b2;
  // lo <= max(0, rho - radius): lo == 0, or lo + radius <= rho.
  if (r.lo() > 0.0) {
    b.set(r.lo());
    add(b, b, rad);
    mul(b2, b, b);
    if (mpq_cmp(b2.get(), rho2.get()) > 0) return false;
  }
  // hi >= rho + radius: hi - radius >= 0 and (hi - radius)^2 >= rho^2.
  if (r.hi() != kInf) {
    b.set(r.hi());
    sub(b, b, rad);
    if (b.sign() < 0) return false;
    mul(b2, b, b);
    if (mpq_cmp(b2.get(), rho2.get()) < 0) return false;
  }
  return true;
}

// ---- hostile geometry -----------------------------------------------------------------------

inline Vec3 random_in_cube(RandomStream& rs, double half) {
  return {rs.uniform(-half, half), rs.uniform(-half, half), rs.uniform(-half, half)};
}
inline Vec3 hostile_vec(RandomStream& rs) {
  return {hostile_double(rs, false), hostile_double(rs, false), hostile_double(rs, false)};
}

struct SegmentCase {
  Vec3 p;
  Vec3 a;
  Vec3 b;
  int family = 0;  // which generator branch (for per-family width statistics)
};
inline constexpr int kSegmentFamilies = 10;
inline const char* const kSegmentFamilyNames[kSegmentFamilies] = {
    "domain cube 1e7", "UTM km-scale", "on/near segment", "end-point planes", "degenerate/ulp-short",
    "collinear", "subnormal range", "hostile doubles", "mixed scales", "near an end point"};

// Families: the input domain; UTM-sized offsets with km-scale geometry; points on or a hair off
// the segment; points on (or next to) the planes through the end points perpendicular to the
// segment, where the piece of the distance function changes; degenerate and ulp-short segments;
// collinear points; subnormal-range coordinates; per-coordinate hostile doubles.
inline SegmentCase hostile_segment_case_of(RandomStream& rs, int family);
inline SegmentCase hostile_segment_case(RandomStream& rs) {
  const int family = static_cast<int>(rs.uniform_index(kSegmentFamilies));
  SegmentCase c = hostile_segment_case_of(rs, family);
  c.family = family;
  return c;
}
inline SegmentCase hostile_segment_case_of(RandomStream& rs, int family) {
  const Vec3 utm{5e5 + rs.uniform(0.0, 5e5), 4e6 + rs.uniform(0.0, 1e6), -rs.uniform(0.0, 6000.0)};
  switch (family) {
    case 0: return {random_in_cube(rs, 1e7), random_in_cube(rs, 1e7), random_in_cube(rs, 1e7)};
    case 1: return {utm + random_in_cube(rs, 2e4), utm + random_in_cube(rs, 1e4), utm + random_in_cube(rs, 1e4)};
    case 2: {  // on or a hair off the segment
      const Vec3 a = utm + random_in_cube(rs, 1e4);
      const Vec3 b = utm + random_in_cube(rs, 1e4);
      const double t = rs.uniform01();
      const Vec3 off = random_in_cube(rs, std::ldexp(1.0, -static_cast<int>(rs.uniform_index(60))));
      return {a + t * (b - a) + off, a, b};
    }
    case 3: {  // on the plane through an end point perpendicular to the segment
      const Vec3 a = utm + random_in_cube(rs, 1e4);
      const Vec3 b = utm + random_in_cube(rs, 1e4);
      const Vec3 d = b - a;
      const Vec3 w = random_in_cube(rs, 1.0);
      Vec3 perp = cross(d, w);
      const double scale = rs.uniform(0.0, 5e3) / (norm(perp) + 1e-300);
      perp = scale * perp;
      const double nudge_mantissa = rs.uniform(-1.0, 1.0);
      const Vec3 nudge = std::ldexp(nudge_mantissa, -static_cast<int>(rs.uniform_index(80))) * d;
      return {((rs.next_u64() & 1u) != 0 ? a : b) + perp + nudge, a, b};
    }
    case 4: {  // degenerate or ulp-short segments
      const Vec3 a = (rs.next_u64() & 1u) != 0 ? utm + random_in_cube(rs, 1e4) : random_in_cube(rs, 1.0);
      Vec3 b = a;
      if ((rs.next_u64() & 1u) != 0) b.x = std::nextafter(a.x, oracle::kInf);
      if ((rs.next_u64() & 1u) != 0) b.y = std::nextafter(a.y, -oracle::kInf);
      return {a + random_in_cube(rs, std::ldexp(1.0, static_cast<int>(rs.uniform_index(40)) - 30)), a, b};
    }
    case 5: {  // collinear point, beyond either end or inside
      const Vec3 a = utm + random_in_cube(rs, 1e4);
      const Vec3 b = utm + random_in_cube(rs, 1e4);
      return {a + rs.uniform(-2.0, 3.0) * (b - a), a, b};
    }
    case 6: {  // subnormal-range and tiny coordinates
      const auto tiny = [&] {
        const double m = rs.uniform(-1.0, 1.0);
        return std::ldexp(m, -1022 - static_cast<int>(rs.uniform_index(52)));
      };
      return {{tiny(), tiny(), tiny()}, {tiny(), tiny(), tiny()}, {tiny(), tiny(), tiny()}};
    }
    case 7: return {hostile_vec(rs), hostile_vec(rs), hostile_vec(rs)};
    case 8: {  // mixed scales: km segment near the origin, point at subnormal or UTM distance
      const Vec3 a = random_in_cube(rs, 1e3);
      const Vec3 b = random_in_cube(rs, 1e3);
      return {(rs.next_u64() & 1u) != 0 ? hostile_vec(rs) : utm, a, b};
    }
    default: {  // points near an end point
      const Vec3 a = utm + random_in_cube(rs, 1e4);
      const Vec3 b = utm + random_in_cube(rs, 1e4);
      return {a + random_in_cube(rs, std::ldexp(1.0, -static_cast<int>(rs.uniform_index(50)))), a, b};
    }
  }
}

}  // namespace auvplan::oracle
