#include "io/cf_conventions.hpp"

#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <utility>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan::io::detail {

std::string to_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

namespace {

// Lower case, whitespace collapsed to single blanks, '.' and '*' between factors read as blanks,
// "^-1" and "**-1" read as "-1".
std::string normalise_units(const std::string& units) {
  std::string s = to_lower(trim(units));
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == '^') continue;
    if (c == '*') {
      if (i + 1 < s.size() && s[i + 1] == '*') ++i;
      if (i + 1 < s.size() && s[i + 1] == '-') continue;  // "m s**-1"
      c = ' ';
    }
    if (c == '.' && !(i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) c = ' ';
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!out.empty() && out.back() != ' ') out += ' ';
      continue;
    }
    out += c;
  }
  if (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::optional<double> length_word(const std::string& w) {
  static const std::array<std::pair<std::string_view, double>, 17> table{{
      {"m", 1.0}, {"meter", 1.0}, {"meters", 1.0}, {"metre", 1.0}, {"metres", 1.0},
      {"cm", 0.01}, {"centimeter", 0.01}, {"centimeters", 0.01}, {"centimetre", 0.01}, {"centimetres", 0.01},
      {"mm", 0.001}, {"km", 1000.0}, {"kilometer", 1000.0}, {"kilometers", 1000.0},
      {"ft", 0.3048}, {"feet", 0.3048}, {"fathoms", 1.8288},
  }};
  for (const auto& [name, factor] : table) {
    if (w == name) return factor;
  }
  if (w == "kilometre" || w == "kilometres") return 1000.0;
  if (w == "foot") return 0.3048;
  if (w == "fathom") return 1.8288;
  return std::nullopt;
}

bool is_second_word(const std::string& w) {
  return w == "s" || w == "sec" || w == "second" || w == "seconds" || w == "secs";
}

}  // namespace

std::optional<double> metres_per_length_unit(const std::string& units) {
  return length_word(normalise_units(units));
}

std::optional<double> mps_per_speed_unit(const std::string& units) {
  const std::string s = normalise_units(units);
  if (s == "knots" || s == "knot" || s == "kt" || s == "kn") return 1852.0 / 3600.0;
  // "<length>/<second>", "<length> <second>-1", "<length><second>-1" (ms-1, cms-1).
  const std::size_t slash = s.find('/');
  if (slash != std::string::npos) {
    const auto len = length_word(trim(s.substr(0, slash)));
    if (len && is_second_word(trim(s.substr(slash + 1)))) return len;
    return std::nullopt;
  }
  if (s.size() > 2 && s.compare(s.size() - 2, 2, "-1") == 0) {
    std::string body = trim(s.substr(0, s.size() - 2));
    const std::size_t blank = body.rfind(' ');
    if (blank != std::string::npos) {
      const auto len = length_word(body.substr(0, blank));
      if (len && is_second_word(body.substr(blank + 1))) return len;
      return std::nullopt;
    }
    if (body == "ms") return 1.0;
    if (body == "cms") return 0.01;
    if (body == "mms") return 0.001;
  }
  return std::nullopt;
}

double unix_seconds(long year, unsigned month, unsigned day, int hour, int minute, double second) {
  // Days from 1970-01-01 in the proleptic Gregorian calendar, by counting from 1 March so that the
  // leap day is the last day of the counted year (era = 400-year cycle of 146097 days).
  const long y = static_cast<long>(month) <= 2 ? year - 1 : year;
  const long era = (y >= 0 ? y : y - 399) / 400;
  const long yoe = y - era * 400;                                        // [0, 399]
  const long m = static_cast<long>(month);
  const long doy = (153 * (m > 2 ? m - 3 : m + 9) + 2) / 5 + static_cast<long>(day) - 1;  // [0, 365]
  const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;               // [0, 146096]
  const long days = era * 146097 + doe - 719468;
  return static_cast<double>(days) * 86400.0 + hour * 3600.0 + minute * 60.0 + second;
}

