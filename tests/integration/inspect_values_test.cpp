// `auvplan inspect` says what the values are, not only the layout: per data variable the range of
// valid values (fill, missing_value and out-of-range values left out, packing undone) and the share
// of missing values per depth level; the span of each time axis in UTC; for a bathymetry the
// elevation range and the land share; and the same for a MEDSLIK-II dtm.bath. Synthetic files with
// known answers, and the shared Elba files against counts made independently with ncdump.
// g++ 12 reports a false -Wrestrict inside inlined std::string concatenation (GCC bug 105329), as
// in cli_end_to_end_test.cpp; only that diagnostic is silenced, for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "auvplan/io/bathymetry_value_summary.hpp"
#include "auvplan/io/netcdf_file_summary.hpp"
#include "support/synthetic_netcdf.hpp"

namespace {

using namespace auvplan;
using auvplan::testing::ScratchDir;
using auvplan::testing::SyntheticAttribute;
using auvplan::testing::SyntheticFile;

SyntheticAttribute text(const std::string& name, const std::string& value) { return {name, value, NC_CHAR, {}}; }
SyntheticAttribute number(const std::string& name, int type, double value) { return {name, "", type, {value}}; }

const NetcdfVariableSummary* variable(const NetcdfFileSummary& s, const std::string& name) {
  for (const auto& v : s.variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

struct CliRun {
  int exit_code = -1;
  std::string out;
};

CliRun inspect(const std::string& path, const ScratchDir& dir) {
  const std::string out = dir.file("inspect.txt");
  const int status = std::system(("'" + std::string(AUVPLAN_CLI_PATH) + "' inspect '" + path + "' >'" + out + "' 2>&1").c_str());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

// u(time 2, depth 3, lat 2, lon 2), int16 packed with scale 0.01, _FillValue -999 and
// missing_value -998: per level k the number of missing values (over both times) is 0, 2 and 5.
SyntheticFile packed_currents() {
  SyntheticFile f;
  f.dims = {{"time", 2}, {"depth", 3}, {"lat", 2}, {"lon", 2}};
  std::vector<double> u;
  for (int t = 0; t < 2; ++t) {
    for (int k = 0; k < 3; ++k) {
      for (int n = 0; n < 4; ++n) {
        const int at = t * 4 + n;  // 0..7 within the level
        const bool fill = (k == 1 && at < 2) || (k == 2 && at < 4);
        const bool missing = k == 2 && at == 4;
        u.push_back(fill ? -999.0 : missing ? -998.0 : 10.0 * k + at - 3.0);
      }
    }
  }
  f.variables = {{"time", NC_DOUBLE, {"time"}, {text("units", "hours since 2014-05-16 12:30:00")}, {0.0, 23.0}},
                 {"depth", NC_DOUBLE, {"depth"}, {text("units", "m"), text("positive", "down")}, {0.0, 10.0, 30.0}},
                 {"lat", NC_DOUBLE, {"lat"}, {text("units", "degrees_north")}, {42.0, 42.5}},
                 {"lon", NC_DOUBLE, {"lon"}, {text("units", "degrees_east")}, {10.0, 10.5}},
                 {"u", NC_SHORT, {"time", "depth", "lat", "lon"},
                  {text("units", "m/s"), text("standard_name", "eastward_sea_water_velocity"),
                   number("scale_factor", NC_DOUBLE, 0.01), number("_FillValue", NC_SHORT, -999),
                   number("missing_value", NC_SHORT, -998)},
                  u},
                 {"v", NC_SHORT, {"time", "depth", "lat", "lon"},
                  {text("units", "m/s"), text("standard_name", "northward_sea_water_velocity"),
                   number("scale_factor", NC_DOUBLE, 0.01), number("_FillValue", NC_SHORT, -999)},
                  std::vector<double>(24, 5.0)}};
  return f;
}

TEST(InspectValues, CurrentsGiveTheirValidRangeMissingSharePerLevelAndTimeSpanInUtc) {
  ScratchDir dir("inspect_currents");
  const std::string path = dir.file("currents.nc");
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, packed_currents()));
  auto s = describe_netcdf_file(path);
  ASSERT_TRUE(s) << s.error().describe();
  const NetcdfVariableSummary* u = variable(*s, "u");
  ASSERT_NE(u, nullptr);
  ASSERT_TRUE(u->values.has_value());
  EXPECT_EQ(u->values->values, 24u);
  EXPECT_EQ(u->values->missing, 7u);
  // Valid raw values run from 10*0 + 0 - 3 = -3 (level 0) to 10*2 + 7 - 3 = 24 (level 2), times 0.01.
  EXPECT_DOUBLE_EQ(*u->values->min, -0.03);
  EXPECT_DOUBLE_EQ(*u->values->max, 0.24);
  ASSERT_EQ(u->values->levels.size(), 3u);
  EXPECT_EQ(u->values->levels[0].level, "0 m");
  EXPECT_EQ(u->values->levels[1].missing, 2u);
  EXPECT_EQ(u->values->levels[2].missing, 5u);
  EXPECT_EQ(u->values->levels[2].values, 8u);
  const NetcdfVariableSummary* time = variable(*s, "time");
  ASSERT_NE(time, nullptr);
  ASSERT_TRUE(time->first_time_s.has_value());
  const std::string report = s->to_text();
  EXPECT_NE(report.find("time span (UTC): 2014-05-16T12:30:00Z .. 2014-05-17T11:30:00Z"), std::string::npos) << report;
  EXPECT_NE(report.find("valid values: -0.03 .. 0.24 m/s"), std::string::npos) << report;
  EXPECT_NE(report.find("missing per depth level: 0 m: 0.0 %, 10 m: 25.0 %, 30 m: 62.5 %"), std::string::npos) << report;
  // Coordinates are axes, not values to scan.
  EXPECT_FALSE(variable(*s, "lat")->values.has_value());
}

TEST(InspectValues, BathymetryGivesItsElevationRangeAndLandShare) {
  ScratchDir dir("inspect_bathy");
  SyntheticFile f;
  f.dims = {{"lat", 2}, {"lon", 4}};
  // Elevation positive up: two nodes above sea level, one exactly at it, one filled.
  f.variables = {{"lat", NC_DOUBLE, {"lat"}, {text("units", "degrees_north")}, {0.0, 1.0}},
                 {"lon", NC_DOUBLE, {"lon"}, {text("units", "degrees_east")}, {0.0, 1.0, 2.0, 3.0}},
                 {"elevation", NC_FLOAT, {"lat", "lon"},
                  {text("units", "m"), text("positive", "up"), number("_FillValue", NC_FLOAT, -32767.0)},
                  {-120.0, -40.0, 0.0, 12.5, -5.0, 300.0, -32767.0, -2.0}}};
  const std::string path = dir.file("gebco_like.nc");
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, f));
  auto s = describe_netcdf_file(path);
  ASSERT_TRUE(s) << s.error().describe();
  ASSERT_TRUE(s->bathymetry_values.has_value());
  const BathymetryValueSummary& b = *s->bathymetry_values;
  EXPECT_EQ(b.nodes, 8u);
  EXPECT_EQ(b.missing, 1u);
  EXPECT_EQ(b.at_or_above_sea_level, 3u);  // 0, 12.5, 300
  EXPECT_EQ(*b.min_elevation_m, -120.0);
  EXPECT_EQ(*b.max_elevation_m, 300.0);
  EXPECT_DOUBLE_EQ(b.land_share(), 0.5);
  EXPECT_NE(s->to_text().find("bathymetry values: elevation -120 .. 300 m (positive up); land 50.0 % of 8 nodes "
                              "(elevation >= 0: 37.5 %, missing: 12.5 %)"),
            std::string::npos)
      << s->to_text();
  // A depth variable (positive down) is reported as elevation, as the planner reads it.
  f.variables[2] = {"depth", NC_FLOAT, {"lat", "lon"}, {text("units", "m"), text("positive", "down")},
                    {120.0, 40.0, 0.0, -12.5, 5.0, -300.0, 7.0, 2.0}};
  ASSERT_TRUE(auvplan::testing::write_synthetic(path, f));
  auto d = describe_netcdf_file(path);
  ASSERT_TRUE(d) << d.error().describe();
  ASSERT_TRUE(d->bathymetry_values.has_value());
  EXPECT_EQ(*d->bathymetry_values->max_elevation_m, 300.0);
  EXPECT_EQ(d->bathymetry_values->at_or_above_sea_level, 3u);
}

