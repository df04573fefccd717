// Which archived route the planner hands out (docs/cli.md, "Choosing the route").
//
// The paper's rule is the smoothest route of the archive (seed section 2.10). A route handed to a
// user must also be flyable: by default only routes whose certificate over the continuous curve is
// Proven are eligible, and the rule picks among them. The other rules trade the objectives:
// fastest (least worst-case time T+), safest (least worst-case danger H+), and knee (the route of
// the interval front farthest below the line through its two extremes, docs/cli.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"
#include "auvplan/geometry/interval.hpp"

namespace auvplan {

enum class RouteChoice : std::uint8_t { smoothest = 0, fastest = 1, safest = 2, knee = 3 };

std::string_view route_choice_name(RouteChoice rule) noexcept;
// "smoothest" | "fastest" | "safest" | "knee"; otherwise invalid_argument naming `field`.
Expected<RouteChoice> parse_route_choice(std::string_view text, std::string_view field);

// What the rules read of one archived route: the enclosures the user is shown (the continuous
// curve's, when it was certified), the paper's smoothness, and whether the route may be chosen.
struct RouteChoiceCandidate {
  double smoothness = 0.0;
  Interval time_s = Interval(0.0);
  Interval danger = Interval(0.0);
  bool eligible = false;
};

// The index of the route `rule` picks among the eligible candidates, or nothing when none is.
// Deterministic: ties go to the smaller index; NaN objectives rank last.
std::optional<std::size_t> choose_route(RouteChoice rule, std::span<const RouteChoiceCandidate> candidates) noexcept;

}  // namespace auvplan