std::string iso8601_utc(double seconds_since_1970) {
  const FpEnvironmentGuard guard;  // the division by 86400 and printf's rounding: the caller's mode must not matter
  if (!std::isfinite(seconds_since_1970)) return "invalid";
  // A time decoded from a file can be any double; beyond about 3 million years the day count
  // below would overflow its conversion to long (undefined behaviour; found by
  // fuzz/netcdf_reader_fuzz.cpp, docs/fuzzing.md N6), so such a time is written as a number.
  if (std::fabs(seconds_since_1970) > kMaxCalendarSeconds) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6g s from 1970-01-01T00:00:00Z", seconds_since_1970);
    return text;
  }
  const double rounded = std::floor(seconds_since_1970 + 0.5);
  long days = static_cast<long>(std::floor(rounded / 86400.0));
  long secs = static_cast<long>(rounded - static_cast<double>(days) * 86400.0);
  // Inverse of unix_seconds' day count.
  days += 719468;
  const long era = (days >= 0 ? days : days - 146096) / 146097;
  const long doe = days - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy + 2) / 153;
  const long d = doy - (153 * mp + 2) / 5 + 1;
  const long m = mp < 10 ? mp + 3 : mp - 9;
  const long y = yoe + era * 400 + (m <= 2 ? 1 : 0);
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%04ld-%02ld-%02ldT%02ld:%02ld:%02ldZ", y, m, d, secs / 3600, (secs / 60) % 60,
                secs % 60);
  return buffer;
}

Expected<TimeUnits> parse_time_units(const std::string& units, const std::string& calendar,
                                     const std::string& path, const std::string& field) {
  const std::string cal = to_lower(trim(calendar));
  if (!cal.empty() && cal != "standard" && cal != "gregorian" && cal != "proleptic_gregorian") {
    return fail(ErrorCode::unsupported_units,
                "calendar '" + calendar + "' is not supported (expected standard, gregorian or proleptic_gregorian)",
                path, field + ":calendar");
  }
  const std::string s = to_lower(trim(units));
  const std::size_t since = s.find(" since ");
  if (since == std::string::npos) {
    return fail(ErrorCode::unsupported_units,
                "time units '" + units + "' are not of the form '<seconds|minutes|hours|days> since <ISO date>'",
                path, field + ":units");
  }
  const std::string unit = trim(s.substr(0, since));
  TimeUnits out;
  if (unit == "seconds" || unit == "second" || unit == "s" || unit == "sec" || unit == "secs") {
    out.seconds_per_unit = 1.0;
  } else if (unit == "minutes" || unit == "minute" || unit == "min" || unit == "mins") {
    out.seconds_per_unit = 60.0;
  } else if (unit == "hours" || unit == "hour" || unit == "h" || unit == "hr" || unit == "hrs") {
    out.seconds_per_unit = 3600.0;
  } else if (unit == "days" || unit == "day" || unit == "d") {
    out.seconds_per_unit = 86400.0;
  } else {
    // Months and years have no fixed length in CF/UDUNITS: refuse rather than guess.
    return fail(ErrorCode::unsupported_units,
                "time unit '" + unit + "' is not supported (expected seconds, minutes, hours or days since a date)",
                path, field + ":units");
  }
  std::string date = trim(s.substr(since + 7));
  long year = 0;
  unsigned month = 0, day = 0;
  int hour = 0, minute = 0;
  double second = 0.0;
  int consumed = 0;
  if (std::sscanf(date.c_str(), "%ld-%u-%u%n", &year, &month, &day, &consumed) < 3 || month < 1 || month > 12 ||
      day < 1 || day > 31) {
    return fail(ErrorCode::unsupported_units, "time reference date '" + date + "' is not an ISO date YYYY-MM-DD",
                path, field + ":units");
  }
  // A year this far out would overflow the day count of unix_seconds (signed overflow: undefined
  // behaviour) long before it is a useful reference; 10^6 years keeps every offset the file's
  // doubles can express (about 3e13 s) inside the calendar range of iso8601_utc (1e14 s).
  if (year < -kMaxReferenceYear || year > kMaxReferenceYear) {
    return fail(ErrorCode::unsupported_units,
                "time reference year " + std::to_string(year) + " is outside -" + std::to_string(kMaxReferenceYear) +
                    ".." + std::to_string(kMaxReferenceYear),
                path, field + ":units");
  }
  std::string rest = date.substr(static_cast<std::size_t>(consumed));
  if (!rest.empty() && (rest[0] == 't' || rest[0] == ' ')) rest = trim(rest.substr(1));
  double tz_hours = 0.0;
  if (!rest.empty()) {
    int used = 0;
    if (std::sscanf(rest.c_str(), "%d:%d%n", &hour, &minute, &used) >= 2) {
      rest = rest.substr(static_cast<std::size_t>(used));
      if (!rest.empty() && rest[0] == ':') {
        char* end = nullptr;
        second = std::strtod(rest.c_str() + 1, &end);
        rest = end;
      }
    } else if (std::sscanf(rest.c_str(), "%d%n", &hour, &used) >= 1) {
      rest = rest.substr(static_cast<std::size_t>(used));
    }
    rest = trim(rest);
    if (!rest.empty()) {
      if (rest == "z" || rest == "utc" || rest == "gmt") {
        tz_hours = 0.0;
      } else if (rest[0] == '+' || rest[0] == '-') {
        int tzh = 0, tzm = 0;
        const int got = std::sscanf(rest.c_str() + 1, "%d:%d", &tzh, &tzm);
        if (got < 1) {
          return fail(ErrorCode::unsupported_units, "time zone '" + rest + "' in time units is not understood", path,
                      field + ":units");
        }
        tz_hours = (rest[0] == '-' ? -1.0 : 1.0) * (tzh + tzm / 60.0);
      } else {
        return fail(ErrorCode::unsupported_units, "trailing text '" + rest + "' in time units is not understood",
                    path, field + ":units");
      }
    }
  }
  if (hour < 0 || hour > 24 || minute < 0 || minute > 59 || !(second >= 0.0 && second < 61.0)) {
    return fail(ErrorCode::unsupported_units, "time of day in the reference date '" + date + "' is out of range",
                path, field + ":units");
  }
  out.epoch_offset_s = unix_seconds(year, month, day, hour, minute, second) - tz_hours * 3600.0;
  return out;
}

