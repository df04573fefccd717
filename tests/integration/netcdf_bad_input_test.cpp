// Bad input to the NetCDF readers: each case gives its documented error code, and the error names
// the file (Error::source) and the field (Error::field). Synthetic files are written at test time
// with the netCDF C API; truncated files are cut from the real data into a scratch directory at
// test time (never committed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/io/medslik_bathymetry.hpp"
#include "auvplan/io/netcdf_file_summary.hpp"
#include "auvplan/io/netcdf_reader.hpp"
#include "support/synthetic_netcdf.hpp"

namespace {

using namespace auvplan;
using auvplan::testing::ScratchDir;
using auvplan::testing::SyntheticAttribute;
using auvplan::testing::SyntheticFile;
using auvplan::testing::SyntheticVariable;
using auvplan::testing::write_synthetic;

const std::string kData = AUVPLAN_SHARED_DATA_DIR;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SyntheticAttribute text(const std::string& name, const std::string& value) { return {name, value, NC_CHAR, {}}; }
SyntheticAttribute number(const std::string& name, int type, std::vector<double> values) {
  return {name, "", type, std::move(values)};
}

std::vector<double> iota(std::size_t n, double start, double step) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = start + step * static_cast<double>(i);
  return v;
}

// A small valid CMEMS-like current file: time 2, depth 3, lat 4, lon 5, uo/vo packed shorts.
SyntheticFile good_currents() {
  SyntheticFile f;
  f.dims = {{"time", 2}, {"depth", 3}, {"lat", 4}, {"lon", 5}};
  f.variables.push_back({"time", NC_DOUBLE, {"time"}, {text("units", "hours since 2000-01-01 00:00:00"), text("calendar", "standard")}, {0.0, 24.0}});
  f.variables.push_back({"depth", NC_FLOAT, {"depth"}, {text("units", "m"), text("positive", "down")}, {0.0, 10.0, 50.0}});
  f.variables.push_back({"lat", NC_FLOAT, {"lat"}, {text("units", "degrees_north"), text("standard_name", "latitude")}, iota(4, 10.0, 0.5)});
  f.variables.push_back({"lon", NC_FLOAT, {"lon"}, {text("units", "degrees_east"), text("standard_name", "longitude")}, iota(5, -60.0, 0.5)});
  for (const char* name : {"uo", "vo"}) {
    SyntheticVariable v{name, NC_SHORT, {"time", "depth", "lat", "lon"}, {}, iota(2 * 3 * 4 * 5, 0.0, 1.0)};
    v.attributes = {text("standard_name", std::string(name) == "uo" ? "eastward_sea_water_velocity" : "northward_sea_water_velocity"),
                    text("units", "m s-1"), number("scale_factor", NC_DOUBLE, {0.001}), number("_FillValue", NC_SHORT, {-32767})};
    f.variables.push_back(v);
  }
  return f;
}

SyntheticVariable* find(SyntheticFile& f, const std::string& name) {
  for (auto& v : f.variables) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

void set_attribute(SyntheticVariable& v, SyntheticAttribute a) {
  for (auto& existing : v.attributes) {
    if (existing.name == a.name) {
      existing = std::move(a);
      return;
    }
  }
  v.attributes.push_back(std::move(a));
}

Error currents_error(const std::string& path) {
  CurrentSource spec;
  spec.paths = {path};
  auto c = read_currents(spec);
  EXPECT_FALSE(c) << "expected an error for " << path;
  return c ? Error{} : c.error();
}

void copy_prefix(const std::string& from, const std::string& to, std::size_t bytes) {
  std::ifstream in(from, std::ios::binary);
  std::vector<char> buffer(bytes);
  in.read(buffer.data(), static_cast<std::streamsize>(bytes));
  std::ofstream out(to, std::ios::binary);
  out.write(buffer.data(), in.gcount());
}

TEST(NetcdfBadInput, TheSyntheticBaselineFileReads) {
  ScratchDir dir("bad_input");
  const std::string path = dir.file("good.nc");
  ASSERT_TRUE(write_synthetic(path, good_currents()));
  CurrentSource spec;
  spec.paths = {path};
  auto c = read_currents(spec);
  ASSERT_TRUE(c) << c.error().describe();
  EXPECT_DOUBLE_EQ(c->east_mps[7], 0.007);
}

TEST(NetcdfBadInput, MissingFileIsFileNotFoundNamingThePath) {
  const std::string path = "/nonexistent/auvplan/currents.nc";
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::file_not_found);
  EXPECT_EQ(e.source, path);
  BathymetrySource b;
  b.path = path;
  auto bathy = read_bathymetry(b);
  ASSERT_FALSE(bathy);
  EXPECT_EQ(bathy.error().code, ErrorCode::file_not_found);
  auto summary = describe_netcdf_file(path);
  ASSERT_FALSE(summary);
  EXPECT_EQ(summary.error().code, ErrorCode::file_not_found);
}

