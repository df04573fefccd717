// The packed current cells (packed_current_cells.hpp): binary32 storage with the box bounds
// rounded outwards. Properties over many random cells (printed seed, AUVPLAN_TEST_SEED; case count
// scaled by AUVPLAN_TEST_CASES_SCALE): the stored box contains the double box and each bound is the
// nearest float on its outer side (so at most one float ulp wider); speeds at and below zero,
// directions across +-pi and full circles, huge, infinite and subnormal bounds; NaN kept (and
// rejected by CurrentModel::create); the nominal rounded to nearest; the caller's rounding mode and
// FTZ/DAZ without effect; and the bytes per cell.
#include <gtest/gtest.h>

#include <bit>
#include <cfenv>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "auvplan/environment/current_grid.hpp"
#include "auvplan/evaluation/current_model.hpp"
#include "auvplan/geometry/fp_environment.hpp"
#include "auvplan/random/random_stream.hpp"
#include "support/test_seed.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#define AUVPLAN_TEST_X86 1
#else
#define AUVPLAN_TEST_X86 0
#endif

namespace auvplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kInfF = std::numeric_limits<float>::infinity();
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A bound of one of the kinds the property must cover.
double random_bound(RandomStream& rs, double typical_lo, double typical_hi) {
  const double pick = rs.uniform01();
  const double sign = rs.uniform01() < 0.5 ? -1.0 : 1.0;
  if (pick < 0.55) return rs.uniform(typical_lo, typical_hi);
  if (pick < 0.62) return sign * std::ldexp(rs.uniform(1.0, 2.0), -1074 + static_cast<int>(rs.uniform_index(52)));  // subnormal double
  if (pick < 0.68) return sign * std::ldexp(rs.uniform(1.0, 2.0), -149 + static_cast<int>(rs.uniform_index(30)));   // subnormal float
  if (pick < 0.74) return sign * std::ldexp(rs.uniform(1.0, 2.0), 100 + static_cast<int>(rs.uniform_index(923)));   // beyond FLT_MAX
  if (pick < 0.78) return sign * static_cast<double>(FLT_MAX) * rs.uniform(0.999999, 1.000001);                // at the float edge
  if (pick < 0.80) return sign * kInf;
  if (pick < 0.83) return sign * DBL_MAX;
  if (pick < 0.86) return sign * 0.0;
  if (pick < 0.93) return static_cast<double>(static_cast<float>(rs.uniform(typical_lo, typical_hi)));  // exact floats
  return sign * std::ldexp(rs.uniform(1.0, 2.0), static_cast<int>(rs.uniform_index(200)) - 100);
}

// Direction boxes: arcs about any heading with any half-width, some past +-pi, some full circles.
Interval random_direction(RandomStream& rs) {
  const double pick = rs.uniform01();
  if (pick < 0.05) return {-std::numbers::pi, 3.0 * std::numbers::pi};  // the builder's full circle
  if (pick < 0.10) return {-std::nextafter(std::numbers::pi, 4.0), std::nextafter(std::numbers::pi, 4.0)};
  if (pick < 0.15) {  // widths just below 2 pi: the rounding may make them full circles
    const double lo = rs.uniform(-std::numbers::pi, std::numbers::pi);
    return {lo, lo + kTwoPi * (1.0 - std::ldexp(rs.uniform01(), -20))};
  }
  if (pick < 0.25) {  // arbitrary bounds, ordered
    const double a = random_bound(rs, -10.0, 10.0), b = random_bound(rs, -10.0, 10.0);
    return Interval::spanning(a, b);
  }
  const double centre = rs.uniform(-std::numbers::pi, std::numbers::pi);
  const double half = rs.uniform01() < 0.2 ? 0.0 : rs.uniform(0.0, std::numbers::pi);
  return {centre - half, centre + half};  // may pass +-pi
}

CurrentCell random_cell(RandomStream& rs) {
  CurrentCell c;
  c.valid = rs.uniform01() < 0.9;
  const double a = random_bound(rs, -0.2, 3.0), b = random_bound(rs, -0.2, 3.0);  // some negative speeds
  c.speed_mps = Interval::spanning(a, b);
  c.direction_rad = random_direction(rs);
  c.east_mps = random_bound(rs, -2.0, 2.0);
  c.north_mps = random_bound(rs, -2.0, 2.0);
  return c;
}