const char* axis_role_name(AxisRole role) noexcept {
  switch (role) {
    case AxisRole::longitude: return "longitude";
    case AxisRole::latitude: return "latitude";
    case AxisRole::projection_x: return "projection x";
    case AxisRole::projection_y: return "projection y";
    case AxisRole::vertical: return "vertical";
    case AxisRole::time: return "time";
    case AxisRole::unknown: break;
  }
  return "unknown";
}

AxisRole classify_coordinate(const NcVariable& var, std::string* reason) {
  auto said = [&](AxisRole role, const std::string& why) {
    if (reason != nullptr) *reason = why;
    return role;
  };
  const std::string sn = to_lower(var.text("standard_name"));
  const std::string axis = to_lower(trim(var.text("axis")));
  const std::string units = to_lower(trim(var.text("units")));
  const std::string name = to_lower(var.name);
  const bool has_positive = var.attribute("positive") != nullptr;
  // standard_name first (the most specific), then units, then axis, then the name.
  if (sn == "longitude" || sn == "grid_longitude") return said(AxisRole::longitude, "standard_name = " + sn);
  if (sn == "latitude" || sn == "grid_latitude") return said(AxisRole::latitude, "standard_name = " + sn);
  if (sn == "projection_x_coordinate") return said(AxisRole::projection_x, "standard_name = " + sn);
  if (sn == "projection_y_coordinate") return said(AxisRole::projection_y, "standard_name = " + sn);
  if (sn == "time") return said(AxisRole::time, "standard_name = time");
  if (sn == "depth" || sn == "height" || sn == "altitude" || sn == "height_above_mean_sea_level" ||
      sn == "depth_below_sea_surface")
    return said(AxisRole::vertical, "standard_name = " + sn);
  if (units.find(" since ") != std::string::npos) return said(AxisRole::time, "units '" + units + "' are a time");
  if (units == "degrees_east" || units == "degree_east" || units == "degrees_e" || units == "degree_e" ||
      units == "degreese" || units == "degreee")
    return said(AxisRole::longitude, "units = " + units);
  if (units == "degrees_north" || units == "degree_north" || units == "degrees_n" || units == "degree_n" ||
      units == "degreesn" || units == "degreen")
    return said(AxisRole::latitude, "units = " + units);
  if (axis == "t") return said(AxisRole::time, "axis = T");
  if (axis == "z" || has_positive) return said(AxisRole::vertical, axis == "z" ? "axis = Z" : "has a 'positive' attribute");
  const bool lengthy = metres_per_length_unit(units).has_value();
  if (axis == "x") return said(lengthy ? AxisRole::projection_x : AxisRole::longitude, "axis = X");
  if (axis == "y") return said(lengthy ? AxisRole::projection_y : AxisRole::latitude, "axis = Y");
  if (name == "lon" || name == "longitude" || name == "nav_lon" || name == "long")
    return said(AxisRole::longitude, "name '" + var.name + "'");
  if (name == "lat" || name == "latitude" || name == "nav_lat") return said(AxisRole::latitude, "name '" + var.name + "'");
  if (name == "time" || name == "t") return said(AxisRole::time, "name '" + var.name + "'");
  if (name == "depth" || name == "deptht" || name == "depthu" || name == "depthv" || name == "lev" ||
      name == "level" || name == "zlev" || name == "z" || name == "altitude")
    return said(AxisRole::vertical, "name '" + var.name + "'");
  return said(AxisRole::unknown, "no axis, standard_name, units or name identifies it");
}

