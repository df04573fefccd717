// MEDSLIK-II `dtm.bath` as a scenario's `bathymetry.file`: the format detected from the file's
// first bytes or given as `bathymetry.format`, the grid's orientation on the two shared files
// (Paria against its NetCDF conversion, Elba against known land and the ETOPO2 relief of FR+IT.nc),
// and a plan with the Elba dtm.bath as its seabed. Before this, such a scenario failed with
// "cannot open as NetCDF". The shared files are read in place and the tests skip when absent.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "auvplan/environment/environment_builder.hpp"
#include "auvplan/environment/scenario.hpp"
#include "auvplan/io/bathymetry_file_format.hpp"
#include "auvplan/io/netcdf_reader.hpp"
#include "support/synthetic_netcdf.hpp"

namespace {

using namespace auvplan;

auvplan::testing::SyntheticAttribute text(const std::string& name, const std::string& value) {
  return {name, value, NC_CHAR, {}};
}
namespace fs = std::filesystem;

const std::string kData = AUVPLAN_SHARED_DATA_DIR;
const std::string kPariaBath = kData + "/currents_cmems_glo12_paria_4x4deg/dtm.bath";
const std::string kPariaNc = kData + "/currents_cmems_glo12_paria_4x4deg/paria_gebco_bathymetry.nc";
const std::string kElbaBath = kData + "/currents_mfs_med_elba/dtm.bath";
const std::string kElbaCurrents = kData + "/currents_mfs_med_elba/Sea_Med_slice_20140517_Elba.nc";
const std::string kFrIt = kData + "/bathy_etopo2_western_med_FR_IT/FR+IT.nc";

#define REQUIRE_FILE(path)                                                                              \
  do {                                                                                                  \
    if (!fs::exists(path)) GTEST_SKIP() << "real data file absent (skipped): " << (path);               \
  } while (0)

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The bathymetry a scenario with `"bathymetry": {"source": "file", "file": path}` reads.
Expected<GeoBathymetry> scenario_bathymetry(const std::string& path, std::optional<BathymetryFileFormat> format = {}) {
  ScenarioBathymetry b;
  b.kind = BathymetrySourceKind::file;
  b.file = path;
  b.format = format;
  return default_data_readers().read_bathymetry(b);
}

// Elevation at the node nearest to (lon, lat) of a 1-D lon/lat grid.
double nearest(const GeoBathymetry& b, double lon, double lat) {
  std::size_t bi = 0, bj = 0;
  for (std::size_t i = 1; i < b.grid.nx; ++i) {
    if (std::fabs(b.grid.lon_deg[i] - lon) < std::fabs(b.grid.lon_deg[bi] - lon)) bi = i;
  }
  for (std::size_t j = 1; j < b.grid.ny; ++j) {
    if (std::fabs(b.grid.lat_deg[j] - lat) < std::fabs(b.grid.lat_deg[bj] - lat)) bj = j;
  }
  return b.elevation_m[bj * b.grid.nx + bi];
}

TEST(BathymetryFileFormat, DetectedFromTheFirstBytes) {
  auvplan::testing::ScratchDir dir("bathy_format");
  auvplan::testing::SyntheticFile nc;
  nc.dims = {{"lat", 2}, {"lon", 2}};
  nc.variables = {{"lat", NC_DOUBLE, {"lat"}, {text("units", "degrees_north")}, {0, 1}},
                  {"lon", NC_DOUBLE, {"lon"}, {text("units", "degrees_east")}, {0, 1}},
                  {"elevation", NC_DOUBLE, {"lat", "lon"}, {}, {-1, -2, -3, -4}}};
  ASSERT_TRUE(auvplan::testing::write_synthetic(dir.file("classic.nc"), nc));
  nc.cmode = NC_CLOBBER | NC_NETCDF4;
  ASSERT_TRUE(auvplan::testing::write_synthetic(dir.file("hdf5.nc"), nc));
  nc.cmode = NC_CLOBBER | NC_64BIT_DATA;
  ASSERT_TRUE(auvplan::testing::write_synthetic(dir.file("cdf5.nc"), nc));
  write_text(dir.file("dtm.bath"), "comment\n0 1 0 1\n2 2\n1\n2\n3\n9999\n");
  write_text(dir.file("binary.bin"), std::string("\x00\x01\x02garbage", 10));

  for (const char* name : {"classic.nc", "hdf5.nc", "cdf5.nc", "binary.bin"}) {
    auto f = detect_bathymetry_file_format(dir.file(name));
    ASSERT_TRUE(f) << f.error().describe();
    EXPECT_EQ(*f, BathymetryFileFormat::netcdf) << name;
  }
  auto text = detect_bathymetry_file_format(dir.file("dtm.bath"));
  ASSERT_TRUE(text);
  EXPECT_EQ(*text, BathymetryFileFormat::medslik_bath);
  EXPECT_EQ(detect_bathymetry_file_format(dir.file("absent")).error().code, ErrorCode::file_not_found);
}

TEST(BathymetryFileFormat, ScenarioReaderTakesBothFormatsAndNamesTheFormatOnAFileOfNeither) {
  auvplan::testing::ScratchDir dir("bathy_reader");
  write_text(dir.file("dtm.bath"), "comment\n0 1 0 1\n2 2\n0010\n9999\n0030\n0040\n");
  auto b = scenario_bathymetry(dir.file("dtm.bath"));
  ASSERT_TRUE(b) << b.error().describe();
  ASSERT_EQ(b->grid.nx, 2u);
  // Line 4 is the north-west node, so the south row holds 30 and 40 m.
  EXPECT_EQ(b->elevation_m[0], -30.0);
  EXPECT_EQ(b->elevation_m[1], -40.0);
  EXPECT_EQ(b->elevation_m[2], -10.0);
  EXPECT_TRUE(std::isnan(b->elevation_m[3]));

  // The same file announced as NetCDF is refused by the NetCDF reader.
  auto forced = scenario_bathymetry(dir.file("dtm.bath"), BathymetryFileFormat::netcdf);
  ASSERT_FALSE(forced);
  EXPECT_EQ(forced.error().code, ErrorCode::file_format);

  // A text file of neither format: the message says why it was read as a dtm.bath and how to say otherwise.
  write_text(dir.file("notes.txt"), "just some notes\nnothing numeric here\n");
  auto neither = scenario_bathymetry(dir.file("notes.txt"));
  ASSERT_FALSE(neither);
  EXPECT_EQ(neither.error().code, ErrorCode::file_format);
  EXPECT_EQ(neither.error().source, dir.file("notes.txt"));
  EXPECT_NE(neither.error().message.find("not NetCDF"), std::string::npos) << neither.error().message;
  EXPECT_NE(neither.error().message.find("bathymetry.format"), std::string::npos) << neither.error().message;
}

TEST(BathymetryFileFormat, ScenarioFieldIsParsedAndOnlyAllowedWithAFile) {
  const std::string base = R"({"name": "t", "region": {"lon_min_deg": 0, "lon_max_deg": 1, "lat_min_deg": 0,
    "lat_max_deg": 1, "depth_max_m": 100}, "start": {"lon_deg": 0.2, "lat_deg": 0.2, "depth_m": 5},
    "end": {"lon_deg": 0.8, "lat_deg": 0.8, "depth_m": 5}, "currents": {"source": "builtin", "builtin": "paper-map1"},
    "bathymetry": )";
  auto ok = parse_scenario(base + R"({"source": "builtin", "builtin": "paper-map1"}})");
  ASSERT_TRUE(ok) << ok.error().describe();
  EXPECT_FALSE(ok->bathymetry.format.has_value());
  auto misplaced = parse_scenario(base + R"({"source": "builtin", "builtin": "paper-map1", "format": "medslik_bath"}})");
  ASSERT_FALSE(misplaced);
  EXPECT_EQ(misplaced.error().field, "bathymetry.format");
  auto unknown = parse_scenario(base + R"({"source": "builtin", "builtin": "paper-map1", "format": "geotiff"}})");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().field, "bathymetry.format");
}