// x lies at or above the float f, and the next float up is above x: f is the float at or below x.
void expect_float_at_or_below(double x, double stored, const char* what, std::uint64_t n) {
  const float f = static_cast<float>(stored);
  ASSERT_EQ(static_cast<double>(f), stored) << what << " is not a float, case " << n;
  EXPECT_LE(stored, x) << what << " " << x << " case " << n;
  if (!std::isinf(x)) {
    EXPECT_GT(static_cast<double>(std::nextafter(f, kInfF)), x) << what << " not tight, " << x << " case " << n;
  }
}
void expect_float_at_or_above(double x, double stored, const char* what, std::uint64_t n) {
  const float f = static_cast<float>(stored);
  ASSERT_EQ(static_cast<double>(f), stored) << what << " is not a float, case " << n;
  EXPECT_GE(stored, x) << what << " " << x << " case " << n;
  if (!std::isinf(x)) {
    EXPECT_LT(static_cast<double>(std::nextafter(f, -kInfF)), x) << what << " not tight, " << x << " case " << n;
  }
}
// The nominal: the float nearest x (ties either way).
void expect_nearest_float(double x, double stored, const char* what, std::uint64_t n) {
  const float f = static_cast<float>(stored);
  ASSERT_EQ(static_cast<double>(f), stored) << what << " case " << n;
  if (std::isinf(x)) {
    EXPECT_EQ(stored, x) << what << " case " << n;
    return;
  }
  if (std::isinf(stored)) {  // overflow: beyond FLT_MAX by at least half an ulp
    EXPECT_GE(std::fabs(x), static_cast<double>(FLT_MAX)) << what << " case " << n;
    return;
  }
  const double err = std::fabs(stored - x);
  EXPECT_LE(err, std::fabs(static_cast<double>(std::nextafter(f, kInfF)) - x)) << what << " case " << n;
  EXPECT_LE(err, std::fabs(static_cast<double>(std::nextafter(f, -kInfF)) - x)) << what << " case " << n;
}

