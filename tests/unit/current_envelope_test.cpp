// Current boxes and envelopes (include/auvplan/environment/current_envelope.hpp): the paper's box
// at one time, the envelope over times with wrap-around at +-pi, calm cells, missing data, and the
// enclosure of every sample on random fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "auvplan/environment/current_envelope.hpp"
#include "auvplan/random/random_stream.hpp"
#include "support/test_seed.hpp"

namespace {

using namespace auvplan;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One column (1 x 1 grid, 1 level) with the given vectors over time.
GeoCurrentData column(const std::vector<std::pair<double, double>>& vectors) {
  GeoCurrentData d;
  d.grid.nx = 1;
  d.grid.ny = 1;
  d.grid.lon_deg = {0.0};
  d.grid.lat_deg = {0.0};
  d.depth_m = {0.0};
  for (std::size_t t = 0; t < vectors.size(); ++t) {
    d.time_s.push_back(86400.0 * static_cast<double>(t));
    d.east_mps.push_back(vectors[t].first);
    d.north_mps.push_back(vectors[t].second);
  }
  return d;
}

std::pair<double, double> polar(double speed, double direction_deg) {
  return {speed * std::cos(direction_deg * kDeg), speed * std::sin(direction_deg * kDeg)};
}

TEST(CurrentEnvelope, PaperBoxIsSpeedPlusMinusPhiAndDirectionPlusMinusTheta) {
  const auto d = column({polar(0.4, 30.0)});
  CurrentBoxOptions o;
  o.speed_halfwidth_mps = 0.05;
  o.direction_halfwidth_rad = 10.0 * kDeg;
  auto box = current_box_at_time(d, 0, o);
  ASSERT_TRUE(box) << box.error().describe();
  const CurrentCell& c = box->cell(0, 0, 0);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.speed_mps.lo(), 0.35, 1e-15);
  EXPECT_NEAR(c.speed_mps.hi(), 0.45, 1e-15);
  EXPECT_LE(c.speed_mps.lo(), 0.35);  // outward rounded
  EXPECT_NEAR(c.direction_rad.lo(), 20.0 * kDeg, 1e-14);
  EXPECT_NEAR(c.direction_rad.hi(), 40.0 * kDeg, 1e-14);
  EXPECT_DOUBLE_EQ(c.east_mps, d.east_mps[0]);
}

TEST(CurrentEnvelope, PaperBoxClampsTheSpeedAtZeroWhichIsTheMagnitudesDomain) {
  const auto d = column({polar(0.03, 100.0)});
  auto box = current_box_at_time(d, 0);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->cell(0, 0, 0).speed_mps.lo(), 0.0);
  EXPECT_NEAR(box->cell(0, 0, 0).speed_mps.hi(), 0.08, 1e-15);
  // Direction stays the paper's +-theta (0.03 m/s is above the calm threshold).
  EXPECT_NEAR(box->cell(0, 0, 0).direction_rad.lo(), 90.0 * kDeg, 1e-12);
}

TEST(CurrentEnvelope, PaperBoxAcrossPiExtendsPastPi) {
  const auto d = column({polar(0.5, 175.0)});
  auto box = current_box_at_time(d, 0);
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->cell(0, 0, 0).direction_rad.lo(), 165.0 * kDeg, 1e-12);
  EXPECT_NEAR(box->cell(0, 0, 0).direction_rad.hi(), 185.0 * kDeg, 1e-12);
  EXPECT_TRUE(direction_in_interval(-178.0 * kDeg, box->cell(0, 0, 0).direction_rad));
  EXPECT_FALSE(direction_in_interval(-170.0 * kDeg, box->cell(0, 0, 0).direction_rad));
}

