// CF units, time and packing rules of src/io/cf_conventions (private to the readers).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/cf_conventions.hpp"

namespace {

using namespace auvplan;
using namespace auvplan::io::detail;

TEST(CfConventions, LengthUnitsInTheSpellingsFilesUse) {
  for (const char* u : {"m", "meters", "METERS", "metre", "Metres", " meter "}) EXPECT_EQ(metres_per_length_unit(u), 1.0) << u;
  EXPECT_EQ(metres_per_length_unit("km"), 1000.0);
  EXPECT_EQ(metres_per_length_unit("cm"), 0.01);
  EXPECT_EQ(metres_per_length_unit("ft"), 0.3048);
  EXPECT_FALSE(metres_per_length_unit("sigma_level"));
  EXPECT_FALSE(metres_per_length_unit("dbar"));
  EXPECT_FALSE(metres_per_length_unit(""));
}

TEST(CfConventions, SpeedUnitsInTheSpellingsFilesUse) {
  for (const char* u : {"m s-1", "m/s", "meter second-1", "meters/second", "m.s-1", "m s^-1", "m s**-1", "ms-1", "m sec-1"})
    EXPECT_EQ(mps_per_speed_unit(u), 1.0) << u;
  EXPECT_EQ(mps_per_speed_unit("cm/s"), 0.01);
  EXPECT_EQ(mps_per_speed_unit("cm s-1"), 0.01);
  EXPECT_NEAR(*mps_per_speed_unit("knots"), 0.514444, 1e-6);
  EXPECT_FALSE(mps_per_speed_unit("m"));
  EXPECT_FALSE(mps_per_speed_unit("furlongs per fortnight"));
  EXPECT_FALSE(mps_per_speed_unit("m s-2"));
}

TEST(CfConventions, TimeUnitsGiveSecondsSince1970) {
  auto t = parse_time_units("hours since 1950-01-01", "gregorian", "f.nc", "time");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->seconds_per_unit, 3600.0);
  EXPECT_EQ(t->epoch_offset_s, -631152000.0);  // 1950-01-01T00:00:00Z (date -u -d 1950-01-01 +%s)
  // Paria: 590004 hours since 1950-01-01 = 2017-04-22T12:00:00Z.
  EXPECT_EQ(iso8601_utc(590004.0 * t->seconds_per_unit + t->epoch_offset_s), "2017-04-22T12:00:00Z");
  auto s = parse_time_units("seconds since 1970-01-01 00:00:00", "", "f.nc", "time");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->epoch_offset_s, 0.0);
  auto d = parse_time_units("days since 2000-01-01T06:30:00Z", "proleptic_gregorian", "f.nc", "time");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->epoch_offset_s, 946684800.0 + 6.5 * 3600.0);
  auto z = parse_time_units("minutes since 2000-1-1 0:0:0 +02:00", "standard", "f.nc", "time");
  ASSERT_TRUE(z);
  EXPECT_EQ(z->seconds_per_unit, 60.0);
  EXPECT_EQ(z->epoch_offset_s, 946684800.0 - 7200.0);
}

TEST(CfConventions, UnsupportedTimeUnitsAndCalendarsAreErrorsNamingTheAttribute) {
  for (const char* u : {"months since 2000-01-01", "years since 2000-01-01", "hours", "hours since yesterday"}) {
    auto t = parse_time_units(u, "", "f.nc", "time");
    ASSERT_FALSE(t) << u;
    EXPECT_EQ(t.error().code, ErrorCode::unsupported_units);
    EXPECT_EQ(t.error().source, "f.nc");
    EXPECT_EQ(t.error().field, "time:units");
  }
  for (const char* c : {"noleap", "365_day", "360_day", "julian", "all_leap"}) {
    auto t = parse_time_units("days since 2000-01-01", c, "f.nc", "time");
    ASSERT_FALSE(t) << c;
    EXPECT_EQ(t.error().field, "time:calendar");
  }
}

