// The optimiser's decision box (Evaluator::decision_lower_bounds / decision_upper_bounds): every
// free point stays strictly inside the region and the depth limits by Evaluator::kDecisionInsetM,
// so that no candidate's curve touches a limit with a margin of exactly 0; the departure offset
// keeps its whole window.
#include <gtest/gtest.h>

#include <memory>

#include "auvplan/environment/builtin_scenarios.hpp"
#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/evaluation/evaluator.hpp"
#include "auvplan/evaluation/scenario_options.hpp"

namespace auvplan {
namespace {

TEST(DecisionBox, FreePointsStayInsideTheRegionAndDepthLimitsByTheInset) {
  auto sc = builtin_scenario("paper-map1");
  ASSERT_TRUE(sc.has_value());
  sc->depth_min_m = 20.0;  // a shallowest depth below the region's top face
  auto env = build_environment(*sc);
  ASSERT_TRUE(env.has_value()) << env.error().describe();
  const RegionBox r = env->region;
  auto ev = Evaluator::create(std::make_shared<const Environment>(std::move(*env)), evaluator_options_for(*sc));
  ASSERT_TRUE(ev.has_value()) << ev.error().describe();
  const auto lb = ev->decision_lower_bounds();
  const auto ub = ev->decision_upper_bounds();
  ASSERT_EQ(lb.size(), ev->route().decision_size());
  const double inset = Evaluator::kDecisionInsetM;
  for (std::size_t i = 0; i < lb.size(); i += 3) {
    // D-frame coordinates are local minus the region's minimum corner.
    EXPECT_DOUBLE_EQ(lb[i], inset);
    EXPECT_DOUBLE_EQ(ub[i], r.max_x_m - r.min_x_m - inset);
    EXPECT_DOUBLE_EQ(lb[i + 1], inset);
    EXPECT_DOUBLE_EQ(ub[i + 1], r.max_y_m - r.min_y_m - inset);
    const double z_lo = std::max(r.min_z_m, -sc->depth_max_m) + inset;
    const double z_hi = std::min(r.max_z_m, -sc->depth_min_m) - inset;
    EXPECT_NEAR(r.min_z_m + lb[i + 2], z_lo, 1e-9);
    EXPECT_NEAR(r.min_z_m + ub[i + 2], z_hi, 1e-9);
    EXPECT_LT(r.min_z_m + ub[i + 2], -sc->depth_min_m);
  }
}

}  // namespace
}  // namespace auvplan