TEST(CurrentEnvelope, EnvelopeOverTimesIsTheSpeedRangeAndSmallestArcAcrossTheWrap) {
  // Directions 170, -175 (= 185), 178 and -160 (= 200) degrees: the smallest arc is [170, 200],
  // not the 330-degree arc [-175, 178] a naive min/max would give.
  const auto d = column({polar(0.2, 170.0), polar(0.5, -175.0), polar(0.3, 178.0), polar(0.25, -160.0)});
  auto env = current_envelope_over_times(d);
  ASSERT_TRUE(env) << env.error().describe();
  const CurrentCell& c = env->cell(0, 0, 0);
  ASSERT_TRUE(c.valid);
  EXPECT_NEAR(c.speed_mps.lo(), 0.2, 1e-15);
  EXPECT_NEAR(c.speed_mps.hi(), 0.5, 1e-15);
  EXPECT_NEAR(c.direction_rad.lo(), 170.0 * kDeg, 1e-12);
  EXPECT_NEAR(c.direction_rad.hi(), 200.0 * kDeg, 1e-12);
  // The nominal vector is inside the box (mid speed, mid direction 185 degrees).
  EXPECT_NEAR(std::hypot(c.east_mps, c.north_mps), 0.35, 1e-12);
  EXPECT_NEAR(std::atan2(c.north_mps, c.east_mps), -175.0 * kDeg, 1e-12);
}

TEST(CurrentEnvelope, EnvelopeWideningsAddPhiAndThetaOnBothSides) {
  const auto d = column({polar(0.2, 10.0), polar(0.3, 40.0)});
  CurrentEnvelopeOptions o;
  o.speed_widening_mps = 0.05;
  o.direction_widening_rad = 5.0 * kDeg;
  auto env = current_envelope_over_times(d, o);
  ASSERT_TRUE(env);
  const CurrentCell& c = env->cell(0, 0, 0);
  EXPECT_NEAR(c.speed_mps.lo(), 0.15, 1e-15);
  EXPECT_NEAR(c.speed_mps.hi(), 0.35, 1e-15);
  EXPECT_NEAR(c.direction_rad.lo(), 5.0 * kDeg, 1e-12);
  EXPECT_NEAR(c.direction_rad.hi(), 45.0 * kDeg, 1e-12);
}

TEST(CurrentEnvelope, ACalmTimeMakesTheDirectionTheFullCircle) {
  const auto d = column({polar(0.3, 10.0), polar(0.0005, 40.0), polar(0.3, 20.0)});
  auto env = current_envelope_over_times(d);
  ASSERT_TRUE(env);
  const CurrentCell& c = env->cell(0, 0, 0);
  ASSERT_TRUE(c.valid);
  EXPECT_GE(c.direction_rad.hi() - c.direction_rad.lo(), 2.0 * kPi);
  EXPECT_NEAR(c.speed_mps.lo(), 0.0005, 1e-15);
  // With the calm rule off (threshold 0) the arc is the data's [10, 40] degrees.
  CurrentEnvelopeOptions o;
  o.calm_speed_mps = 0.0;
  auto strict = current_envelope_over_times(d, o);
  ASSERT_TRUE(strict);
  EXPECT_NEAR(strict->cell(0, 0, 0).direction_rad.hi(), 40.0 * kDeg, 1e-12);
}

TEST(CurrentEnvelope, AnArcWiderThanTheCircleBecomesTheFullCircle) {
  const auto d = column({polar(0.3, 0.0), polar(0.3, 120.0), polar(0.3, 240.0)});
  CurrentEnvelopeOptions o;
  o.direction_widening_rad = 61.0 * kDeg;
  auto env = current_envelope_over_times(d, o);
  ASSERT_TRUE(env);
  const Interval dir = env->cell(0, 0, 0).direction_rad;
  EXPECT_LE(dir.lo(), -kPi);
  EXPECT_GE(dir.hi(), kPi);
}

