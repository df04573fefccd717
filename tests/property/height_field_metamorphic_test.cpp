// Metamorphic properties of the height-field queries (RapidCheck; it prints its own seed and
// reproduces with RC_PARAMS="reproduce=..."): transformations whose effect on the exact answer is
// known, so the two enclosures must overlap. Complements the exact-oracle tests with checks that
// need no oracle.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cstdint>

#include "auvplan/geometry/height_field.hpp"
#include "support/height_field_oracle.hpp"

namespace auvplan {
namespace {

bool overlap(const Interval& a, const Interval& b) {
  return a.lo() <= b.hi() && b.lo() <= a.hi();
}

struct Case {
  testing::RandomTerrain terrain;
  Segment3 segment;
};

Case make_case(std::uint64_t seed) {
  RandomStream rng(seed);
  testing::RandomTerrain terrain = testing::random_terrain(rng, 16);
  const auto kind = static_cast<testing::SegmentKind>(
      rng.uniform_index(static_cast<std::uint64_t>(testing::SegmentKind::count)));
  const Segment3 segment = testing::random_segment(rng, terrain.field, kind, terrain.exact_nodes);
  return {std::move(terrain), segment};
}

RC_GTEST_PROP(HeightFieldMetamorphic, ReversingTheSegmentKeepsTheMinimum, (std::uint64_t seed)) {
  const Case c = make_case(seed);
  const auto forward = vertical_clearance(c.terrain.field, c.segment);
  const auto backward = vertical_clearance(c.terrain.field, {c.segment.b, c.segment.a});
  RC_ASSERT(forward.has_value());
  RC_ASSERT(backward.has_value());
  RC_ASSERT(overlap(forward->min_clearance_m, backward->min_clearance_m));
}

RC_GTEST_PROP(HeightFieldMetamorphic, LiftingByAnExactHeightShiftsTheMinimum,
              (std::uint64_t seed, std::uint8_t lift)) {
  const Case c = make_case(seed);
  // Elevations here are at most ~5e6 m, so adding an integer up to 255 m to a z that is a double
  // near them is exact only if it lands on representable values: use powers of two of metres.
  const double h = static_cast<double>(1u << (lift % 8));
  Segment3 lifted = c.segment;
  lifted.a.z += h;
  lifted.b.z += h;
  RC_PRE(lifted.a.z - h == c.segment.a.z && lifted.b.z - h == c.segment.b.z);  // the lift was exact
  const auto base = vertical_clearance(c.terrain.field, c.segment);
  const auto up = vertical_clearance(c.terrain.field, lifted);
  RC_ASSERT(base.has_value());
  RC_ASSERT(up.has_value());
  const FpEnvironmentGuard guard;
  RC_ASSERT(overlap(base->min_clearance_m + Interval(h), up->min_clearance_m));
}

RC_GTEST_PROP(HeightFieldMetamorphic, MinimumIsAtMostTheClearanceAtEitherEnd, (std::uint64_t seed)) {
  const Case c = make_case(seed);
  const auto vc = vertical_clearance(c.terrain.field, c.segment);
  RC_ASSERT(vc.has_value());
  const FpEnvironmentGuard guard;
  for (const Vec3& p : {c.segment.a, c.segment.b}) {
    const auto ground = seabed_elevation(guard, c.terrain.field, p.x, p.y);
    RC_ASSERT(ground.has_value());
    RC_ASSERT(vc->min_clearance_m.lo() <= (Interval(p.z) - *ground).hi());
  }
}

RC_GTEST_PROP(HeightFieldMetamorphic, EuclideanDistanceNeverExceedsPositiveVerticalClearance,
              (std::uint64_t seed)) {
  const Case c = make_case(seed);
  const auto vc = vertical_clearance(c.terrain.field, c.segment);
  const auto d = surface_distance(c.terrain.field, c.segment);
  RC_ASSERT(vc.has_value());
  RC_ASSERT(d.has_value());
  if (vc->min_clearance_m.lo() >= 0.0) RC_ASSERT(d->lo() <= vc->min_clearance_m.hi());
}

}  // namespace
}  // namespace auvplan