TEST(PackedCurrentCells, StoredBoxIsTheTightestFloatBoxContainingTheDoubleBox) {
  // The checks (casts to float, nextafter, comparisons at the subnormal edge) need the default FP
  // environment, also when the suite runs hostile (docs/testing.md); set() takes its own guard.
  const FpEnvironmentGuard fixture_guard;
  RandomStream rs(testing::test_seed("PackedCurrentCells.StoredBoxIsTheTightestFloatBox"));
  const std::uint64_t cases = testing::scaled_cases(200000);
  PackedCurrentCells cells(1);
  std::uint64_t full_before = 0, full_after = 0, past_pi = 0, subnormal = 0, huge = 0, negative = 0;
  for (std::uint64_t n = 0; n < cases; ++n) {
    const CurrentCell c = random_cell(rs);
    cells.set(0, c);
    const CurrentCell d = cells[0];
    EXPECT_EQ(d.valid, c.valid) << n;
    expect_float_at_or_below(c.speed_mps.lo(), d.speed_mps.lo(), "speed lo", n);
    expect_float_at_or_above(c.speed_mps.hi(), d.speed_mps.hi(), "speed hi", n);
    expect_float_at_or_below(c.direction_rad.lo(), d.direction_rad.lo(), "direction lo", n);
    expect_float_at_or_above(c.direction_rad.hi(), d.direction_rad.hi(), "direction hi", n);
    expect_nearest_float(c.east_mps, d.east_mps, "east", n);
    expect_nearest_float(c.north_mps, d.north_mps, "north", n);
    // The decoded box contains the double box, hence every current it allowed.
    EXPECT_TRUE(d.speed_mps.contains(c.speed_mps.lo()) && d.speed_mps.contains(c.speed_mps.hi())) << n;
    EXPECT_TRUE(d.direction_rad.contains(c.direction_rad.lo()) && d.direction_rad.contains(c.direction_rad.hi())) << n;
    // Sign of a speed bound is kept (a non-negative lower bound stays non-negative, so
    // CurrentModel::create accepts exactly the cells it accepted before).
    EXPECT_EQ(c.speed_mps.lo() < 0.0, d.speed_mps.lo() < 0.0) << n;
    // Width: a full circle stays one; in the normal float range each end moves < 1 float ulp.
    const double w = c.direction_rad.hi() - c.direction_rad.lo(), dw = d.direction_rad.hi() - d.direction_rad.lo();
    if (w >= kTwoPi) {
      ++full_before;
      EXPECT_GE(dw, kTwoPi) << n;
    }
    full_after += dw >= kTwoPi ? 1 : 0;
    const double lo = c.direction_rad.lo(), hi = c.direction_rad.hi();
    if (std::fabs(lo) >= 0x1p-126 && std::fabs(hi) >= 0x1p-126 && std::fabs(lo) <= FLT_MAX && std::fabs(hi) <= FLT_MAX) {
      EXPECT_LE(dw - w, (0x1p-23 + 4 * DBL_EPSILON) * (std::fabs(lo) + std::fabs(hi))) << n;
    }
    past_pi += (hi > std::numbers::pi || lo < -std::numbers::pi) && w < kTwoPi ? 1 : 0;
    subnormal += std::fabs(c.speed_mps.lo()) < DBL_MIN && c.speed_mps.lo() != 0.0 ? 1 : 0;
    huge += std::fabs(c.speed_mps.hi()) > FLT_MAX ? 1 : 0;
    negative += c.speed_mps.lo() < 0.0 ? 1 : 0;
    // Re-packing a decoded cell is exact (tests copy snapshots that way).
    PackedCurrentCells again(1);
    again.set(0, d);
    EXPECT_EQ(std::memcmp(&again.packed(0), &cells.packed(0), sizeof(PackedCurrentCells::Packed)), 0) << n;
    if (::testing::Test::HasFailure()) break;
  }
  std::printf("[ packed   ] %llu cells: %llu full circles (%llu after rounding), %llu arcs past +-pi, %llu subnormal "
              "and %llu negative lower speeds, %llu upper speeds beyond FLT_MAX\n",
              static_cast<unsigned long long>(cases), static_cast<unsigned long long>(full_before),
              static_cast<unsigned long long>(full_after), static_cast<unsigned long long>(past_pi),
              static_cast<unsigned long long>(subnormal), static_cast<unsigned long long>(negative),
              static_cast<unsigned long long>(huge));
  EXPECT_GT(past_pi, cases / 20);
  EXPECT_GT(subnormal, cases / 100);
  EXPECT_GT(huge, cases / 100);
  EXPECT_GT(negative, cases / 100);
}

TEST(PackedCurrentCells, KnownRoundings) {
  const FpEnvironmentGuard guard;
  // 0.1 is between the floats 0.099999994039535522 and 0.10000000149011612.
  EXPECT_EQ(float_at_or_below(guard, 0.1), 0.099999994f);
  EXPECT_EQ(float_at_or_above(guard, 0.1), 0.1f);
  EXPECT_EQ(static_cast<double>(float_at_or_above(guard, 0.1)), 0.10000000149011612);
  // Exact floats are kept; signed zeros too.
  EXPECT_EQ(float_at_or_below(guard, 0.375), 0.375f);
  EXPECT_EQ(float_at_or_above(guard, -3.0), -3.0f);
  EXPECT_TRUE(std::signbit(float_at_or_below(guard, -0.0)));
  // pi: the float below is 3.1415925, the one above 3.1415927 (both enclose the double pi).
  EXPECT_LT(static_cast<double>(float_at_or_below(guard, std::numbers::pi)), std::numbers::pi);
  EXPECT_GT(static_cast<double>(float_at_or_above(guard, std::numbers::pi)), std::numbers::pi);
  // The smallest positive double: below it 0, above it the smallest float subnormal 2^-149.
  EXPECT_EQ(float_at_or_below(guard, 0x1p-1074), 0.0f);
  EXPECT_EQ(float_at_or_above(guard, 0x1p-1074), 0x1p-149f);
  EXPECT_EQ(float_at_or_below(guard, -0x1p-1074), -0x1p-149f);
  // Beyond the float range: FLT_MAX on the inside, infinity on the outside.
  EXPECT_EQ(float_at_or_below(guard, DBL_MAX), FLT_MAX);
  EXPECT_EQ(float_at_or_above(guard, DBL_MAX), kInfF);
  EXPECT_EQ(float_at_or_above(guard, -DBL_MAX), -FLT_MAX);
  EXPECT_EQ(float_at_or_below(guard, kInf), kInfF);
  EXPECT_TRUE(std::isnan(float_at_or_below(guard, std::nan(""))));
  EXPECT_TRUE(std::isnan(float_at_or_above(guard, std::nan(""))));
}