TEST(NetcdfBadInput, TextFileIsFileFormatNamingThePath) {
  ScratchDir dir("bad_input");
  const std::string path = dir.file("not_netcdf.nc");
  std::ofstream(path) << "lon,lat,depth\n-64,10,100\n";
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::file_format);
  EXPECT_EQ(e.source, path);
  EXPECT_NE(e.message.find("NetCDF"), std::string::npos) << e.describe();
}

TEST(NetcdfBadInput, TruncatedClassicFileIsFileFormatNamingFileAndVariable) {
  const std::string real = kData + "/currents_metno_arctic20_zlevels/Arctic20_1to5Feb_2016.nc";
  if (!std::filesystem::exists(real)) GTEST_SKIP() << "real data file absent (skipped): " << real;
  ScratchDir dir("bad_input");
  // The header (about 10 kB) survives, most of the data does not.
  const std::string path = dir.file("arctic_truncated.nc");
  copy_prefix(real, path, 600000);
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::file_format) << e.describe();
  EXPECT_EQ(e.source, path);
  EXPECT_EQ(e.field, "salinity") << e.describe();  // the first variable (file order) whose data are cut off
  EXPECT_NE(e.message.find("truncated"), std::string::npos) << e.describe();
  // Cut inside the header: the library itself refuses it.
  const std::string short_path = dir.file("arctic_header_only.nc");
  copy_prefix(real, short_path, 2000);
  const Error e2 = currents_error(short_path);
  EXPECT_EQ(e2.code, ErrorCode::file_format) << e2.describe();
  EXPECT_EQ(e2.source, short_path);
}

// docs/fuzzing.md N7: a classic (64-bit offset) file whose variable "depth" has type 12 (a
// netCDF-4 string): netCDF-C 4.9 sizes it 0 and divides by that inside nc_open (SIGFPE). The
// header check refuses it before nc_open, for the reader and for describe.
TEST(NetcdfBadInput, VariableOfATypeClassicFilesCannotHoldIsRefusedBeforeNetcdfOpensIt) {
  const std::string path = std::string(AUVPLAN_SOURCE_DIR) + "/fuzz/regressions/netcdf_reader/variable_type_not_classic.nc";
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::file_format) << e.describe();
  EXPECT_EQ(e.source, path);
  EXPECT_EQ(e.field, "depth") << e.describe();
  EXPECT_NE(e.message.find("has type 12, which a netCDF-3 file cannot hold (expected 1-6"), std::string::npos)
      << e.describe();
  auto summary = describe_netcdf_file(path);
  ASSERT_FALSE(summary);
  EXPECT_EQ(summary.error().field, "depth") << summary.error().describe();
}

TEST(NetcdfBadInput, TruncatedNetcdf4FileIsFileFormatNamingThePath) {
  const std::string real = kData + "/currents_cmems_glo12_paria_4x4deg/Sea_Med_slice_20170422_Paria.nc";
  if (!std::filesystem::exists(real)) GTEST_SKIP() << "real data file absent (skipped): " << real;
  ScratchDir dir("bad_input");
  const std::string path = dir.file("paria_truncated.nc");
  copy_prefix(real, path, 20000);
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::file_format) << e.describe();
  EXPECT_EQ(e.source, path);
}

TEST(NetcdfBadInput, FileWithoutCurrentVariablesIsMissingVariable) {
  ScratchDir dir("bad_input");
  SyntheticFile f = good_currents();
  f.variables.pop_back();
  f.variables.pop_back();
  f.variables.push_back({"thetao", NC_FLOAT, {"time", "depth", "lat", "lon"}, {text("standard_name", "sea_water_potential_temperature")}, {}});
  const std::string path = dir.file("no_currents.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::missing_variable);
  EXPECT_EQ(e.source, path);
  EXPECT_EQ(e.field, "eastward_sea_water_velocity");
  // An explicit name that is not there is named.
  CurrentSource spec;
  spec.paths = {path};
  spec.east_variable = "u_east";
  spec.north_variable = "v_north";
  auto c = read_currents(spec);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::missing_variable);
  EXPECT_EQ(c.error().field, "u_east");
  // No bathymetry either.
  BathymetrySource b;
  b.path = path;
  auto bathy = read_bathymetry(b);
  ASSERT_FALSE(bathy);
  EXPECT_EQ(bathy.error().code, ErrorCode::missing_variable);
  EXPECT_EQ(bathy.error().source, path);
}