TEST(MedslikRealData, PariaDtmBathThroughTheScenarioReaderEqualsItsNetcdfConversion) {
  REQUIRE_FILE(kPariaBath);
  REQUIRE_FILE(kPariaNc);
  auto ascii = scenario_bathymetry(kPariaBath);
  ASSERT_TRUE(ascii) << ascii.error().describe();
  BathymetrySource nc;
  nc.path = kPariaNc;
  auto netcdf = read_bathymetry(nc);
  ASSERT_TRUE(netcdf) << netcdf.error().describe();
  ASSERT_EQ(ascii->grid.nx, netcdf->grid.nx);
  ASSERT_EQ(ascii->grid.ny, netcdf->grid.ny);
  std::size_t land = 0;
  for (std::size_t n = 0; n < ascii->elevation_m.size(); ++n) {
    const double a = ascii->elevation_m[n], b = netcdf->elevation_m[n];
    if (std::isnan(a)) {
      ++land;
      EXPECT_TRUE(std::isnan(b)) << "node " << n;
    } else {
      EXPECT_EQ(a, b) << "node " << n;
    }
  }
  EXPECT_GT(land, 0u);
  // head -4 dtm.bath: the first value, 4952 m, is the north-west node (13N, 66W).
  EXPECT_EQ(nearest(*ascii, -66.0, 13.0), -4952.0);
  // The band-by-band reader gives the same rows.
  ScenarioBathymetry b;
  b.kind = BathymetrySourceKind::file;
  b.file = kPariaBath;
  auto rows = default_data_readers().open_bathymetry_by_rows(b);
  ASSERT_TRUE(rows) << rows.error().describe();
  EXPECT_TRUE(rows->axes.elevation_m.empty());
  auto band = rows->read_rows(10, 3);
  ASSERT_TRUE(band) << band.error().describe();
  ASSERT_EQ(band->grid.ny, 3u);
  EXPECT_EQ(band->grid.lat_deg[0], ascii->grid.lat_deg[10]);
  for (std::size_t n = 0; n < band->elevation_m.size(); ++n) {
    const double a = band->elevation_m[n], w = ascii->elevation_m[10 * ascii->grid.nx + n];
    EXPECT_TRUE(a == w || (std::isnan(a) && std::isnan(w))) << n;
  }
  EXPECT_FALSE(rows->read_rows(48, 2));
}

