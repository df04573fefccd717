#pragma once

#include <string>

#include "auvplan/planning/planner.hpp"

namespace auvplan::cli {
// The end-of-run table: one row per archived route (length, time interval in 10^3 s, danger
// interval, smoothness, feasibility), the chosen one marked with '*'.
std::string summary_table(const PlanResult& plan);
}  // namespace auvplan::cli