TEST(NetcdfBadInput, UnknownUnitsAreUnsupportedUnitsNamingTheAttribute) {
  ScratchDir dir("bad_input");
  struct Case {
    std::string variable, attribute, value;
  };
  const Case cases[] = {
      {"uo", "units", "furlongs per fortnight"},
      {"time", "units", "months since 2000-01-01"},
      {"time", "units", "hours after 2000-01-01"},
      {"time", "calendar", "noleap"},
      {"time", "calendar", "360_day"},
      {"depth", "units", "sigma_level"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SyntheticFile f = good_currents();
    set_attribute(*find(f, c.variable), text(c.attribute, c.value));
    const std::string path = dir.file("units_" + std::to_string(n++) + ".nc");
    ASSERT_TRUE(write_synthetic(path, f));
    const Error e = currents_error(path);
    EXPECT_EQ(e.code, ErrorCode::unsupported_units) << c.value << ": " << e.describe();
    EXPECT_EQ(e.source, path);
    EXPECT_EQ(e.field, c.variable + ":" + c.attribute) << e.describe();
  }
}

TEST(NetcdfBadInput, DescribeReportsWhatWouldStopAReaderWithoutFailing) {
  ScratchDir dir("bad_input");
  SyntheticFile f = good_currents();
  set_attribute(*find(f, "vo"), text("units", "furlongs per fortnight"));
  const std::string path = dir.file("describe_units.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  auto s = describe_netcdf_file(path);
  ASSERT_TRUE(s) << s.error().describe();
  EXPECT_TRUE(s->current_variables.empty());
  ASSERT_EQ(s->problems.size(), 1u);
  EXPECT_NE(s->problems[0].find("vo:units"), std::string::npos) << s->problems[0];
  EXPECT_NE(s->problems[0].find("unsupported_units"), std::string::npos) << s->problems[0];
  EXPECT_NE(s->to_text().find("problem: currents"), std::string::npos);
  const std::string text_path = dir.file("notes.nc");
  std::ofstream(text_path) << "not a netcdf file\n";
  auto t = describe_netcdf_file(text_path);
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, ErrorCode::file_format);
  EXPECT_EQ(t.error().source, text_path);
}

TEST(NetcdfBadInput, NaNCoordinateIsInvalidDataNamingVariableAndIndex) {
  ScratchDir dir("bad_input");
  SyntheticFile f = good_currents();
  find(f, "lon")->values[2] = kNaN;
  const std::string path = dir.file("nan_lon.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::invalid_data);
  EXPECT_EQ(e.source, path);
  EXPECT_EQ(e.field, "lon[2]");

  SyntheticFile g = good_currents();
  find(g, "depth")->values[1] = kNaN;
  const std::string path2 = dir.file("nan_depth.nc");
  ASSERT_TRUE(write_synthetic(path2, g));
  const Error e2 = currents_error(path2);
  EXPECT_EQ(e2.code, ErrorCode::invalid_data);
  EXPECT_EQ(e2.field, "depth[1]");
}

TEST(NetcdfBadInput, NonMonotonicAxesAreInvalidDataNamingVariableAndIndex) {
  ScratchDir dir("bad_input");
  struct Case {
    std::string variable;
    std::vector<double> values;
    std::string field;
  };
  const Case cases[] = {
      {"lat", {10.0, 10.5, 11.5, 11.0}, "lat[3]"},
      {"lon", {-60.0, -59.5, -59.5, -59.0, -58.5}, "lon[2]"},
      {"depth", {0.0, 10.0, 5.0}, "depth[2]"},
      {"time", {24.0, 0.0}, "time[1]"},
  };
  int n = 0;
  for (const Case& c : cases) {
    SyntheticFile f = good_currents();
    find(f, c.variable)->values = c.values;
    const std::string path = dir.file("monotonic_" + std::to_string(n++) + ".nc");
    ASSERT_TRUE(write_synthetic(path, f));
    const Error e = currents_error(path);
    EXPECT_EQ(e.code, ErrorCode::invalid_data) << e.describe();
    EXPECT_EQ(e.source, path);
    EXPECT_EQ(e.field, c.field) << e.describe();
  }
}

TEST(NetcdfBadInput, RegionOutsideTheDataIsInvalidDataNamingTheFile) {
  ScratchDir dir("bad_input");
  const std::string path = dir.file("good.nc");
  ASSERT_TRUE(write_synthetic(path, good_currents()));
  CurrentSource spec;
  spec.paths = {path};
  spec.region = LonLatBox{100.0, 101.0, 10.0, 11.0};
  auto c = read_currents(spec);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::invalid_data);
  EXPECT_EQ(c.error().source, path);
  EXPECT_NE(c.error().message.find("no grid node"), std::string::npos);
}

TEST(NetcdfBadInput, RepeatedTimesAreRejectedUnlessTheFilesAreEnsembleMembers) {
  ScratchDir dir("bad_input");
  const std::string a = dir.file("member1.nc"), b = dir.file("member2.nc");
  ASSERT_TRUE(write_synthetic(a, good_currents()));
  ASSERT_TRUE(write_synthetic(b, good_currents()));
  CurrentSource spec;
  spec.paths = {a, b};
  auto c = read_currents(spec);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::invalid_data);
  EXPECT_EQ(c.error().source, b);
  EXPECT_EQ(c.error().field, "time");
  spec.files_are_ensemble_members = true;
  auto members = read_currents(spec);
  ASSERT_TRUE(members) << members.error().describe();
  EXPECT_EQ(members->time_s.size(), 4u);
}