// A reference year far outside any calendar (as a fuzzer or a corrupt file writes it) is an error
// naming the attribute, not an overflow of the day count (found by review, not by a crash: the
// sanitizers would flag the signed overflow).
TEST(CfConventions, AbsurdReferenceYearsAreErrorsNamingTheAttribute) {
  for (const char* u : {"days since 99999999999999999999-01-01", "hours since -9223372036854775807-01-01",
                        "seconds since 1000001-01-01", "days since -1000001-12-31"}) {
    auto t = parse_time_units(u, "gregorian", "f.nc", "time");
    ASSERT_FALSE(t.has_value()) << u;
    EXPECT_EQ(t.error().code, ErrorCode::unsupported_units) << u;
    EXPECT_EQ(t.error().field, "time:units") << u;
    EXPECT_NE(t.error().message.find("year"), std::string::npos) << t.error().message;
  }
  // The ends of the accepted range still decode, at 365.2425 days a year (the Gregorian cycle)
  // from 1970 to within two days.
  auto far = parse_time_units("days since 1000000-01-01", "proleptic_gregorian", "f.nc", "time");
  ASSERT_TRUE(far.has_value());
  EXPECT_NEAR(far->epoch_offset_s, (1e6 - 1970.0) * 365.2425 * 86400.0, 2.0 * 86400.0);
  auto early = parse_time_units("days since -1000000-01-01", "proleptic_gregorian", "f.nc", "time");
  ASSERT_TRUE(early.has_value());
  EXPECT_NEAR(early->epoch_offset_s, (-1e6 - 1970.0) * 365.2425 * 86400.0, 2.0 * 86400.0);
}

TEST(CfConventions, CivilDatesRoundTrip) {
  EXPECT_EQ(unix_seconds(2016, 2, 29, 12, 0, 0.0), 1456747200.0);  // date -u -d 2016-02-29T12:00:00Z +%s
  EXPECT_EQ(iso8601_utc(1456747200.0), "2016-02-29T12:00:00Z");
  EXPECT_EQ(iso8601_utc(unix_seconds(1900, 3, 1, 0, 0, 0.0)), "1900-03-01T00:00:00Z");
  EXPECT_EQ(unix_seconds(1969, 12, 31, 23, 59, 59.0), -1.0);
}

// A time decoded from a file can be any double (docs/fuzzing.md N6: 2.99e198 s made the day count's
// conversion to long undefined): beyond about 3 million years it is written as a number.
TEST(CfConventions, TimesBeyondTheCalendarRangeAreWrittenAsNumbers) {
  EXPECT_EQ(iso8601_utc(2.99004e198), "2.99004e+198 s from 1970-01-01T00:00:00Z");
  EXPECT_EQ(iso8601_utc(-1e15), "-1e+15 s from 1970-01-01T00:00:00Z");
  EXPECT_EQ(iso8601_utc(-1e300), "-1e+300 s from 1970-01-01T00:00:00Z");
  // At the limit it is still a date: 1e14 s is 3 170 843 years after 1970.
  EXPECT_EQ(iso8601_utc(kMaxCalendarSeconds).rfind("3170843-", 0), 0u) << iso8601_utc(kMaxCalendarSeconds);
}

TEST(CfConventions, DecoderUnpacksAndMasks) {
  NcVariable v;
  v.type = 3;  // NC_SHORT
  v.attributes = {{"scale_factor", 6, 1, "", {0.5}}, {"add_offset", 6, 1, "", {10.0}},
                  {"_FillValue", 3, 1, "", {-32767}}, {"valid_min", 3, 1, "", {-100}}};
  const ValueDecoder d = make_decoder(v);
  EXPECT_TRUE(d.packed);
  EXPECT_EQ(d.decode(4.0), 12.0);
  EXPECT_TRUE(std::isnan(d.decode(-32767.0)));
  EXPECT_TRUE(std::isnan(d.decode(-101.0)));
  // valid_min given in the unpacked type (that of scale_factor) is converted to packed units.
  NcVariable w = v;
  w.attributes[3] = {"valid_min", 6, 1, "", {0.0}};  // unpacked 0 = packed -20
  const ValueDecoder dw = make_decoder(w);
  EXPECT_TRUE(std::isnan(dw.decode(-21.0)));
  EXPECT_EQ(dw.decode(-20.0), 0.0);
}

}  // namespace