double ValueDecoder::decode(double raw) const noexcept {
  if (std::isnan(raw)) return raw;
  for (double f : fill_values) {
    if (raw == f) return std::numeric_limits<double>::quiet_NaN();
  }
  if ((valid_min && raw < *valid_min) || (valid_max && raw > *valid_max)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return packed ? raw * scale_factor + add_offset : raw;
}

void ValueDecoder::decode_in_place(double* values, std::size_t n) const noexcept {
  if (fill_values.size() > 2) {
    for (std::size_t i = 0; i < n; ++i) values[i] = decode(values[i]);
    return;
  }
  // The same rule as decode(), branch-free so that the loop vectorises: NaN never compares equal,
  // so an absent fill slot is NaN, and a NaN raw value fails the range test.
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double f0 = fill_values.empty() ? nan : fill_values[0];
  const double f1 = fill_values.size() < 2 ? nan : fill_values[1];
  const double lo = valid_min.value_or(-inf), hi = valid_max.value_or(inf);
  const double scale = packed ? scale_factor : 1.0, offset = packed ? add_offset : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = values[i];
    const bool missing = (r == f0) | (r == f1) | !(r >= lo) | !(r <= hi);
    const double unpacked = packed ? r * scale + offset : r;
    values[i] = missing ? nan : unpacked;
  }
}

namespace {
// The netCDF default fill value of a type, which CF treats as missing when no _FillValue is given.
std::optional<double> default_fill(int type) {
  switch (type) {
    case NC_SHORT: return static_cast<double>(NC_FILL_SHORT);
    case NC_INT: return static_cast<double>(NC_FILL_INT);
    case NC_FLOAT: return static_cast<double>(NC_FILL_FLOAT);
    case NC_DOUBLE: return NC_FILL_DOUBLE;
    case NC_USHORT: return static_cast<double>(NC_FILL_USHORT);
    case NC_UINT: return static_cast<double>(NC_FILL_UINT);
    case NC_INT64: return static_cast<double>(NC_FILL_INT64);
    case NC_UINT64: return static_cast<double>(NC_FILL_UINT64);
    default: return std::nullopt;  // bytes: no default fill (NUG)
  }
}
}  // namespace

ValueDecoder make_decoder(const NcVariable& var) {
  ValueDecoder d;
  const auto scale = var.number("scale_factor");
  const auto offset = var.number("add_offset");
  if (scale || offset) {
    d.packed = true;
    d.scale_factor = scale.value_or(1.0);
    d.add_offset = offset.value_or(0.0);
  }
  const NcAttribute* fill = var.attribute("_FillValue");
  if (fill != nullptr && !fill->numbers.empty()) {
    d.fill_values.push_back(fill->numbers.front());
  } else if (const auto def = default_fill(var.type)) {
    d.fill_values.push_back(*def);
  }
  if (const NcAttribute* missing = var.attribute("missing_value")) {
    for (double m : missing->numbers) d.fill_values.push_back(m);
  }
  // CF: valid_* are in the packed (stored) type; an attribute of the type of scale_factor instead
  // of the variable's type is in unpacked units and is converted back to raw units here.
  const NcAttribute* scale_att = var.attribute("scale_factor");
  auto to_raw = [&](const NcAttribute& a, double v) {
    const bool unpacked_units = d.packed && scale_att != nullptr && a.type == scale_att->type && a.type != var.type;
    return unpacked_units && d.scale_factor != 0.0 ? (v - d.add_offset) / d.scale_factor : v;
  };
  if (const NcAttribute* range = var.attribute("valid_range"); range != nullptr && range->numbers.size() == 2) {
    d.valid_min = to_raw(*range, range->numbers[0]);
    d.valid_max = to_raw(*range, range->numbers[1]);
  } else {
    if (const NcAttribute* vmin = var.attribute("valid_min"); vmin != nullptr && !vmin->numbers.empty())
      d.valid_min = to_raw(*vmin, vmin->numbers[0]);
    if (const NcAttribute* vmax = var.attribute("valid_max"); vmax != nullptr && !vmax->numbers.empty())
      d.valid_max = to_raw(*vmax, vmax->numbers[0]);
  }
  if (d.valid_min && d.valid_max && *d.valid_min > *d.valid_max) std::swap(*d.valid_min, *d.valid_max);
  return d;
}

}  // namespace auvplan::io::detail
