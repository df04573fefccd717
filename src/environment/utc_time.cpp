// ISO 8601 UTC <-> seconds since 1970 (utc_time.hpp).
#include "auvplan/environment/utc_time.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "auvplan/geometry/fp_environment.hpp"

namespace auvplan {

namespace {

bool leap_year(std::int64_t y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int days_in_month(std::int64_t y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap_year(y) ? 29 : kDays[m - 1];
}

// Days from 1970-01-01 to y-m-d: whole years, then whole months of year y, then the day.
std::int64_t days_since_epoch(std::int64_t y, int m, int d) {
  std::int64_t days = 0;
  for (std::int64_t year = 1970; year < y; ++year) days += leap_year(year) ? 366 : 365;
  for (std::int64_t year = y; year < 1970; ++year) days -= leap_year(year) ? 366 : 365;
  for (int month = 1; month < m; ++month) days += days_in_month(y, month);
  return days + d - 1;
}

// Reads exactly `width` digits at text[pos]; false if any is not a digit.
bool digits(std::string_view text, std::size_t pos, std::size_t width, int& value) {
  if (pos + width > text.size()) return false;
  value = 0;
  for (std::size_t i = pos; i < pos + width; ++i) {
    if (text[i] < '0' || text[i] > '9') return false;
    value = value * 10 + (text[i] - '0');
  }
  return true;
}

}  // namespace

Expected<double> parse_utc_time(std::string_view text, std::string_view field) {
  const FpEnvironmentGuard guard;
  auto bad = [&](const char* why) {
    // append, not operator+ (GCC 12 -Wrestrict false positive at -O3).
    std::string message("'");
    message.append(text)
        .append("' is not an ISO 8601 UTC time (expected YYYY-MM-DDThh:mm[:ss]Z): ")
        .append(why);
    return fail(ErrorCode::invalid_argument, message, "time", std::string(field));
  };
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!digits(text, 0, 4, year) || text.size() < 10 || text[4] != '-' || !digits(text, 5, 2, month) ||
      text[7] != '-' || !digits(text, 8, 2, day)) {
    return bad("the date must be YYYY-MM-DD");
  }
  if (year < 1000 || month < 1 || month > 12 || day < 1 || day > days_in_month(year, month)) {
    return bad("no such date");
  }
  std::size_t pos = 10;
  double fraction = 0.0;
  if (pos < text.size()) {
    if (text[pos] != 'T' && text[pos] != 't') return bad("the date must be followed by 'T' and the time");
    if (!digits(text, pos + 1, 2, hour) || pos + 3 >= text.size() || text[pos + 3] != ':' ||
        !digits(text, pos + 4, 2, minute)) {
      return bad("the time must be hh:mm[:ss]");
    }
    pos += 6;
    if (pos < text.size() && text[pos] == ':') {
      if (!digits(text, pos + 1, 2, second)) return bad("seconds must be two digits");
      pos += 3;
      if (pos < text.size() && (text[pos] == '.' || text[pos] == ',')) {
        double scale = 0.1;
        std::size_t n = pos + 1;
        for (; n < text.size() && text[n] >= '0' && text[n] <= '9'; ++n, scale *= 0.1)
          fraction += (text[n] - '0') * scale;
        if (n == pos + 1) return bad("a decimal point must be followed by digits");
        pos = n;
      }
    }
    if (hour > 23 || minute > 59 || second > 59) return bad("hour, minute or second out of range");
    const std::string_view zone = text.substr(pos);
    if (zone != "Z" && zone != "z" && zone != "+00:00" && zone != "+0000") {
      return bad(zone.empty() ? "the zone is missing (write Z for UTC)"
                              : "only UTC (Z or +00:00) is accepted");
    }
  }
  const std::int64_t days = days_since_epoch(year, month, day);
  return static_cast<double>(days * 86400 + hour * 3600 + minute * 60 + second) + fraction;
}

std::string format_utc_time(double seconds_since_1970) {
  const FpEnvironmentGuard guard;
  if (!std::isfinite(seconds_since_1970)) return "invalid";
  // Beyond about 3 million years the conversion to int64 below is undefined behaviour and the year
  // loops take as many steps as years (a time read from a file can be any double, docs/fuzzing.md
  // N6): such a time is written as a number of seconds.
  if (std::fabs(seconds_since_1970) > 1e14) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6g s from 1970-01-01T00:00:00Z", seconds_since_1970);
    return text;
  }
  const double whole = std::floor(seconds_since_1970);
  const auto millis = static_cast<int>(std::lround((seconds_since_1970 - whole) * 1000.0));
  std::int64_t total = static_cast<std::int64_t>(whole) + (millis == 1000 ? 1 : 0);
  const int ms = millis == 1000 ? 0 : millis;
  std::int64_t days = total >= 0 ? total / 86400 : -((-total + 86399) / 86400);
  std::int64_t rest = total - days * 86400;
  std::int64_t year = 1970;
  while (days < 0) days += leap_year(--year) ? 366 : 365;
  while (days >= (leap_year(year) ? 366 : 365)) days -= leap_year(year++) ? 366 : 365;
  int month = 1;
  while (days >= days_in_month(year, month)) days -= days_in_month(year, month++);
  char buffer[128];
  const int h = static_cast<int>(rest / 3600), mi = static_cast<int>(rest % 3600 / 60),
            s = static_cast<int>(rest % 60);
  if (ms == 0) {
    std::snprintf(buffer, sizeof buffer, "%04lld-%02d-%02dT%02d:%02d:%02dZ", static_cast<long long>(year),
                  month, static_cast<int>(days) + 1, h, mi, s);
  } else {
    std::snprintf(buffer, sizeof buffer, "%04lld-%02d-%02dT%02d:%02d:%02d.%03dZ",
                  static_cast<long long>(year), month, static_cast<int>(days) + 1, h, mi, s, ms);
  }
  return buffer;
}

}  // namespace auvplan