TEST(InspectValues, DtmBathThroughTheCliGivesGridDepthsAndLand) {
  ScratchDir dir("inspect_dtm");
  const std::string path = dir.file("dtm.bath");
  {
    std::ofstream out(path);
    out << "MEDSLIK-II compatible bathymetry file.\n0.0 1.0 10.0 11.0\n2 2\n0010\n9999\n0030\n0400\n";
  }
  const CliRun r = inspect(path, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("(MEDSLIK-II dtm.bath, ASCII)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("grid: 2 x 2 nodes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("elevation -400 .. -10 m (positive up); land 25.0 % of 4 nodes (elevation >= 0: 0.0 %, "
                       "missing: 25.0 %)"),
            std::string::npos)
      << r.out;
  // A damaged dtm.bath is an error naming the file and the line, exit code of bad input.
  {
    std::ofstream out(path);
    out << "comment\n0 1 0 1\n2 2\n1\n";
  }
  const CliRun bad = inspect(path, dir);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.out.find("truncated"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find(path), std::string::npos) << bad.out;
}

TEST(InspectValues, SharedElbaFilesAgreeWithCountsMadeWithNcdump) {
  const std::string data = AUVPLAN_SHARED_DATA_DIR;
  const std::string currents = data + "/currents_mfs_med_elba/Sea_Med_slice_20140517_Elba.nc";
  const std::string bath = data + "/currents_mfs_med_elba/dtm.bath";
  if (!std::filesystem::exists(currents) || !std::filesystem::exists(bath)) {
    GTEST_SKIP() << "real data file absent (skipped): " << currents;
  }
  auto s = describe_netcdf_file(currents);
  ASSERT_TRUE(s) << s.error().describe();
  const NetcdfVariableSummary* uo = variable(*s, "uo");
  ASSERT_NE(uo, nullptr);
  ASSERT_TRUE(uo->values.has_value());
  // `ncdump -v uo FILE`: 27744 values, '_' (fill) 720, 720, 1008 and 2904 times in the four
  // 6936-value depth levels (counted per level with awk); valid range -0.1189618 .. 0.2209534.
  EXPECT_EQ(uo->values->values, 27744u);
  EXPECT_EQ(uo->values->missing, 720u + 720u + 1008u + 2904u);
  ASSERT_EQ(uo->values->levels.size(), 4u);
  EXPECT_EQ(uo->values->levels[0].missing, 720u);
  EXPECT_EQ(uo->values->levels[2].missing, 1008u);
  EXPECT_EQ(uo->values->levels[3].missing, 2904u);
  EXPECT_EQ(uo->values->levels[3].values, 6936u);
  EXPECT_NEAR(*uo->values->min, -0.1189618, 1e-7);
  EXPECT_NEAR(*uo->values->max, 0.2209534, 1e-7);
  EXPECT_NE(s->to_text().find("time span (UTC): 2014-05-16T12:30:00Z .. 2014-05-17T11:30:00Z"), std::string::npos);
  // SOURCE.md: 17 land cells (9999) of 289, depths 1 .. 707 m.
  ScratchDir dir("inspect_elba");
  const CliRun r = inspect(bath, dir);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("elevation -707 .. -1 m (positive up); land 5.9 % of 289 nodes"), std::string::npos) << r.out;
}

}  // namespace
