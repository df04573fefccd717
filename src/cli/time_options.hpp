// Command-line time options shared by `plan` and `evaluate` (docs/cli.md "Time"): the current
// model's time mode and the departure (ISO 8601 UTC), applied over the scenario's own settings.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "auvplan/environment/scenario.hpp"
#include "auvplan/expected.hpp"

namespace auvplan::cli {

struct TimeArguments {
  std::string current_time_mode;  // empty: the scenario's; else index | envelope | varying
  std::string depart;             // empty: the scenario's; else ISO 8601 UTC (fixed, or window start)
  std::string depart_latest;      // empty: fixed departure; else the end of the departure window
};

void add_time_options(CLI::App& command, TimeArguments& args, bool allow_window);

// Errors name the flag (--depart, --depart-latest, --current-time-mode) and what was expected.
Expected<void> apply_time_options(const TimeArguments& args, Scenario& scenario);

}  // namespace auvplan::cli