// Decoding builds the double from the float's bits: equal to the hardware conversion in the default
// environment for every class of float (zeros, subnormals, normals, infinities, NaN payloads), and
// unchanged by a caller's DAZ, which makes the hardware read a subnormal float as zero.
TEST(PackedCurrentCells, DecodingIsExactForEveryFloatAndEveryEnvironment) {
  const FpEnvironmentGuard fixture_guard;
  RandomStream rs(testing::test_seed("PackedCurrentCells.DecodingIsExact"));
  const std::uint64_t cases = testing::scaled_cases(200000);
  std::vector<float> floats = {0.0f, -0.0f, 0x1p-149f, -0x1p-149f, 0x1.fffffcp-127f, FLT_MIN, FLT_MAX, -FLT_MAX,
                               kInfF, -kInfF};
  for (std::uint64_t n = 0; n < cases; ++n) {
    auto bits = static_cast<std::uint32_t>(rs.next_u64());
    if (n % 4 == 0) bits &= 0x807fffffu;  // a subnormal (or zero) of either sign
    floats.push_back(std::bit_cast<float>(bits));
  }
  std::vector<double> reference(floats.size());
  std::size_t subnormal = 0, nan = 0;
  for (std::size_t n = 0; n < floats.size(); ++n) {
    reference[n] = static_cast<double>(floats[n]);  // the hardware, in the default environment
    subnormal += std::fpclassify(floats[n]) == FP_SUBNORMAL ? 1 : 0;
    nan += std::isnan(floats[n]) ? 1 : 0;
  }
  auto same = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  for (std::size_t n = 0; n < floats.size(); ++n) {
    if (std::isnan(floats[n])) {
      ASSERT_TRUE(std::isnan(exact_double(floats[n]))) << n;
      continue;  // the quiet bit of a signalling NaN may differ from the hardware's
    }
    ASSERT_TRUE(same(exact_double(floats[n]), reference[n])) << std::hexfloat << floats[n];
  }
  std::vector<double> under_daz(floats.size());
#if AUVPLAN_TEST_X86
  const unsigned int saved = _mm_getcsr();
  _mm_setcsr(saved | (1u << 6) | (1u << 15));
#endif
  for (std::size_t n = 0; n < floats.size(); ++n) under_daz[n] = exact_double(floats[n]);
#if AUVPLAN_TEST_X86
  _mm_setcsr(saved);
#endif
  std::size_t differing = 0;
  for (std::size_t n = 0; n < floats.size(); ++n) differing += std::isnan(floats[n]) || same(under_daz[n], reference[n]) ? 0 : 1;
  EXPECT_EQ(differing, 0u);
  std::printf("[ decode   ] %zu floats (%zu subnormal, %zu NaN) decoded exactly, also under DAZ\n", floats.size(),
              subnormal, nan);
  EXPECT_GT(subnormal, floats.size() / 5);
}

