// Exact and directed-rounding oracles for the kernel's enclosure property tests, and the hostile
// input generators they share (docs/numerics-intervals.md, "How the enclosures are tested").
//
// Exact values: GMP rationals (mpq_t). Every double is a dyadic rational, so sums, differences,
// products and squared distances of doubles are computed without error.
// Non-rational values (quotients, sqrt, sin, cos, atan2): MPFR at 256 bits with directed rounding,
// giving a certified pair down <= exact <= up.
#pragma once

#include <gmp.h>
#include <mpfr.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/geometry/interval.hpp"
#include "auvplan/random/random_stream.hpp"

namespace auvplan::oracle {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// RAII rational.
class Rational {
 public:
  Rational() { mpq_init(q_); }
  explicit Rational(double x) {
    mpq_init(q_);
    mpq_set_d(q_, x);  // exact for every finite double
  }
  ~Rational() { mpq_clear(q_); }
  Rational(const Rational& o) {
    mpq_init(q_);
    mpq_set(q_, o.q_);
  }
  Rational& operator=(const Rational& o) {
    if (this != &o) mpq_set(q_, o.q_);
    return *this;
  }
  void set(double x) { mpq_set_d(q_, x); }
  mpq_t& get() { return q_; }
  const mpq_t& get() const { return q_; }
  [[nodiscard]] double to_double() const { return mpq_get_d(q_); }
  [[nodiscard]] int sign() const { return mpq_sgn(q_); }

 private:
  mpq_t q_;
};
inline void add(Rational& r, const Rational& a, const Rational& b) { mpq_add(r.get(), a.get(), b.get()); }
inline void sub(Rational& r, const Rational& a, const Rational& b) { mpq_sub(r.get(), a.get(), b.get()); }
inline void mul(Rational& r, const Rational& a, const Rational& b) { mpq_mul(r.get(), a.get(), b.get()); }
inline void div(Rational& r, const Rational& a, const Rational& b) { mpq_div(r.get(), a.get(), b.get()); }
// Compares a double bound (possibly infinite) with an exact rational: -1, 0, +1 for <, ==, >.
inline int compare(double bound, const Rational& exact) {
  if (bound == kInf) return 1;
  if (bound == -kInf) return -1;
  Rational b(bound);
  const int c = mpq_cmp(b.get(), exact.get());
  return (c > 0) - (c < 0);
}
// lo <= exact <= hi, with NaN bounds failing.
inline bool encloses(const Interval& r, const Rational& exact) {
  if (std::isnan(r.lo()) || std::isnan(r.hi())) return false;
  return compare(r.lo(), exact) <= 0 && compare(r.hi(), exact) >= 0;
}

// RAII MPFR number at the oracle precision.
inline constexpr mpfr_prec_t kOraclePrecision = 256;
class BigFloat {
 public:
  BigFloat() { mpfr_init2(x_, kOraclePrecision); }
  ~BigFloat() { mpfr_clear(x_); }
  BigFloat(const BigFloat&) = delete;
  BigFloat& operator=(const BigFloat&) = delete;
  mpfr_t& get() { return x_; }
  const mpfr_t& get() const { return x_; }

