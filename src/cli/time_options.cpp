#include "cli/time_options.hpp"

#include "auvplan/environment/utc_time.hpp"

namespace auvplan::cli {

void add_time_options(CLI::App& command, TimeArguments& args, bool allow_window) {
  command
      .add_option("--current-time-mode", args.current_time_mode,
                  "Current model over time for file currents: index (one snapshot), envelope (hull over all "
                  "snapshots), varying (follow the arrival time); default: the scenario's")
      ->check(CLI::IsMember({"index", "envelope", "varying"}));
  command.add_option(
      "--depart", args.depart,
      allow_window ? "Departure (ISO 8601 UTC, e.g. 2024-03-01T06:00:00Z), or the start of the window "
                     "with --depart-latest; default: the scenario's"
                   : "Departure (ISO 8601 UTC); default: the route's in a result.json, else the scenario's");
  if (allow_window) {
    command.add_option("--depart-latest", args.depart_latest,
                       "End of the departure window (ISO 8601 UTC): the planner also chooses the departure");
  }
}

Expected<void> apply_time_options(const TimeArguments& args, Scenario& scenario) {
  if (!args.current_time_mode.empty()) {
    if (scenario.currents.kind != CurrentSourceKind::files) {
      return fail(ErrorCode::invalid_argument,
                  "only file currents have a time axis; this scenario's are built-in", "command line",
                  "--current-time-mode");
    }
    scenario.currents.time_mode = args.current_time_mode == "varying"    ? CurrentTimeMode::varying
                                  : args.current_time_mode == "envelope" ? CurrentTimeMode::envelope
                                                                         : CurrentTimeMode::index;
  }
  if (!args.depart_latest.empty() && args.depart.empty()) {
    return fail(ErrorCode::invalid_argument, "--depart-latest needs --depart (the start of the window)",
                "command line", "--depart-latest");
  }
  if (!args.depart.empty()) {
    auto earliest = parse_utc_time(args.depart, "--depart");
    if (!earliest) return Unexpected(earliest.error());
    scenario.departure = {*earliest, std::nullopt};
    if (!args.depart_latest.empty()) {
      auto latest = parse_utc_time(args.depart_latest, "--depart-latest");
      if (!latest) return Unexpected(latest.error());
      if (*latest < *earliest) {
        return fail(ErrorCode::invalid_argument, "the end of the departure window is before its start",
                    "command line", "--depart-latest");
      }
      scenario.departure.latest_s = *latest;
    }
  }
  return {};
}

}  // namespace auvplan::cli
