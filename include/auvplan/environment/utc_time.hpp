// UTC times as the project carries them: seconds since 1970-01-01T00:00:00Z internally (as the
// NetCDF readers give them), ISO 8601 text in files and on the command line (docs/scenarios.md
// "Departure time"). Proleptic Gregorian calendar, no leap seconds (as CF "standard" times).
#pragma once

#include <string>
#include <string_view>

#include "auvplan/config.hpp"
#include "auvplan/expected.hpp"

namespace auvplan {

// Parses "YYYY-MM-DDThh:mm[:ss[.fraction]]" followed by "Z" or "+00:00" (UTC only; a date alone,
// "YYYY-MM-DD", means midnight). Years 1000-9999. Errors name `field` and say what was expected.
Expected<double> parse_utc_time(std::string_view text, std::string_view field = "time");

// "YYYY-MM-DDThh:mm:ssZ", with ".fff" (milliseconds) when the time is not a whole second.
std::string format_utc_time(double seconds_since_1970);

}  // namespace auvplan