 private:
  mpfr_t x_;
};
// Is the double bound <= the MPFR value (which is itself a certified lower bound of the exact)?
inline bool bound_at_most(double bound, const BigFloat& v) {
  if (std::isnan(bound)) return false;
  if (bound == -kInf) return true;
  if (bound == kInf) return false;
  return mpfr_cmp_d(v.get(), bound) >= 0;
}
inline bool bound_at_least(double bound, const BigFloat& v) {
  if (std::isnan(bound)) return false;
  if (bound == kInf) return true;
  if (bound == -kInf) return false;
  return mpfr_cmp_d(v.get(), bound) <= 0;
}

// ---- hostile inputs -----------------------------------------------------------------------------

// Every random draw is sequenced in its own statement (argument evaluation order is unspecified, and
// the same seed must give the same cases with g++ and clang).
//
// A double drawn from one of several hostile families: ordinary, UTM-sized (1e6 m), subnormal,
// near DBL_MIN, signed zeros, log-uniform over the whole range, exact small integers, huge.
inline double hostile_double(RandomStream& rs, bool allow_huge = true) {
  const double sign = (rs.next_u64() & 1u) != 0 ? -1.0 : 1.0;
  switch (rs.uniform_index(allow_huge ? 10 : 9)) {
    case 0: return rs.uniform(-1.0, 1.0);
    case 1: return sign * (1e6 + rs.uniform(-5e4, 5e4));  // UTM easting/northing-sized
    case 2: {                                            // subnormal
      const auto bits = rs.next_u64() & ((1ULL << 52) - 1);
      return sign * std::ldexp(static_cast<double>(bits), -1074);
    }
    case 3: {
      const double m = 1.0 + rs.uniform01();
      return sign * std::ldexp(m, -1022 - static_cast<int>(rs.uniform_index(3)));
    }
    case 4: return sign * 0.0;  // +0 or -0
    case 5: {
      const double m = 0.5 + 0.5 * rs.uniform01();
      return sign * std::ldexp(m, static_cast<int>(rs.uniform_index(120)) - 60);
    }
    case 6: return sign * static_cast<double>(rs.uniform_index(17));
    case 7: return rs.uniform(-1e7, 1e7);  // the input domain
    case 8: {
      const double m = 0.5 + 0.5 * rs.uniform01();
      return sign * std::ldexp(m, static_cast<int>(rs.uniform_index(2098)) - 1074);
    }
    default: {
      const double m = 0.5 + 0.5 * rs.uniform01();
      return sign * std::ldexp(m, 900 + static_cast<int>(rs.uniform_index(124)));
    }
  }
}

// An interval from one of several families: point, one ulp wide, two hostile ends, wide, around
// zero, signed-zero ends, and near-degenerate (x and x plus a tiny relative offset).
inline Interval hostile_interval(RandomStream& rs, bool allow_huge = true) {
  const double x = hostile_double(rs, allow_huge);
  switch (rs.uniform_index(8)) {
    case 0: return Interval(x);
    case 1: return Interval(x, std::nextafter(x, kInf));
    case 2: return Interval::spanning(x, hostile_double(rs, allow_huge));
    case 3: {
      const double lo = -rs.uniform(0.0, 1e7);
      return Interval(lo, rs.uniform(0.0, 1e7));
    }
    case 4: return Interval(-0.0, 0.0);
    case 5: return (rs.next_u64() & 1u) != 0 ? Interval(-0.0, std::fabs(x)) : Interval(-std::fabs(x), 0.0);
    case 6: return Interval::spanning(x, x * (1.0 + rs.uniform(-1e-12, 1e-12)));
    default: return Interval::spanning(x, x + rs.uniform(-1.0, 1.0));
  }
}

// A point of x: an end point, or a random interior point (clamped: the affine formula can round
// outside).
inline double point_in(RandomStream& rs, const Interval& x) {
  switch (rs.uniform_index(4)) {
    case 0: return x.lo();
    case 1: return x.hi();
    default: {
      if (!x.is_finite()) return x.lo() == -kInf ? (x.hi() == kInf ? 0.0 : x.hi()) : x.lo();
      const double t = rs.uniform01();
      const double v = x.lo() + t * (x.hi() - x.lo());
      if (!std::isfinite(v)) return 0.5 * x.lo() + 0.5 * x.hi();
      return std::clamp(v, x.lo(), x.hi());
    }
  }
}

// ---- width statistics ---------------------------------------------------------------------------

// Collects relative widths (width / |exact|) and absolute widths where the exact value is ~0, and
// prints median, p99 and max in one line per primitive (copied into docs/numerics-intervals.md).
class WidthStats {
 public:
  explicit WidthStats(std::string name) : name_(std::move(name)) {}
  void add(double width, double exact_magnitude) {
    if (!std::isfinite(width)) return;
    // Relative only where the absolute floor DBL_MIN of the outward steps is below a quarter ulp.
    if (exact_magnitude >= 0x1p-968) {
      relative_.push_back(width / exact_magnitude);
    } else {
      absolute_.push_back(width);
    }
  }
  void print() {
    std::printf("[ widths   ] %-34s relative n=%zu %s | absolute(exact~0) n=%zu %s\n", name_.c_str(),
                relative_.size(), summary(relative_).c_str(), absolute_.size(), summary(absolute_).c_str());
    std::fflush(stdout);
  }

 private:
  static std::string summary(std::vector<double>& v) {
    if (v.empty()) return "-";
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))]; };
    char buf[160];
    std::snprintf(buf, sizeof buf, "median=%.3g p99=%.3g max=%.3g", at(0.5), at(0.99), v.back());
    return buf;
  }
  std::string name_;
  std::vector<double> relative_;
  std::vector<double> absolute_;
};

}  // namespace auvplan::oracle
