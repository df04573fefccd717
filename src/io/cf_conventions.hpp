// CF conventions as the readers apply them: units of length, speed and time, the role of a
// coordinate variable, packing and missing values. Private to src/io; the rules are listed in
// docs/data.md ("Reading rules").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/expected.hpp"
#include "io/netcdf_file.hpp"

namespace auvplan::io::detail {

std::string to_lower(std::string s);
std::string trim(const std::string& s);

// Metres per unit for a length unit ("m", "meters", "METERS", "cm", "km", "ft", ...), or nullopt.
std::optional<double> metres_per_length_unit(const std::string& units);
// (m/s) per unit for a speed unit ("m s-1", "m/s", "meter second-1", "cm/s", "knots", ...), or nullopt.
std::optional<double> mps_per_speed_unit(const std::string& units);

// CF time "<unit> since <ISO date>" with calendar standard/gregorian/proleptic_gregorian.
struct TimeUnits {
  double seconds_per_unit = 1.0;
  double epoch_offset_s = 0.0;  // the reference date in seconds since 1970-01-01T00:00:00Z
};
Expected<TimeUnits> parse_time_units(const std::string& units, const std::string& calendar,
                                     const std::string& path, const std::string& field);
// Seconds since 1970 for a civil UTC date-time (proleptic Gregorian).
double unix_seconds(long year, unsigned month, unsigned day, int hour, int minute, double second);
// |t| beyond this (about 3.17 million years) is written as a number of seconds, not a date.
inline constexpr double kMaxCalendarSeconds = 1e14;
// The largest |year| accepted in the reference date of time units ("days since 1000000-01-01").
inline constexpr long kMaxReferenceYear = 1000000;
// ISO 8601 "YYYY-MM-DDThh:mm:ssZ" of seconds since 1970 (rounded to the second).
std::string iso8601_utc(double seconds_since_1970);

enum class AxisRole { unknown, longitude, latitude, projection_x, projection_y, vertical, time };
const char* axis_role_name(AxisRole role) noexcept;
// Role of a coordinate variable from axis, standard_name, units, positive and name, with the
// reason (for `auvplan inspect`).
AxisRole classify_coordinate(const NcVariable& var, std::string* reason = nullptr);

// CF packing and missing values of one variable, applied to raw values read as double.
struct ValueDecoder {
  double scale_factor = 1.0;
  double add_offset = 0.0;
  bool packed = false;
  std::vector<double> fill_values;  // _FillValue, missing_value (raw, packed units); NaN allowed
  std::optional<double> valid_min;  // raw units (CF: valid_* are in the packed type)
  std::optional<double> valid_max;
  // NaN for missing / out-of-range raw values, else raw * scale + offset (in double).
  [[nodiscard]] double decode(double raw) const noexcept;
  void decode_in_place(double* values, std::size_t n) const noexcept;
};
ValueDecoder make_decoder(const NcVariable& var);

}  // namespace auvplan::io::detail