TEST(MedslikRealData, ElbaDtmBathHasElbaAndCapraiaWhereTheyAre) {
  REQUIRE_FILE(kElbaBath);
  auto b = scenario_bathymetry(kElbaBath);
  ASSERT_TRUE(b) << b.error().describe();
  ASSERT_EQ(b->grid.nx, 17u);
  ASSERT_EQ(b->grid.ny, 17u);
  EXPECT_EQ(b->grid.lat_deg.front(), 42.5);
  EXPECT_EQ(b->grid.lat_deg.back(), 43.5);
  std::size_t land = 0;
  for (double e : b->elevation_m) land += std::isnan(e) ? 1 : 0;
  EXPECT_EQ(land, 17u);  // SOURCE.md: 9999 = land (17 cells)
  // Elba (10.25E 42.75N) and Capraia (9.8125E 43.0625N) are land; flipped rows would put them at
  // 43.25N and 42.9375N, both open water in the file (102 m and 351 m).
  EXPECT_TRUE(std::isnan(nearest(*b, 10.25, 42.75)));
  EXPECT_TRUE(std::isnan(nearest(*b, 9.8125, 43.0625)));
  EXPECT_EQ(nearest(*b, 10.25, 43.25), -102.0);
  EXPECT_EQ(nearest(*b, 9.8125, 42.9375), -351.0);
  // The file's first value (434 m) is the north-west node, its deepest (707 m) on the south row.
  EXPECT_EQ(nearest(*b, 9.5, 43.5), -434.0);
  EXPECT_EQ(nearest(*b, 9.875, 42.5), -707.0);
}