TEST(CurrentEnvelope, AColumnMissingAtAnyTimeIsInvalidAndAnAllNaNColumnToo) {
  GeoCurrentData d = column({polar(0.3, 0.0), {kNaN, kNaN}, polar(0.3, 20.0)});
  auto env = current_envelope_over_times(d);
  ASSERT_TRUE(env);
  EXPECT_FALSE(env->cell(0, 0, 0).valid);
  // Restricted to the first time only, the column is valid.
  CurrentEnvelopeOptions o;
  o.time_count = 1;
  auto first = current_envelope_over_times(d, o);
  ASSERT_TRUE(first);
  EXPECT_TRUE(first->cell(0, 0, 0).valid);
  GeoCurrentData all_nan = column({{kNaN, kNaN}, {kNaN, 0.1}});
  auto none = current_envelope_over_times(all_nan);
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->cell(0, 0, 0).valid);
  auto box = current_box_at_time(all_nan, 1);
  ASSERT_TRUE(box);
  EXPECT_FALSE(box->cell(0, 0, 0).valid);
}

TEST(CurrentEnvelope, BadArgumentsAreErrors) {
  const auto d = column({polar(0.3, 0.0)});
  EXPECT_EQ(current_box_at_time(d, 1).error().code, ErrorCode::invalid_argument);
  CurrentEnvelopeOptions o;
  o.time_count = 2;
  EXPECT_EQ(current_envelope_over_times(d, o).error().code, ErrorCode::invalid_argument);
  GeoCurrentData empty;
  EXPECT_EQ(current_envelope_over_times(empty).error().code, ErrorCode::invalid_data);
}

TEST(CurrentEnvelope, EveryRandomSampleLiesInsideItsEnvelope) {
  const std::uint64_t seed = auvplan::testing::test_seed("CurrentEnvelope.EveryRandomSampleLiesInsideItsEnvelope");
  RandomStream rng(seed);
  const std::uint64_t cases = auvplan::testing::scaled_cases(20000);
  for (std::uint64_t n = 0; n < cases; ++n) {
    const std::size_t nt = 1 + static_cast<std::size_t>(rng.uniform_index(8));
    // Directions clustered around a random centre (often near the +-pi seam) or spread widely.
    const double centre = rng.uniform(-kPi, kPi);
    const double spread = rng.uniform(0.0, 1.0) < 0.5 ? rng.uniform(0.0, 0.5) : rng.uniform(0.0, kPi);
    std::vector<std::pair<double, double>> v;
    for (std::size_t t = 0; t < nt; ++t) {
      const double s = rng.uniform(0.0, 1.5);
      const double a = centre + rng.uniform(-spread, spread);
      v.push_back({s * std::cos(a), s * std::sin(a)});
    }
    const auto d = column(v);
    auto env = current_envelope_over_times(d);
    ASSERT_TRUE(env);
    const CurrentCell& c = env->cell(0, 0, 0);
    ASSERT_TRUE(c.valid);
    EXPECT_LE(c.direction_rad.hi() - c.direction_rad.lo(), 2.0 * kPi + 1e-15);
    EXPECT_GT(c.direction_rad.lo(), -kPi - 1e-15);
    for (const auto& [e, nn] : v) {
      ASSERT_TRUE(c.speed_mps.contains(std::hypot(e, nn))) << "seed " << seed << " case " << n;
      ASSERT_TRUE(direction_in_interval(std::atan2(nn, e), c.direction_rad)) << "seed " << seed << " case " << n;
    }
    // The arc is the smallest: no sample-free gap inside it is larger than the gap it leaves out.
    if (c.direction_rad.hi() - c.direction_rad.lo() < 2.0 * kPi) {
      const double outside = 2.0 * kPi - (c.direction_rad.hi() - c.direction_rad.lo());
      std::vector<double> inside;
      for (const auto& [e, nn] : v) {
        double a = std::atan2(nn, e);
        while (a < c.direction_rad.lo()) a += 2.0 * kPi;
        inside.push_back(a);
      }
      std::sort(inside.begin(), inside.end());
      for (std::size_t k = 0; k + 1 < inside.size(); ++k) EXPECT_LE(inside[k + 1] - inside[k], outside + 1e-12);
    }
  }
}

}  // namespace