// A valid cell with a NaN bound stays NaN (validity lives in its own bit), so the evaluator's
// set-up still rejects it naming the cell; an invalid cell may hold anything.
TEST(PackedCurrentCells, NaNBoundsAreKeptAndRejectedByTheCurrentModel) {
  const FpEnvironmentGuard fixture_guard;
  CurrentGrid g;
  g.x_edges_m = {0.0, 1.0, 2.0};
  g.y_edges_m = {0.0, 1.0};
  g.z_edges_m = {-1.0, 0.0};
  g.times_s = {0.0};
  g.cells.push_back({0.1, 0.0, Interval(0.0, 0.2), Interval(-0.5, 0.5), true});
  g.cells.push_back({0.0, 0.0, Interval(std::nan(""), std::nan("")), Interval(0.0, 0.0), false});
  ASSERT_TRUE(CurrentModel::create(g)) << "an invalid cell's NaN does not matter";
  for (int field = 0; field < 3; ++field) {
    CurrentCell bad{0.1, 0.0, Interval(0.0, 0.2), Interval(-0.5, 0.5), true};
    if (field == 0) bad.speed_mps = Interval(std::nan(""), 0.2);
    if (field == 1) bad.speed_mps = Interval(0.0, std::nan(""));
    if (field == 2) bad.direction_rad = Interval(std::nan(""), 0.5);
    g.cells.set(1, bad);
    const CurrentCell stored = g.cells[1];
    EXPECT_TRUE(stored.valid);
    EXPECT_TRUE(std::isnan(stored.speed_mps.lo()) || std::isnan(stored.speed_mps.hi()) ||
                std::isnan(stored.direction_rad.lo()));
    auto model = CurrentModel::create(g);
    ASSERT_FALSE(model) << field;
    EXPECT_EQ(model.error().field, "cells[1]");
  }
}

// The set() overloads without a guard open their own: a caller's directed rounding mode and
// FTZ/DAZ (as a -ffast-math library leaves them) change nothing, and are handed back.
TEST(PackedCurrentCells, CallerRoundingModeAndFlushToZeroDoNotChangeTheStoredCells) {
  const FpEnvironmentGuard fixture_guard;  // the default environment around the hostile one set below
  RandomStream rs(testing::test_seed("PackedCurrentCells.CallerRoundingMode"));
  const std::size_t count = static_cast<std::size_t>(testing::scaled_cases(20000));
  std::vector<CurrentCell> input;
  for (std::size_t n = 0; n < count; ++n) input.push_back(random_cell(rs));
  PackedCurrentCells reference(count);
  for (std::size_t n = 0; n < count; ++n) reference.set(n, input[n]);
  for (const int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
    PackedCurrentCells hostile(count);
#if AUVPLAN_TEST_X86
    const unsigned int saved = _mm_getcsr();
    _mm_setcsr(saved | (1u << 6) | (1u << 15));  // DAZ, FTZ
#endif
    std::fesetround(mode);
    for (std::size_t n = 0; n < count; ++n) hostile.set(n, input[n]);
    const int mode_after = std::fegetround();
    std::fesetround(FE_TONEAREST);
#if AUVPLAN_TEST_X86
    const unsigned int csr_after = _mm_getcsr();
    _mm_setcsr(saved);
    EXPECT_EQ(csr_after & ((1u << 6) | (1u << 15)), (1u << 6) | (1u << 15)) << "FTZ/DAZ handed back";
#endif
    EXPECT_EQ(mode_after, mode);
    for (std::size_t n = 0; n < count; ++n) {
      ASSERT_EQ(std::memcmp(&hostile.packed(n), &reference.packed(n), sizeof(PackedCurrentCells::Packed)), 0)
          << "mode " << mode << " cell " << n;
      ASSERT_EQ(hostile.valid(n), reference.valid(n));
    }
  }
}

// Memory: 24 bytes and one bit per cell, allocated exactly when the grid is sized once (the
// builder's resize), against the 56 bytes of a CurrentCell.
TEST(PackedCurrentCells, TwentyFourBytesAndOneBitPerCell) {
  EXPECT_EQ(PackedCurrentCells::bytes_per_cell, 24u);
  EXPECT_EQ(sizeof(CurrentCell), 56u);
  const std::size_t count = 500 * 500;
  PackedCurrentCells cells;
  cells.resize(count);
  const double per_cell = static_cast<double>(cells.memory_bytes()) / static_cast<double>(count);
  std::printf("[ memory   ] %zu cells: %.4f bytes per cell (CurrentCell: %zu)\n", count, per_cell, sizeof(CurrentCell));
  EXPECT_LE(cells.memory_bytes(), count * 24 + count / 8 + 8);
  EXPECT_GE(cells.memory_bytes(), count * 24 + count / 8);
}

}  // namespace
}  // namespace auvplan