TEST(MedslikRealData, ElbaDtmBathAgreesWithEtopo2OnLandAndWaterOnlyTheRightWayUp) {
  REQUIRE_FILE(kElbaBath);
  REQUIRE_FILE(kFrIt);
  auto b = scenario_bathymetry(kElbaBath);
  ASSERT_TRUE(b) << b.error().describe();
  BathymetrySource spec;
  spec.path = kFrIt;
  spec.region = LonLatBox{9.4, 10.6, 42.4, 43.6};
  auto etopo = read_bathymetry(spec);
  ASSERT_TRUE(etopo) << etopo.error().describe();
  // Land/water of every dtm.bath node against the ETOPO2 cell nearest to it, as read and with the
  // rows flipped (the orientation error a reader could make).
  std::size_t agree = 0, agree_flipped = 0, deep_both = 0, deep_pairs = 0;
  const std::size_t nx = b->grid.nx, ny = b->grid.ny;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      const double lon = b->grid.lon_deg[i], lat = b->grid.lat_deg[j];
      const double e = nearest(*etopo, lon, lat);
      const bool etopo_land = e >= 0.0;
      const bool bath_land = std::isnan(b->elevation_m[j * nx + i]);
      const bool flipped_land = std::isnan(b->elevation_m[(ny - 1 - j) * nx + i]);
      agree += etopo_land == bath_land ? 1 : 0;
      agree_flipped += etopo_land == flipped_land ? 1 : 0;
      if (!bath_land && !etopo_land) {
        ++deep_pairs;
        const double d = -b->elevation_m[j * nx + i];
        // A node deeper than 300 m in the dtm.bath is deeper than 100 m in ETOPO2 (GEBCO against
        // ETOPO2 at different resolutions: only the gross shape is compared).
        if (d <= 300.0 || -e > 100.0) ++deep_both;
      }
    }
  }
  const double share = static_cast<double>(agree) / static_cast<double>(nx * ny);
  const double share_flipped = static_cast<double>(agree_flipped) / static_cast<double>(nx * ny);
  std::printf("[ elba ] land/water agreement with ETOPO2: %.3f as read, %.3f flipped; deep agreement %zu/%zu\n",
              share, share_flipped, deep_both, deep_pairs);
  EXPECT_GT(share, 0.95);
  EXPECT_LT(share_flipped, share - 0.03);
  EXPECT_GT(static_cast<double>(deep_both), 0.95 * static_cast<double>(deep_pairs));
}

TEST(MedslikRealData, ScenarioWithTheElbaDtmBathAsItsSeabedPlans) {
  REQUIRE_FILE(kElbaBath);
  REQUIRE_FILE(kElbaCurrents);
  auvplan::testing::ScratchDir dir("elba_dtm_plan");
  const std::string scenario = dir.file("elba-dtm.json");
  write_text(scenario, R"({
  "name": "elba-dtm",
  "region": {"lon_min_deg": 9.55, "lon_max_deg": 10.45, "lat_min_deg": 42.55, "lat_max_deg": 43.45, "depth_max_m": 60},
  "start": {"lon_deg": 9.7, "lat_deg": 43.2, "depth_m": 10},
  "end": {"lon_deg": 10.3, "lat_deg": 42.62, "depth_m": 10},
  "currents": {"source": "files", "files": [")" + kElbaCurrents + R"("], "time": {"mode": "index"}},
  "bathymetry": {"source": "file", "file": ")" + kElbaBath + R"("},
  "seabed_clearance_m": 5
})");
  // One snapshot taken as steady ("index"): the file's 23 hours are shorter than this 80 km
  // crossing, whose arrival the time-resolved modes would refuse as after the data
  // (docs/cli.md, "Time coverage"); the test is about the seabed.
  const std::string out = dir.file("out");
  const std::string command = std::string("'") + AUVPLAN_CLI_PATH + "' plan '" + scenario +
                              "' --population 12 --iterations 40 --seed 3 --out '" + out + "' >'" + dir.file("stdout") +
                              "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream log(dir.file("stdout"));
  std::stringstream text;
  text << log.rdbuf();
  ASSERT_TRUE(WIFEXITED(status)) << text.str();
  EXPECT_EQ(WEXITSTATUS(status), 0) << text.str();
  EXPECT_TRUE(fs::is_regular_file(out + "/result.json")) << text.str();
  std::ifstream result(out + "/result.json");
  std::stringstream json;
  json << result.rdbuf();
  // The seabed file is among the inputs, with the checksum its SOURCE.md gives.
  EXPECT_NE(json.str().find("b1816b071770b46cad384ddf60cad879afb8e145daa26391f0b8f4f9664839fc"), std::string::npos);
  EXPECT_NE(text.str().find("feasible"), std::string::npos) << text.str();
}

}  // namespace
