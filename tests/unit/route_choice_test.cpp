// The rules that pick the route handed out among the eligible archived routes
// (planning/route_choice.hpp): known answers on small fronts, ties to the smaller index, NaN last,
// and nothing when no route is eligible.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "auvplan/planning/route_choice.hpp"

namespace auvplan {
namespace {

RouteChoiceCandidate route(double smoothness, double t_lo, double t_hi, double h_lo, double h_hi, bool eligible = true) {
  return {smoothness, Interval(t_lo, t_hi), Interval(h_lo, h_hi), eligible};
}

// A convex front: fast and dangerous, slow and safe, and a knee in between.
std::vector<RouteChoiceCandidate> front() {
  return {route(1.7, 100.0, 110.0, 0.8, 0.9),   // fastest
          route(1.5, 130.0, 140.0, 0.1, 0.2),   // the knee: nearly as safe, much faster than the safest
          route(1.6, 200.0, 210.0, 0.0, 0.05),  // safest
          route(1.2, 90.0, 95.0, 0.9, 1.0, false)};  // not eligible, though fastest and smoothest
}

TEST(RouteChoice, EachRulePicksItsRouteAmongTheEligible) {
  const auto c = front();
  EXPECT_EQ(choose_route(RouteChoice::smoothest, c), 1u);
  EXPECT_EQ(choose_route(RouteChoice::fastest, c), 0u);
  EXPECT_EQ(choose_route(RouteChoice::safest, c), 2u);
  EXPECT_EQ(choose_route(RouteChoice::knee, c), 1u);
}

TEST(RouteChoice, NothingEligibleGivesNothing) {
  std::vector<RouteChoiceCandidate> c = front();
  for (auto& r : c) r.eligible = false;
  for (RouteChoice rule : {RouteChoice::smoothest, RouteChoice::fastest, RouteChoice::safest, RouteChoice::knee}) {
    EXPECT_FALSE(choose_route(rule, c).has_value()) << route_choice_name(rule);
  }
  EXPECT_FALSE(choose_route(RouteChoice::knee, std::vector<RouteChoiceCandidate>{}).has_value());
}

TEST(RouteChoice, TiesGoToTheSmallerIndexAndNanRanksLast) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<RouteChoiceCandidate> c = {route(nan, 100, 120, 0.5, 0.6), route(1.0, 100, 120, 0.5, 0.6),
                                         route(1.0, 100, 120, 0.5, 0.6)};
  EXPECT_EQ(choose_route(RouteChoice::smoothest, c), 1u);
  EXPECT_EQ(choose_route(RouteChoice::fastest, c), 0u);  // equal T+ and H+: the first
  // An unbounded worst-case time is never the fastest while a bounded one exists.
  c[1].time_s = Interval(10.0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(choose_route(RouteChoice::fastest, c), 0u);
}

TEST(RouteChoice, KneeOfTwoRoutesIsTheOneNearerTheIdealPoint) {
  const std::vector<RouteChoiceCandidate> c = {route(1.0, 100, 100, 0.9, 0.9), route(1.0, 200, 200, 0.0, 0.0)};
  const auto k = choose_route(RouteChoice::knee, c);
  ASSERT_TRUE(k.has_value());
  EXPECT_LT(*k, 2u);
}

TEST(RouteChoice, NamesParseBackAndOthersAreErrorsNamingTheField) {
  for (RouteChoice rule : {RouteChoice::smoothest, RouteChoice::fastest, RouteChoice::safest, RouteChoice::knee}) {
    auto parsed = parse_route_choice(route_choice_name(rule), "--choose");
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, rule);
  }
  auto bad = parse_route_choice("quickest", "--choose");
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error().field, "--choose");
  EXPECT_EQ(bad.error().code, ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace auvplan