TEST(NetcdfBadInput, EmptyDataAreInvalidDataNamingTheFile) {
  ScratchDir dir("bad_input");
  SyntheticFile f = good_currents();
  f.dims[0].second = 0;  // an unlimited time dimension with no records
  for (auto& v : f.variables) {
    if (!v.dims.empty() && v.dims[0] == "time") v.values.clear();
  }
  const std::string path = dir.file("no_records.nc");
  ASSERT_TRUE(write_synthetic(path, f));
  const Error e = currents_error(path);
  EXPECT_EQ(e.code, ErrorCode::invalid_data) << e.describe();
  EXPECT_EQ(e.source, path);
  EXPECT_EQ(e.field, "time");
  SyntheticFile g = good_currents();
  g.dims[1].second = 0;  // a depth axis of length 0 is not allowed as a fixed dimension: unlimited
  g.dims[0].second = 2;
  // netCDF-3 allows one unlimited dimension only; use a netCDF-4 file for this one.
  g.cmode = NC_CLOBBER | NC_NETCDF4;
  for (auto& v : g.variables) {
    if (std::find(v.dims.begin(), v.dims.end(), "depth") != v.dims.end()) v.values.clear();
  }
  const std::string path2 = dir.file("no_levels.nc");
  ASSERT_TRUE(write_synthetic(path2, g));
  const Error e2 = currents_error(path2);
  EXPECT_EQ(e2.code, ErrorCode::invalid_data) << e2.describe();
  EXPECT_EQ(e2.source, path2);
}

TEST(NetcdfBadInput, FilesOnDifferentGridsAreNotConcatenated) {
  ScratchDir dir("bad_input");
  const std::string a = dir.file("a.nc"), b = dir.file("b.nc");
  ASSERT_TRUE(write_synthetic(a, good_currents()));
  SyntheticFile other = good_currents();
  find(other, "time")->values = {48.0, 72.0};
  find(other, "lat")->values = iota(4, 20.0, 0.5);
  ASSERT_TRUE(write_synthetic(b, other));
  CurrentSource spec;
  spec.paths = {a, b};
  auto c = read_currents(spec);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::invalid_data);
  EXPECT_EQ(c.error().source, b);
}

TEST(NetcdfBadInput, TruncatedOrMalformedMedslikBathymetryNamesTheLine) {
  ScratchDir dir("bad_input");
  const std::string path = dir.file("dtm.bath");
  std::ofstream(path) << "comment\n-66 -62 9 13\n3 2\n10\n20\n9999\n40\n";
  auto short_file = read_medslik_bathymetry(path);
  ASSERT_FALSE(short_file);
  EXPECT_EQ(short_file.error().code, ErrorCode::file_format);
  EXPECT_EQ(short_file.error().source, path);
  EXPECT_EQ(short_file.error().field, "line 8");
  std::ofstream(path) << "comment\n-66 -62 9 13\n3 2\n10\n20\nabc\n40\n50\n60\n";
  auto bad = read_medslik_bathymetry(path);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().field, "line 6");
  std::ofstream(path) << "comment\n-66 -62 9 13\n3 2\n10\n20\n9999\n40\n50\n60\n";
  auto good = read_medslik_bathymetry(path);
  ASSERT_TRUE(good) << good.error().describe();
  EXPECT_DOUBLE_EQ(good->elevation_m[0], -40.0);  // southern row first
  EXPECT_TRUE(std::isnan(good->elevation_m[5]));  // 9999 = land, north-east node
  EXPECT_EQ(read_medslik_bathymetry(dir.file("absent.bath")).error().code, ErrorCode::file_not_found);
}

}  // namespace
